#pragma once
// The controller types a scenario's `controller.type` names (docs/scenario.md, "Controller"):
// open_loop, kinematic_only, and one dynamic controller per registered velocity law
// (velocity_law_registry.hpp), in that order.
#include <functional>
#include <memory>
#include <string>

#include "aiauv/app/registry.hpp"
#include "aiauv/model/robot_model.hpp"
#include "aiauv/system/control_system.hpp"
#include "aiauv/app/scenario.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

struct ControllerEntry {
  std::string name;
  ControllerType type = ControllerType::kOpenLoop;
  /// Reads the controller section's keys other than `type` into sc.
  std::function<void(const io::YamlNode& section, const RobotModel& controller_model,
                     Scenario& sc)>
      read;
  /// The control system of a loaded scenario (plant and controller models built from it).
  std::unique_ptr<ControlSystem> (*make)(const Scenario& sc, const RobotModel& plant,
                                         const RobotModel& controller_model) = nullptr;
};

const Registry<ControllerEntry>& controllerRegistry();

}  // namespace aiauv::app
