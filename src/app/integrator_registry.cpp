#include "app/integrator_registry.hpp"

namespace aiauv::app {
namespace {

// ---- rk4 ------------------------------------------------------------------------------------

void configureRk4(const io::YamlNode& /*section*/, IntegratorConfig& /*config*/) {}

std::unique_ptr<Integrator> makeRk4(const IntegratorConfig& c, OdeRhs rhs, int size,
                                    ClosedLoop* /*loop*/) {
  return makeRk4Integrator(std::move(rhs), size, c.step_s);
}

std::vector<std::pair<std::string, double>> rk4Attributes(const IntegratorConfig& c) {
  return {{"integrator_step_s", c.step_s}};
}

// ---- CVODE (BDF, Adams) ---------------------------------------------------------------------

void configureBdf(const io::YamlNode& section, IntegratorConfig& c) {
  c.cvode.method = CvodeMethod::kBdf;
  if (c.cvode.max_order > 5) section.required("max_order").fail("BDF supports orders 1 to 5");
}

void configureAdams(const io::YamlNode& /*section*/, IntegratorConfig& c) {
  c.cvode.method = CvodeMethod::kAdams;
}

std::unique_ptr<Integrator> makeCvode(const IntegratorConfig& c, OdeRhs rhs, int size,
                                      ClosedLoop* /*loop*/) {
  return makeCvodeIntegrator(std::move(rhs), size, c.cvode);
}

std::vector<std::pair<std::string, double>> cvodeAttributes(const IntegratorConfig& c) {
  return {{"integrator_rtol", c.cvode.rtol},
          {"integrator_atol", c.cvode.atol},
          {"integrator_max_step_s", c.cvode.max_step_s},
          {"integrator_min_mean_step_s", c.cvode.min_mean_step_s},
          {"integrator_mean_step_window", static_cast<double>(c.cvode.mean_step_window)}};
}

// ---- sliding_mode (docs/integrators.md) -----------------------------------------------------

void configureSlidingMode(const io::YamlNode& /*section*/, IntegratorConfig& c) {
  c.sliding_mode.step_s = c.step_s;
}

std::unique_ptr<Integrator> makeSlidingMode(const IntegratorConfig& c, OdeRhs rhs, int size,
                                            ClosedLoop* loop) {
  SlidingModeSettings s = c.sliding_mode;
  s.step_s = c.step_s;
  return makeSlidingModeIntegrator(std::move(rhs), size, s, loop);
}

std::vector<std::pair<std::string, double>> slidingModeAttributes(const IntegratorConfig& c) {
  return {{"integrator_step_s", c.step_s},
          {"integrator_gain_interval_s", c.sliding_mode.gain_interval_s},
          {"integrator_newton_tolerance", c.sliding_mode.newton_tolerance},
          {"integrator_reaching_ratio", c.sliding_mode.reaching_ratio},
          {"integrator_reaching_substeps", static_cast<double>(c.sliding_mode.reaching_substeps)}};
}

}  // namespace

const Registry<IntegratorEntry>& integratorRegistry() {
  static const Registry<IntegratorEntry> registry(
      "integrator", {
                        {"rk4", true, 1e-9, &configureRk4, &makeRk4, &rk4Attributes},
                        {"cvode_bdf", false, 1e-6, &configureBdf, &makeCvode, &cvodeAttributes},
                        {"cvode_adams", false, 1e-6, &configureAdams, &makeCvode,
                         &cvodeAttributes},
                        {"sliding_mode", true, 1e-9, &configureSlidingMode, &makeSlidingMode,
                         &slidingModeAttributes},
                    });
  return registry;
}

}  // namespace aiauv::app
