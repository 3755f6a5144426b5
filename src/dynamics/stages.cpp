#include "aiauv/dynamics/stages.hpp"

#include <stdexcept>
#include <string>

#include "aiauv/dynamics/generalized_forces.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/mass_matrix.hpp"

namespace aiauv {

void computeStage(const RobotModel& model, DynamicsWorkspace& ws, Stage s) {
  if (ws.isCurrent(s)) return;
  if (s == Stage::kActuationMatrix)
    throw std::invalid_argument(std::string("dynamics stages: the ") + stageName(s) +
                                " is computed by a higher layer (actuation/stages.hpp)");
  const StageSet required = stagePrerequisites(s);
  for (int k = 0; k < static_cast<int>(s); ++k)
    if (required.contains(static_cast<Stage>(k))) ensure(model, ws, static_cast<Stage>(k));
  switch (s) {
    case Stage::kKinematics:
      updateKinematics(model, ws, ws.configuration());
      return;
    case Stage::kVelocities:
      updateVelocities(model, ws, ws.velocity());
      return;
    case Stage::kRestoringWrenches:
      computeRestoringForce(model, ws);
      return;
    case Stage::kBiasWrenches:
      computeNonlinearLinkWrenches(model, ws);
      return;
    case Stage::kMassMatrix:
      computeMassMatrix(model, ws);
      return;
    case Stage::kActuationMatrix:
      return;  // refused above
  }
}

}  // namespace aiauv
