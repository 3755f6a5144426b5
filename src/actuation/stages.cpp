#include "aiauv/actuation/stages.hpp"

#include "aiauv/actuation/thruster_map.hpp"

namespace aiauv {

void ensureStages(const RobotModel& model, DynamicsWorkspace& ws, StageSet stages) {
  for (int k = 0; k < kNumStages; ++k) {
    const auto s = static_cast<Stage>(k);
    if (!stages.contains(s)) continue;
    if (s == Stage::kActuationMatrix)
      ensureActuationMatrix(model, ws);
    else
      ensure(model, ws, s);
  }
}

}  // namespace aiauv
