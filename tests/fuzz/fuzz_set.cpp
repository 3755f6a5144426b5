// The --set parser and its application to a scenario with file references (the input is one
// or more KEY=VALUE arguments, one per line). Every outcome must be a scenario or an InputError.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "aiauv/io/input_error.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string scenario = aiauv::fuzz::writeScratch(
      "set.yaml",
      "robot: robots/eelume_table1.yaml\nduration_s: 1\n"
      "kinematic_control: tasks/paper_three_tasks.yaml\ncontroller: controllers/smc.yaml\n");
  std::istringstream lines(std::string(reinterpret_cast<const char*>(data), size));
  try {
    std::vector<aiauv::ScenarioOverride> overrides;
    for (std::string line; std::getline(lines, line);)
      overrides.push_back(aiauv::parseOverride(line));
    aiauv::loadScenario(scenario, overrides);
  } catch (const aiauv::InputError&) {
  }
  return 0;
}
