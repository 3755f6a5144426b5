// A PD law with model-based restoring compensation, as a velocity-law plug-in of aiauv-sim:
//   tau = g_hat - K_p s - K_i z,   z' = s   (s = zeta - zeta_r, one state per component)
// K_p acts on the velocity error, K_i on its integral (the position-like error), and g_hat is the
// controller model's gravity and buoyancy. The integral is recorded as /control/pd_integral.
#include <utility>

#include "aiauv/control/velocity_law_plugin.hpp"

namespace {

using aiauv::VecX;

class PdRestoringLaw final : public aiauv::VelocityLaw {
 public:
  PdRestoringLaw(int dim, VecX k_p, VecX k_i)
      : dim_(dim), k_p_(std::move(k_p)), k_i_(std::move(k_i)) {}

  const char* name() const override { return "pd_restoring"; }
  int dim() const override { return dim_; }
  int numStates() const override { return dim_; }
  void initialState(Eigen::Ref<VecX> state) const override { state.setZero(); }
  // g_hat only: no zeta_r_dot, no M_hat/n_hat.
  aiauv::VelocityLawNeeds needs() const override { return {false, true, false}; }
  double defaultRestoringScale() const override { return 1.0; }
  void evaluate(const aiauv::VelocityLawInputs& in, const Eigen::Ref<const VecX>& z,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> z_dot) const override {
    const VecX& s = *in.s;
    tau = *in.g_hat - k_p_.cwiseProduct(s) - k_i_.cwiseProduct(z);
    z_dot = s;
  }
  std::vector<aiauv::VelocityLawSignal> signals() const override {
    return {{"/control/pd_integral", dim_, "m, rad", "integral of the velocity error s"}};
  }
  void signalValue(int /*signal*/, const Eigen::Ref<const VecX>& z, VecX& out) const override {
    out = z;
  }

 private:
  int dim_;
  VecX k_p_, k_i_;
};

const aiauv::PluginParameter kParameters[] = {
    {"k_p", aiauv::PluginParameterSize::kPerComponent, true, 0.0, 0.0, 1e9,
     "gain on the velocity error [N s/m, N m s/rad]"},
    {"k_i", aiauv::PluginParameterSize::kPerComponent, false, 0.0, 0.0, 1e9,
     "gain on its integral [N/m, N m/rad]"},
};

aiauv::VelocityLaw* create(int dim, const aiauv::PluginParameters& p) {
  return new PdRestoringLaw(dim, p.values("k_p"), p.values("k_i"));
}

const aiauv::VelocityLawPlugin kPlugin = {
    AIAUV_VELOCITY_LAW_PLUGIN_BUILD,
    "pd_restoring",
    "PD on the velocity error and its integral, with model-based restoring compensation",
    kParameters,
    2,
    &create,
};

}  // namespace

extern "C" const aiauv::VelocityLawPlugin* aiauv_velocity_law_plugin_v2() { return &kPlugin; }
