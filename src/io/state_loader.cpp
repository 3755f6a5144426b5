#include "aiauv/io/state_loader.hpp"

#include "io/robot_yaml.hpp"
#include "io/state_schema.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv {
namespace io {

// The keys, their ranges, the rule between quaternion and euler and the quaternion's norm are
// declared once in io/state_schema.cpp.
PlantState readPlantState(const YamlNode& node, const RobotModel& model) {
  PlantState state = PlantState::zero(model);
  stateSchema().read(node, state, StateReadContext{&model});
  return state;
}

}  // namespace io

PlantState parsePlantState(const std::string& yaml_text, const std::string& source_name,
                           const RobotModel& model) {
  return io::rethrowYamlErrors(source_name, [&] {
    return io::readPlantState(io::parseString(yaml_text, source_name), model);
  });
}

const std::vector<std::string>& stateFileKeys() {
  static const std::vector<std::string> keys = io::stateSchema().keys();
  return keys;
}

PlantState loadPlantState(const std::string& path, const RobotModel& model) {
  return io::rethrowYamlErrors(path, [&] { return io::readPlantState(io::loadFile(path), model); });
}

}  // namespace aiauv
