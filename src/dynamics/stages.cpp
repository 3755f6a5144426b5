#include "aiauv/dynamics/stages.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"

namespace aiauv {

namespace {

/// Ensures the prerequisites of stage S: known at compile time, so the checks are unrolled (no
/// loop over the stages per computation).
template <Stage S, int... K>
void ensurePrerequisites(const RobotModel& model, DynamicsWorkspace& ws,
                         std::integer_sequence<int, K...>) {
  [[maybe_unused]] constexpr StageSet required = stagePrerequisites(S);
  (
      [&] {
        if constexpr (required.contains(static_cast<Stage>(K)))
          ensure(model, ws, static_cast<Stage>(K));
      }(),
      ...);
}

template <Stage S>
void ensurePrerequisites(const RobotModel& model, DynamicsWorkspace& ws) {
  ensurePrerequisites<S>(model, ws, std::make_integer_sequence<int, static_cast<int>(S)>{});
}

}  // namespace

void computeStage(const RobotModel& model, DynamicsWorkspace& ws, Stage s) {
  if (ws.isCurrent(s)) return;
  switch (s) {
    case Stage::kKinematics:
      ensurePrerequisites<Stage::kKinematics>(model, ws);
      return updateKinematics(model, ws, ws.configuration());
    case Stage::kVelocities:
      ensurePrerequisites<Stage::kVelocities>(model, ws);
      return updateVelocities(model, ws, ws.velocity());
    case Stage::kRestoringWrenches:
      ensurePrerequisites<Stage::kRestoringWrenches>(model, ws);
      return computeRestoringForce(model, ws);
    case Stage::kBiasWrenches:
      ensurePrerequisites<Stage::kBiasWrenches>(model, ws);
      return computeNonlinearLinkWrenches(model, ws);
    case Stage::kMassMatrix:
      ensurePrerequisites<Stage::kMassMatrix>(model, ws);
      return computeMassMatrix(model, ws);
    case Stage::kActuationMatrix:
      break;
  }
  throw std::invalid_argument(std::string("dynamics stages: the ") + stageName(s) +
                              " is computed by a higher layer (actuation/stages.hpp)");
}

}  // namespace aiauv
