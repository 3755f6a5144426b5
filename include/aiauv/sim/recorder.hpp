#pragma once
// Records the standard datasets of a run (docs/output.md) at each output time: time, base pose,
// joints, zeta, every link's pose, commanded and applied generalized forces, thrusts and joint
// torques, plus whatever the control system declares itself.
#include <vector>

#include "aiauv/dynamics/workspace.hpp"
#include "aiauv/kinematic_control/task.hpp"
#include "aiauv/sim/closed_loop.hpp"
#include "aiauv/system/record_sink.hpp"

namespace aiauv {

struct RecorderOptions {
  bool links = true;  ///< per-link poses (N x L x 3); the largest datasets of a run
  /// Flush the sink at most this often (wall clock), so a long run's temporary file is readable
  /// while it runs and a crash loses little; 0 = never.
  double flush_interval_s = 30.0;
  /// Tasks to evaluate on the plant's true configuration with the plant's model, recorded as
  /// /tasks/<name>/value_plant: when the controller's model differs from the plant (Section
  /// 5.2.2), /tasks/<name>/value is what the controller believes and this is the truth.
  std::vector<TaskSpec> plant_tasks;
};

class Recorder {
 public:
  Recorder(const RobotModel& plant, ControlSystem& control, RecordSink& sink,
           RecorderOptions options);

  /// Declares every dataset and writes the static model description.
  void declare();
  void record(double t, const ClosedLoop::Signals& signals);
  long samples() const { return samples_; }

 private:
  const RobotModel& plant_;
  ControlSystem& control_;
  RecordSink& sink_;
  RecorderOptions options_;
  DynamicsWorkspace ws_;
  long samples_ = 0;
  double last_flush_wall_s_ = 0.0;
  VecX buffer_;
  std::vector<Task> plant_tasks_;
  std::vector<int> ch_plant_task_;
  std::vector<VecX> plant_task_value_;
  struct Channels {
    int time, position, quaternion, euler, joint_angle, joint_rate, velocity;
    int link_position = -1, link_euler = -1, link_quaternion = -1;
    int tau_command, tau_applied, tau_error;
    int thrust_command, thrust, joint_torque_command, joint_torque;
    int saturated;
  } ch_{};
};

}  // namespace aiauv
