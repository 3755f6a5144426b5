// The built-in joint_configuration task (src/kinematic_control/task.cpp) as a task plug-in,
// written against the public plug-in interface only: sigma = the selected joint angles,
// sigma_tilde = sigma_d - sigma (not wrapped), J = the joints' columns of zeta. Parameters:
// `first` and `count` select joints first .. first + count - 1; `rates` (0 or 1) says whether the
// plug-in gives J_dot and d/dt sigma_tilde (tests/app/test_task_plugin.cpp refuses an exact
// zeta_r_dot without them); `throw_at_s` > 0 makes value() throw (a failure during the run)
// once joint `first` has moved by more than that from zero, to test the run's failure path.
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "aiauv/control/task_plugin.hpp"

namespace {

using aiauv::MatX;
using aiauv::VecX;

class JointTask final : public aiauv::TaskFunction {
 public:
  JointTask(const aiauv::RobotModel& model, int first, int count, bool rates, double throw_at)
      : first_(first), count_(count), rates_(rates), throw_at_(throw_at) {
    for (int i = 0; i < count; ++i)
      names_.push_back(model.joints().at(static_cast<size_t>(first + i)).name);
  }

  int dimension() const override { return count_; }
  const char* componentName(int i) const override {
    return names_.at(static_cast<size_t>(i)).c_str();
  }
  bool isAngle(int /*i*/) const override { return true; }
  bool isWrapped(int /*i*/) const override { return false; }
  void value(const aiauv::DynamicsWorkspace& /*ws*/, const aiauv::Configuration& config,
             Eigen::Ref<VecX> sigma) const override {
    if (throw_at_ > 0.0 && std::abs(config.joint_angles_rad[first_]) > throw_at_)
      throw std::runtime_error("joint beyond the test's limit");
    for (int i = 0; i < count_; ++i)
      sigma[i] = config.joint_angles_rad[first_ + i];
  }
  void error(const aiauv::DynamicsWorkspace& /*ws*/, const Eigen::Ref<const VecX>& desired,
             const Eigen::Ref<const VecX>& sigma, Eigen::Ref<VecX> err) const override {
    for (int i = 0; i < count_; ++i)
      err[i] = desired[i] - sigma[i];
  }
  void jacobian(const aiauv::RobotModel& /*model*/, const aiauv::DynamicsWorkspace& /*ws*/,
                Eigen::Ref<MatX> J) const override {
    J.setZero();
    for (int i = 0; i < count_; ++i)
      J(i, 6 + first_ + i) = 1.0;
  }
  bool hasRates() const override { return rates_; }
  void jacobianRate(const aiauv::RobotModel& /*model*/, const aiauv::DynamicsWorkspace& /*ws*/,
                    Eigen::Ref<MatX> J_dot) const override {
    J_dot.setZero();
  }
  void errorRate(const aiauv::DynamicsWorkspace& /*ws*/, const Eigen::Ref<const VecX>& zeta,
                 const Eigen::Ref<const VecX>& desired_dot, const Eigen::Ref<const VecX>& /*e*/,
                 Eigen::Ref<VecX> error_dot) const override {
    for (int i = 0; i < count_; ++i)
      error_dot[i] = desired_dot[i] - zeta[6 + first_ + i];
  }

 private:
  int first_, count_;
  bool rates_;
  double throw_at_;
  std::vector<std::string> names_;
};

const aiauv::PluginParameter kParameters[] = {
    {"first", aiauv::PluginParameterSize::kScalar, true, 0.0, 0.0, 1e3,
     "index of the first joint (0 = the first joint)"},
    {"count", aiauv::PluginParameterSize::kScalar, false, 1.0, 0.0, 1e3,
     "number of joints (0 is refused by the loader: a task has a component)"},
    {"rates", aiauv::PluginParameterSize::kScalar, false, 1.0, 0.0, 1.0,
     "1: give J_dot and the error rate (exact zeta_r_dot), 0: do not"},
    {"throw_at", aiauv::PluginParameterSize::kScalar, false, 0.0, 0.0, 10.0,
     "> 0: value() throws once |q_first| exceeds it [rad]"},
};

aiauv::TaskFunction* create(const aiauv::RobotModel& model, const aiauv::PluginParameters& p) {
  const int first = static_cast<int>(p.scalar("first"));
  const int count = static_cast<int>(p.scalar("count"));
  if (first + count > model.numJoints())
    throw std::invalid_argument("joints " + std::to_string(first) + " .. " +
                                std::to_string(first + count - 1) + " beyond the model's " +
                                std::to_string(model.numJoints()));
  return new JointTask(model, first, count, p.scalar("rates") != 0.0, p.scalar("throw_at"));
}

const aiauv::TaskPlugin kPlugin = {
    AIAUV_TASK_PLUGIN_BUILD, "joint_task_plugin", "consecutive joint angles (joint_configuration)",
    kParameters, 4, &create,
};

}  // namespace

extern "C" const aiauv::TaskPlugin* aiauv_task_plugin_v1() { return &kPlugin; }
