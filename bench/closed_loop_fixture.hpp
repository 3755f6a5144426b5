#pragma once
// A paper closed loop as the app builds it (scenario -> plant and controller models -> control
// system -> ClosedLoop), brought to a representative state of the paper run: the scenario's own
// (fast-variant) integrator advanced to t = 12 s, 2 s after the first set-point change, where
// the tasks move and every term of the law is active. Shared by the per-RHS benchmarks and the
// MuJoCo comparison (bench/mujoco/).
#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/model/robot_model.hpp"
#include "aiauv/sim/closed_loop.hpp"
#include "app/controller_registry.hpp"
#include "app/integrator_registry.hpp"

namespace aiauv::bench {

struct PaperClosedLoop {
  Scenario scenario;
  std::unique_ptr<RobotModel> plant, controller_model;
  std::unique_ptr<ControlSystem> control;
  std::unique_ptr<ClosedLoop> loop;
  double t = 0.0;
  VecX x, x_dot;

  /// relative_path: a scenario under the source tree, with `overrides` as --set would apply
  /// them; t_state_s: where the state is taken; `edit` changes the loaded scenario before the
  /// control system is built (a law put in place of the scenario's).
  explicit PaperClosedLoop(const std::string& relative_path,
                           const std::vector<ScenarioOverride>& overrides = {},
                           double t_state_s = 12.0,
                           const std::function<void(Scenario&)>& edit = {})
      : scenario(loadScenario(std::string(AIAUV_SOURCE_DIR) + "/" + relative_path, overrides)) {
    if (edit) edit(scenario);
    plant = std::make_unique<RobotModel>(scenario.robot);
    controller_model = std::make_unique<RobotModel>(scenario.controller_robot);
    control = app::controllerRegistry()
                  .at(scenario.controller_name)
                  .make(scenario, *plant, *controller_model);
    loop = std::make_unique<ClosedLoop>(*plant, *control, scenario.plant_options);
    loop->setSampled(scenario.control_timing.sampled);
    x = loop->initialState(0.0, scenario.initial_state);
    x_dot = VecX::Zero(x.size());
    ClosedLoop* l = loop.get();
    OdeRhs rhs = [l](double tt, const Eigen::Ref<const VecX>& xx, Eigen::Ref<VecX> dx) {
      l->rhs(tt, xx, dx);
    };
    auto integrator = app::integratorRegistry()
                          .at(scenario.integrator.method)
                          .make(scenario.integrator, std::move(rhs), loop->stateSize(), l);
    // Stop (and restart) at the set-point steps, as the run loop does.
    std::vector<double> stops = control->eventTimes();
    stops.push_back(t_state_s);
    integrator->reset(0.0, x);
    for (double stop : stops) {
      if (stop <= 0.0 || stop > t_state_s) continue;
      loop->setSegmentEnd(stop);
      integrator->advanceTo(stop, x);
      integrator->reset(stop, x);
    }
    loop->setSegmentEnd(std::numeric_limits<double>::infinity());
    t = t_state_s;
  }

  /// One right-hand side, alternately at x and at x with its first joint angle one ulp larger:
  /// every call sees a new state, as in a run, so that no stage of the workspace is current
  /// from the call before (dynamics/stages.hpp) and every call does a whole evaluation's work.
  void rhs() {
    if (x_next.size() != x.size()) {
      x_next = x;
      x_next[7] = std::nextafter(x[7], 1e9);
    }
    loop->rhs(t, next ? x_next : x, x_dot);
    next = !next;
  }
  VecX x_next;
  bool next = false;
};

}  // namespace aiauv::bench
