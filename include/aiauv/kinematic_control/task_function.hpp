#pragma once
// The task a task plug-in implements (the plug-in interface: aiauv/control/task_plugin.hpp,
// docs/extending.md). A Task of type plugin (task.hpp) calls it through this interface.
//
// A plug-in task gives sigma, sigma_tilde and the Jacobian J with sigma_dot = J zeta with respect
// to the model's zeta ([nu_base; q_dot], the base link's body twist first); the SRMTP changes the
// coordinates itself (coordinate_link). The set-point rate is fed forward as given (the rows of J
// are d/dt sigma). For the exact zeta_r_dot (controller.zeta_r_dot: exact, laws that use it) the
// task also gives J_dot and d/dt sigma_tilde; a task without them runs with central_difference.
//
// Every method is const and may be called from several threads at once (runs in threads): a
// task keeps no mutable state. The workspace the methods receive holds the poses
// (updateKinematics) and, for the rates, the link twists (updateVelocities) of the configuration
// they are called at.
#include <Eigen/Core>
#include <stdexcept>

#include "aiauv/dynamics/plant_state.hpp"
#include "aiauv/dynamics/workspace.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv {

/// A kinematic task of dimension m (docs/control.md, "Tasks"), written by a plug-in.
class TaskFunction {
 public:
  virtual ~TaskFunction() = default;

  /// m >= 1, fixed for the task's lifetime.
  virtual int dimension() const = 0;
  /// Component i's name in the run file and in messages ("x", "pitch", a joint's name).
  virtual const char* componentName(int i) const = 0;
  /// Whether component i is an angle: its value in rad (set-points in {deg: x}), else in m.
  virtual bool isAngle(int i) const = 0;
  /// Whether component i's error is wrapped to [-pi, pi) (reference filters then take the
  /// short way). A joint angle with limits is an angle that is not wrapped.
  virtual bool isWrapped(int i) const = 0;

  /// sigma (m values).
  virtual void value(const DynamicsWorkspace& ws, const Configuration& config,
                     Eigen::Ref<VecX> sigma) const = 0;
  /// sigma_tilde from the desired value and sigma (for eq. 7: zeta_r ~ J^+ (Lambda sigma_tilde)).
  virtual void error(const DynamicsWorkspace& ws, const Eigen::Ref<const VecX>& desired,
                     const Eigen::Ref<const VecX>& sigma, Eigen::Ref<VecX> error) const = 0;
  /// J: m x nv with respect to the model's zeta (every entry written).
  virtual void jacobian(const RobotModel& model, const DynamicsWorkspace& ws,
                        Eigen::Ref<MatX> J) const = 0;

  /// Whether jacobianRate and errorRate are implemented (the exact zeta_r_dot).
  virtual bool hasRates() const { return false; }
  /// J_dot = d/dt J while the configuration moves with zeta (ws.nu_link are its twists).
  virtual void jacobianRate(const RobotModel& /*model*/, const DynamicsWorkspace& /*ws*/,
                            Eigen::Ref<MatX> /*J_dot*/) const {
    throw std::logic_error("this task plug-in has no rates");
  }
  /// d/dt sigma_tilde for the configuration moving with zeta and the desired value with
  /// desired_dot; `error` is this configuration's sigma_tilde.
  virtual void errorRate(const DynamicsWorkspace& /*ws*/, const Eigen::Ref<const VecX>& /*zeta*/,
                         const Eigen::Ref<const VecX>& /*desired_dot*/,
                         const Eigen::Ref<const VecX>& /*error*/,
                         Eigen::Ref<VecX> /*error_dot*/) const {
    throw std::logic_error("this task plug-in has no rates");
  }
};

}  // namespace aiauv
