#pragma once
// Closed loops of the paper scenarios for the tests of src/sim/closed_loop (the workspace loan
// and the stage stamps): a scenario by name, its control system as the app builds it, and
// random states around its initial one.
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/sim/closed_loop.hpp"
#include "app/controller_registry.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {

/// scenarios/SET/NAME.yaml, loaded.
inline Scenario paperScenario(const std::string& name, const std::string& set = "paper") {
  return loadScenario(sourcePath("scenarios/" + set + "/" + name + ".yaml"));
}

/// The scenario's control system, built by its controller type as the app builds it.
inline std::unique_ptr<ControlSystem> makeControl(const Scenario& sc, const RobotModel& plant,
                                                  const RobotModel& controller_model) {
  return app::controllerRegistry().at(sc.controller_name).make(sc, plant, controller_model);
}

/// count random (t, x) around the scenario's initial state: every state component moved by up to
/// 0.3 (configuration, velocities, filter and law states alike), the quaternion renormalised,
/// t in [0, 40] s; the same draws for the same seed.
inline std::vector<std::pair<double, VecX>> randomStates(const ClosedLoop& loop,
                                                         const Scenario& sc, int count,
                                                         unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const VecX x0 = loop.initialState(0.0, sc.initial_state);
  std::vector<std::pair<double, VecX>> out;
  for (int k = 0; k < count; ++k) {
    VecX x = x0;
    for (int i = 0; i < x.size(); ++i)
      x[i] += 0.3 * U(rng);
    x.segment<4>(3).normalize();
    out.emplace_back(20.0 * (U(rng) + 1.0), x);
  }
  return out;
}

}  // namespace aiauv::test
