// Loads a scenario with the installed libraries (aiauv::aiauv) and prints its controller and,
// for a plug-in law, the library it came from: a program of one's own on the simulator.
#include <iostream>

#include "aiauv/app/scenario_loader.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: check_scenario SCENARIO.yaml\n";
    return 2;
  }
  try {
    const aiauv::Scenario sc = aiauv::loadScenario(argv[1]);
    std::cout << sc.name << ": controller " << sc.controller_name;
    if (sc.velocity_law_plugin)
      std::cout << " (" << sc.velocity_law_plugin->name << " from "
                << sc.velocity_law_plugin->library << ")";
    std::cout << "\n";
  } catch (const aiauv::InputError& e) {
    std::cerr << e.what() << "\n";
    return 3;
  }
  return 0;
}
