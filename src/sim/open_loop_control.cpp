#include "aiauv/sim/open_loop_control.hpp"

#include <algorithm>

namespace aiauv {

OpenLoopControl::OpenLoopControl(const RobotModel& model, OpenLoopConfig config)
    : n_thrusters_(model.numThrusters()),
      n_joints_(model.numJoints()),
      config_(std::move(config)) {}

std::vector<double> OpenLoopControl::eventTimes() const {
  std::vector<double> t;
  for (const Schedule* s :
       {&config_.thrust_n, &config_.joint_torque_nm, &config_.generalized_force})
    for (double b : s->breakpoints())
      t.push_back(b);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

void OpenLoopControl::evaluate(double t, const PlantState& /*measured*/,
                               const Eigen::Ref<const VecX>& /*xc*/, ActuatorCommand& cmd,
                               Eigen::Ref<VecX> /*xc_dot*/) {
  if (!config_.generalized_force.empty()) {
    cmd.ideal = true;
    cmd.has_tau = true;
    config_.generalized_force.evaluate(t, cmd.tau);
    cmd.u.setZero();
    return;
  }
  cmd.ideal = false;
  cmd.has_tau = false;
  config_.thrust_n.evaluate(t, cmd.u.head(n_thrusters_));
  config_.joint_torque_nm.evaluate(t, cmd.u.tail(n_joints_));
}

}  // namespace aiauv
