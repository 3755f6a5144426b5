// A velocity-law plug-in for the loader's error paths and for states and signals through the
// plug-in interface: tau = -k s - k_i z with z' = s (one state per component, recorded as
// /control/faulty_integral). `fail_in` selects a failure: 1 the factory throws, 2 evaluate
// throws from its (fail_after_calls + 1)-th call on, 3 signals() throws, 4 a signal is declared
// at /time, 5 signalValue gives one value too many. Built again with
// AIAUV_TEST_PLUGIN_INTERFACE_VERSION to claim another interface version, and with
// AIAUV_TEST_PLUGIN_BAD_LIST to declare a default outside its range, and with
// AIAUV_TEST_PLUGIN_EXPORT_V3 to export only a version-3 entry point.
#include <atomic>
#include <stdexcept>

#include "aiauv/control/velocity_law_plugin.hpp"

namespace {

using aiauv::VecX;

class FaultyLaw final : public aiauv::VelocityLaw {
 public:
  FaultyLaw(int dim, VecX k, VecX k_i, int fail_in, long fail_after)
      : dim_(dim), k_(std::move(k)), k_i_(std::move(k_i)), fail_in_(fail_in),
        fail_after_(fail_after) {}

  const char* name() const override { return "faulty"; }
  int dim() const override { return dim_; }
  int numStates() const override { return dim_; }
  void initialState(Eigen::Ref<VecX> state) const override { state.setZero(); }
  aiauv::VelocityLawNeeds needs() const override { return {}; }
  double defaultRestoringScale() const override { return 0.0; }
  void evaluate(const aiauv::VelocityLawInputs& in, const Eigen::Ref<const VecX>& state,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> state_dot) const override {
    if (fail_in_ == 2 && calls_.fetch_add(1) >= fail_after_)
      throw std::runtime_error("the faulty law gives up");
    tau = -k_.cwiseProduct(*in.s) - k_i_.cwiseProduct(state);
    state_dot = *in.s;
  }
  std::vector<aiauv::VelocityLawSignal> signals() const override {
    if (fail_in_ == 3) throw std::runtime_error("the faulty law forgot its signals");
    return {{fail_in_ == 4 ? "/time" : "/control/faulty_integral", dim_, "m, rad",
             "integral of s"}};
  }
  void signalValue(int /*signal*/, const Eigen::Ref<const VecX>& state, VecX& out) const override {
    out = state;
    if (fail_in_ == 5) out.conservativeResize(state.size() + 1);
  }

 private:
  int dim_;
  VecX k_, k_i_;
  int fail_in_;
  long fail_after_;
  mutable std::atomic<long> calls_{0};
};

const aiauv::PluginParameter kParameters[] = {
    {"k", aiauv::PluginParameterSize::kPerComponent, true, 0.0, 0.0, 100.0, "gain [N s/m]"},
#ifdef AIAUV_TEST_PLUGIN_BAD_LIST
    {"k_i", aiauv::PluginParameterSize::kPerComponent, false, 1e6, 0.0, 100.0, "integral gain"},
#else
    {"k_i", aiauv::PluginParameterSize::kPerComponent, false, 0.0, 0.0, 100.0, "integral gain"},
#endif
    {"fail_in", aiauv::PluginParameterSize::kScalar, false, 0.0, 0.0, 5.0,
     "0 none, 1 the factory, 2 evaluate, 3 signals, 4 a signal at /time, 5 a signal's size"},
    {"fail_after_calls", aiauv::PluginParameterSize::kScalar, false, 0.0, 0.0, 1e9,
     "evaluations before evaluate fails"},
};

aiauv::VelocityLaw* create(int dim, const aiauv::PluginParameters& p) {
  const double fail_in = p.scalar("fail_in");
  if (fail_in == 1.0) throw std::invalid_argument("the faulty factory refuses to build");
  return new FaultyLaw(dim, p.values("k"), p.values("k_i"), static_cast<int>(fail_in),
                       static_cast<long>(p.scalar("fail_after_calls")));
}

aiauv::VelocityLawPlugin makePlugin() {
  aiauv::VelocityLawPlugin plugin = {AIAUV_VELOCITY_LAW_PLUGIN_BUILD,
                                     "faulty",
                                     "a law that fails on request",
                                     kParameters,
                                     4,
                                     &create};
#ifdef AIAUV_TEST_PLUGIN_INTERFACE_VERSION
  plugin.build.interface_version = AIAUV_TEST_PLUGIN_INTERFACE_VERSION;
#endif
  return plugin;
}

const aiauv::VelocityLawPlugin kPlugin = makePlugin();

}  // namespace

#ifdef AIAUV_TEST_PLUGIN_EXPORT_V3
// As a plug-in of a later interface version would: only that version's entry point.
extern "C" const aiauv::VelocityLawPlugin* aiauv_velocity_law_plugin_v3() { return &kPlugin; }
#else
extern "C" const aiauv::VelocityLawPlugin* aiauv_velocity_law_plugin_v2() { return &kPlugin; }
#endif
