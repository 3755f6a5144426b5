// The paper's first-order SMC (eq. 20) as a velocity-law plug-in, written against the public
// plug-in interface only: tau = g_hat - K_d s - K sat(s / phi). The operations are those of the
// built-in FirstOrderSmc (src/control/velocity_controllers.cpp) in the same order, so that a run
// with this plug-in equals the built-in's to the bit (tests/app/test_velocity_law_plugin.cpp).
#include <memory>

#include "aiauv/control/velocity_law_plugin.hpp"

namespace {

using aiauv::VecX;

double saturate(double x) { return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x); }

class PluginSmc final : public aiauv::VelocityLaw {
 public:
  PluginSmc(int dim, VecX k, VecX k_d, VecX phi)
      : dim_(dim), k_(std::move(k)), k_d_(std::move(k_d)), phi_(std::move(phi)) {}

  const char* name() const override { return "smc_plugin"; }
  int dim() const override { return dim_; }
  int numStates() const override { return 0; }
  void initialState(Eigen::Ref<VecX> /*state*/) const override {}
  aiauv::VelocityLawNeeds needs() const override { return {false, true, false}; }
  double defaultRestoringScale() const override { return 1.0; }  // eq. 20 has g_hat
  void evaluate(const aiauv::VelocityLawInputs& in, const Eigen::Ref<const VecX>& /*state*/,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> /*state_dot*/) const override {
    const VecX& s = *in.s;
    const VecX& g_hat = *in.g_hat;
    for (Eigen::Index i = 0; i < dim_; ++i) {
      const double sw = saturate(s[i] / phi_[i]);
      tau[i] = g_hat[i] - k_d_[i] * s[i] - k_[i] * sw;
    }
  }

 private:
  int dim_;
  VecX k_, k_d_, phi_;
};

const aiauv::PluginParameter kParameters[] = {
    {"k", aiauv::PluginParameterSize::kPerComponent, true, 0.0, 1e-12, 1e9,
     "switching gain K [N, N m]"},
    {"k_d", aiauv::PluginParameterSize::kPerComponent, false, 0.0, 0.0, 1e9,
     "linear gain K_d [N s/m, N m s/rad]"},
    {"phi", aiauv::PluginParameterSize::kPerComponent, true, 0.0, 1e-12, 1e9,
     "boundary-layer width [m/s, rad/s]"},
};

aiauv::VelocityLaw* create(int dim, const aiauv::PluginParameters& p) {
  return new PluginSmc(dim, p.values("k"), p.values("k_d"), p.values("phi"));
}

const aiauv::VelocityLawPlugin kPlugin = {
    AIAUV_VELOCITY_LAW_PLUGIN_BUILD,
    "smc_plugin",
    "first-order sliding-mode control with a boundary layer (paper eq. 20)",
    kParameters,
    3,
    &create,
};

}  // namespace

#ifdef AIAUV_TEST_PLUGIN_INTERFACE_V1
// Built against the headers of interface version 1 (tests/plugins/interface_v1/).
extern "C" const aiauv::VelocityLawPlugin* aiauv_velocity_law_plugin_v1() { return &kPlugin; }
#else
extern "C" const aiauv::VelocityLawPlugin* aiauv_velocity_law_plugin_v2() { return &kPlugin; }
#endif
