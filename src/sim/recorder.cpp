#include "aiauv/sim/recorder.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/kinematic_control/task_recording.hpp"
#include "aiauv/math/rotation.hpp"
#include "aiauv/system/output_layout.hpp"

namespace aiauv {

Recorder::Recorder(const RobotModel& plant, ControlSystem& control, RecordSink& sink,
                   RecorderOptions options)
    : plant_(plant), control_(control), sink_(sink), options_(options), ws_(plant) {
  buffer_.resize(std::max(3 * plant.numLinks() + 4 * plant.numLinks(), plant.numVelocities() + 8));
  for (const TaskSpec& spec : options_.plant_tasks) {
    plant_tasks_.emplace_back(plant, spec);  // validated against the plant (link indices)
    plant_task_value_.emplace_back(VecX::Zero(plant_tasks_.back().dimension()));
  }
}

void Recorder::declare() {
  using D = OutputDataset;
  OutputSizes sizes;
  sizes.joints = plant_.numJoints();
  sizes.links = plant_.numLinks();
  sizes.thrusters = plant_.numThrusters();
  const int k = sizes.thrusters;
  RecordSink& s = sink_;
  ch_.time = declareOutput(s, D::kTime, sizes);
  ch_.position = declareOutput(s, D::kBasePosition, sizes);
  ch_.quaternion = declareOutput(s, D::kBaseQuaternion, sizes);
  ch_.euler = declareOutput(s, D::kBaseEuler, sizes);
  ch_.joint_angle = declareOutput(s, D::kJointAngle, sizes);
  ch_.joint_rate = declareOutput(s, D::kJointRate, sizes);
  ch_.velocity = declareOutput(s, D::kVelocity, sizes);
  if (options_.links) {
    ch_.link_position = declareOutput(s, D::kLinkPosition, sizes);
    ch_.link_euler = declareOutput(s, D::kLinkEuler, sizes);
    ch_.link_quaternion = declareOutput(s, D::kLinkQuaternion, sizes);
  }
  ch_.tau_command = declareOutput(s, D::kTauCommand, sizes);
  ch_.tau_applied = declareOutput(s, D::kTauApplied, sizes);
  ch_.tau_error = declareOutput(s, D::kTauError, sizes);
  // "N" for thrusters and rotors (the paper's robots), "N m" for torque sources, per block of
  // equal units for a mix (docs/output.md).
  std::vector<std::string> types, units;
  for (const ThrusterModel& t : plant_.thrusters()) {
    types.emplace_back(actuatorTypeName(t.type));
    units.emplace_back(t.inputUnit());
  }
  OutputDeclaration actuators;
  actuators.units = units.empty() ? "N" : units.front();
  for (size_t i = 1; i < units.size(); ++i)
    if (units[i] != units[i - 1]) actuators.units += ", " + units[i];
  ch_.thrust_command = declareOutput(s, D::kThrustCommand, sizes, actuators);
  ch_.thrust = declareOutput(s, D::kThrust, sizes, actuators);
  ch_.joint_torque_command = declareOutput(s, D::kJointTorqueCommand, sizes);
  ch_.joint_torque = declareOutput(s, D::kJointTorque, sizes);
  ch_.saturated = declareOutput(s, D::kSaturated, sizes);

  std::vector<std::string> links, joints, thrusters;
  std::vector<double> limits;
  for (const LinkModel& l : plant_.links())
    links.push_back(l.name);
  for (const JointModel& j : plant_.joints())
    joints.push_back(j.name);
  for (const ThrusterModel& t : plant_.thrusters()) {
    thrusters.push_back(t.name);
    limits.push_back(t.inputLimit());
  }
  writeOutputStrings(s, D::kLinkNames, links);
  writeOutputStrings(s, D::kJointNames, joints);
  writeOutputStrings(s, D::kThrusterNames, thrusters);
  if (k > 0) writeOutputArray(s, D::kThrustLimits, sizes, limits, actuators);
  if (k > 0) {
    // Which input is a force and which a torque: per column, on every thrust dataset.
    for (const D thrust : {D::kThrustCommand, D::kThrust}) {
      s.setAttributeStrings(outputPath(thrust),
                            outputAttributeName(OutputAttribute::kActuatorTypes), types);
      s.setAttributeStrings(outputPath(thrust),
                            outputAttributeName(OutputAttribute::kComponentUnits), units);
    }
  }
  control_.declareSignals(sink_);
  for (size_t i = 0; i < plant_tasks_.size(); ++i) {
    const Task& task = plant_tasks_[i];
    OutputDeclaration d;
    d.task = task.name();
    d.units = taskUnitsText(task);
    sizes.task_dimension = task.dimension();
    ch_plant_task_.push_back(declareOutput(s, D::kTaskValuePlant, sizes, d));
  }
}

void Recorder::record(double t, const ClosedLoop::Signals& sig) {
  const PlantState& st = sig.plant;
  const int n = plant_.numJoints(), k = plant_.numThrusters(), L = plant_.numLinks();
  RecordSink& s = sink_;
  s.put(ch_.time, &t);
  s.put(ch_.position, st.config.p_world_base_m);
  const Quat& q = st.config.q_world_base;
  const Vec4 qv(q.w(), q.x(), q.y(), q.z());
  s.put(ch_.quaternion, qv);
  s.put(ch_.euler, eulerZYXFromRotation(q.toRotationMatrix()));
  s.put(ch_.joint_angle, st.config.joint_angles_rad);
  s.put(ch_.joint_rate, st.zeta.tail(n));
  s.put(ch_.velocity, st.zeta);
  if (options_.links) {
    updateKinematics(plant_, ws_, st.config);
    for (int i = 0; i < L; ++i)
      buffer_.segment<3>(3 * i) = ws_.T_world_link[i].p;
    s.put(ch_.link_position, buffer_.data());
    for (int i = 0; i < L; ++i)
      buffer_.segment<3>(3 * i) = eulerZYXFromRotation(ws_.T_world_link[i].R);
    s.put(ch_.link_euler, buffer_.data());
    for (int i = 0; i < L; ++i) {
      const Quat qi(ws_.T_world_link[i].R);
      buffer_.segment<4>(4 * i) << qi.w(), qi.x(), qi.y(), qi.z();
    }
    s.put(ch_.link_quaternion, buffer_.data());
  }
  const AppliedActuation& a = sig.applied;
  s.put(ch_.tau_command, a.tau_command);
  s.put(ch_.tau_applied, a.tau);
  const VecX gap = a.tau - a.tau_command;
  s.put(ch_.tau_error, gap);
  const VecX& u_cmd = sig.command.u;
  s.put(ch_.thrust_command, u_cmd.head(k));
  s.put(ch_.thrust, a.u.head(k));
  s.put(ch_.joint_torque_command, u_cmd.tail(n));
  s.put(ch_.joint_torque, sig.command.ideal ? VecX(a.tau.tail(n)) : VecX(a.u.tail(n)));
  VecX sat = VecX::Zero(k + n);
  if (!sig.command.ideal)
    for (int i = 0; i < k + n; ++i)
      sat[i] = std::abs(u_cmd[i]) > std::abs(a.u[i]) ? 1.0 : 0.0;
  s.put(ch_.saturated, sat);
  if (!plant_tasks_.empty()) {
    if (!options_.links) updateKinematics(plant_, ws_, st.config);
    for (size_t i = 0; i < plant_tasks_.size(); ++i) {
      plant_tasks_[i].value(ws_, st.config, plant_task_value_[i]);
      s.put(ch_plant_task_[i], plant_task_value_[i]);
    }
  }
  control_.recordSignals(sink_);
  ++samples_;
  if (options_.flush_interval_s > 0.0) {
    const double now =
        std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
    if (last_flush_wall_s_ == 0.0) last_flush_wall_s_ = now;
    if (now - last_flush_wall_s_ >= options_.flush_interval_s) {
      sink_.flush();
      last_flush_wall_s_ = now;
    }
  }
}

}  // namespace aiauv
