// A velocity-law plug-in that reads two dynamics stages of the controller's model no built-in
// law reads, through VelocityLawInputs::model_stages only: M_hat by CRBA (Stage::kMassMatrix)
// and the link twists (Stage::kVelocities). tau = g_hat - M_hat (K_d s + K sat(s / phi)), and
// the base components damped by d times the first link's body twist relative to the water
// (an illustration of a term from another stage, not a law to use). The closed loop must give
// it those stages without any change outside this file, and the plant must reuse the twists
// (tests/sim/test_closed_loop_stages.cpp).
#include <memory>

#include "aiauv/control/velocity_law_plugin.hpp"
#include "aiauv/dynamics/workspace.hpp"

namespace {

using aiauv::VecX;

double saturate(double x) {
  return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x);
}

class MassWeightedSmc final : public aiauv::VelocityLaw {
 public:
  MassWeightedSmc(int dim, VecX k, VecX k_d, VecX phi, double d)
      : dim_(dim), k_(std::move(k)), k_d_(std::move(k_d)), phi_(std::move(phi)), d_(d) {}

  const char* name() const override { return "stage_law_plugin"; }
  int dim() const override { return dim_; }
  int numStates() const override { return 0; }
  void initialState(Eigen::Ref<VecX> /*state*/) const override {}
  aiauv::VelocityLawNeeds needs() const override { return {false, true, false}; }
  double defaultRestoringScale() const override { return 1.0; }
  void evaluate(const aiauv::VelocityLawInputs& in, const Eigen::Ref<const VecX>& /*state*/,
                Eigen::Ref<VecX> tau, Eigen::Ref<VecX> /*state_dot*/) const override {
    const VecX& s = *in.s;
    VecX v(dim_);
    for (Eigen::Index i = 0; i < dim_; ++i)
      v[i] = k_d_[i] * s[i] + k_[i] * saturate(s[i] / phi_[i]);
    const aiauv::DynamicsWorkspace& ws = in.model_stages->stage(aiauv::Stage::kMassMatrix);
    tau = *in.g_hat - ws.mass_matrix * v;
    const aiauv::DynamicsWorkspace& twists = in.model_stages->stage(aiauv::Stage::kVelocities);
    tau.head<6>() -= d_ * twists.nu_rel_link[0];
  }

 private:
  int dim_;
  VecX k_, k_d_, phi_;
  double d_;
};

const aiauv::PluginParameter kParameters[] = {
    {"k", aiauv::PluginParameterSize::kPerComponent, true, 0.0, 1e-12, 1e9,
     "switching gain K [1/s^2, 1/s^2]"},
    {"k_d", aiauv::PluginParameterSize::kPerComponent, false, 0.0, 0.0, 1e9,
     "linear gain K_d [1/s, 1/s]"},
    {"phi", aiauv::PluginParameterSize::kPerComponent, true, 0.0, 1e-12, 1e9,
     "boundary-layer width [m/s, rad/s]"},
    {"d", aiauv::PluginParameterSize::kScalar, false, 0.0, 0.0, 1e9,
     "damping of the first link's water-relative twist [N s/m]"},
};

aiauv::VelocityLaw* create(int dim, const aiauv::PluginParameters& p) {
  return new MassWeightedSmc(dim, p.values("k"), p.values("k_d"), p.values("phi"), p.scalar("d"));
}

const aiauv::VelocityLawPlugin kPlugin = {
    AIAUV_VELOCITY_LAW_PLUGIN_BUILD,
    "stage_law_plugin",
    "mass-weighted sliding-mode control reading M_hat and the link twists (a test of stages)",
    kParameters,
    4,
    &create,
};

}  // namespace

extern "C" const aiauv::VelocityLawPlugin* aiauv_velocity_law_plugin_v2() {
  return &kPlugin;
}
