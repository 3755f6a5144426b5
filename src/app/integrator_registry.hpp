#pragma once
// The time integrators a scenario's `integrator.method` names (docs/scenario.md,
// "Integrator"): rk4, cvode_bdf, cvode_adams. The `integrator` section's keys are shared
// (IntegratorConfig); each entry adds its own checks, its defaults, how it builds itself and
// what the output records about it.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "aiauv/app/registry.hpp"
#include "aiauv/sim/integrator.hpp"
#include "aiauv/app/scenario.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::app {

struct IntegratorEntry {
  std::string name;
  /// Fixed steps of integrator.step_s: the scenario's limit on the number of steps applies.
  bool fixed_step = false;
  /// Base-quaternion renormalisation threshold when the scenario leaves it at 0.
  double default_quaternion_tolerance = 0.0;
  /// Method-specific settings and checks after the section is read (errors at its keys).
  void (*configure)(const io::YamlNode& section, IntegratorConfig& config) = nullptr;
  /// rhs is loop->rhs when loop is set (the runner); a method may use the loop's structure.
  std::unique_ptr<Integrator> (*make)(const IntegratorConfig& config, OdeRhs rhs, int size,
                                      ClosedLoop* loop) = nullptr;
  /// Root attributes of the output file describing the settings in use, in order.
  std::vector<std::pair<std::string, double>> (*attributes)(const IntegratorConfig& config) =
      nullptr;
};

const Registry<IntegratorEntry>& integratorRegistry();

}  // namespace aiauv::app
