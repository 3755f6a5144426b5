#include "aiauv/actuation/saturation.hpp"

#include <algorithm>
#include <stdexcept>

namespace aiauv {

void saturateInputs(const RobotModel& model, const Eigen::Ref<const VecX>& u_command,
                    Eigen::Ref<VecX> u) {
  if (u_command.size() != model.numInputs() || u.size() != model.numInputs())
    throw std::invalid_argument("saturateInputs: dimension mismatch");
  // The limits cached in the model; an unlimited joint's +infinity clamps nothing.
  const VecX& limit = model.inputLimits();  // N or N m
  for (Eigen::Index i = 0; i < u.size(); ++i)
    u[i] = std::clamp(u_command[i], -limit[i], limit[i]);
}

}  // namespace aiauv
