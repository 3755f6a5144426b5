#pragma once
// The controller types a scenario's `controller.type` names (docs/scenario.md, "Controller"):
// open_loop, kinematic_only, and one dynamic controller per registered velocity law
// (velocity_law_registry.hpp), then plugin and python, in that order. Each entry declares its
// `gains` and whether it loads a library; which keys of the controller section a type takes
// follows from that (app/controller_schema.hpp).
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "aiauv/app/registry.hpp"
#include "aiauv/app/scenario.hpp"
#include "aiauv/model/robot_model.hpp"
#include "aiauv/system/control_system.hpp"
#include "io/json_value.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

/// The `gains` map a controller type takes.
struct ControllerGains {
  io::Json json;          ///< its JSON Schema (a law's declared gains, a plug-in's parameters)
  bool required = false;  ///< the type needs the map
};

struct ControllerEntry {
  std::string name;
  ControllerType type = ControllerType::kOpenLoop;
  /// Its `gains`; none: the type takes no gains.
  std::optional<ControllerGains> gains;
  /// The law comes from the library `library` names (required).
  bool loads_library = false;
  /// Reads the type's law from the controller section (its gains, its library) into sc; empty
  /// for a type without a law. The section's other keys are the schema's (controller_schema).
  std::function<void(const io::YamlNode& section, const RobotModel& controller_model, Scenario& sc)>
      read;
  /// The control system of a loaded scenario (plant and controller models built from it).
  std::unique_ptr<ControlSystem> (*make)(const Scenario& sc, const RobotModel& plant,
                                         const RobotModel& controller_model) = nullptr;
};

const Registry<ControllerEntry>& controllerRegistry();

}  // namespace aiauv::app
