#pragma once
// Every stage of a DynamicsWorkspace, the actuation layer's B(q) included (dynamics/stages.hpp
// has the mechanism): what a consumer above this layer asks for.
#include "aiauv/dynamics/stages.hpp"

namespace aiauv {

/// Ensures each stage of the set for ws's state, in the stages' order.
void ensureStages(const RobotModel& model, DynamicsWorkspace& ws, StageSet stages);

}  // namespace aiauv
