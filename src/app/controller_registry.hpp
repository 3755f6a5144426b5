#pragma once
// The controller types a scenario's `controller.type` names (docs/scenario.md, "Controller"):
// open_loop, kinematic_only, and one dynamic controller per registered velocity law
// (velocity_law_registry.hpp), in that order.
#include <functional>
#include <string>

#include "aiauv/app/registry.hpp"
#include "aiauv/model/robot_model.hpp"
#include "aiauv/sim/scenario.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

struct ControllerEntry {
  std::string name;
  ControllerType type = ControllerType::kOpenLoop;
  /// Reads the controller section's keys other than `type` into sc.
  std::function<void(const io::YamlNode& section, const RobotModel& controller_model,
                     Scenario& sc)>
      read;
};

const Registry<ControllerEntry>& controllerRegistry();

}  // namespace aiauv::app
