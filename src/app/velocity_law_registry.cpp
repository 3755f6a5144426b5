#include "app/velocity_law_registry.hpp"

#include <stdexcept>

#include "aiauv/control/velocity_controllers.hpp"
#include "app/yaml_values.hpp"

namespace aiauv::app {
namespace {

using io::at;
using io::FieldType;
using io::Member;
using io::nonNegative;
using io::positive;
using io::Range;
using io::YamlNode;

/// "number or 6 + n numbers, each in (0, 1e9]": a gain's type column.
std::string gainTypeText(const Range& range) {
  const std::string bound = io::docNumber(range.max) + "]";
  return std::string("number or 6 + n numbers, each in ") +
         (range.rule == Range::Rule::kPositive ? "(0, " : "[0, ") + bound;
}

/// A gain: one number for every component of ζ or one per component (readGain), each within
/// range (positive(kMaxGain) or nonNegative(kMaxGain)).
template <typename Gains>
io::Field<Gains, GainsContext>& gain(GainsSchema<Gains>& s, std::string key, Member<Gains, VecX> m,
                                     Range range, std::string unit, std::string doc) {
  return s
      .template custom<VecX>(std::move(key), m, FieldType::kNumberOrList, std::move(unit), range,
                             std::move(doc),
                             [range](const YamlNode& v, const Gains&, const GainsContext& c) {
                               return readGain(v, c.nv, range);
                             })
      .typeText(gainTypeText(range));
}

const Range kPositiveGain = positive(kMaxGain);
const Range kNonNegativeGain = nonNegative(kMaxGain);

GainsSchema<SmcGains> makeSmcGains() {
  using G = SmcGains;
  GainsSchema<G> s("gains.smc");
  gain(s, "k", at(&G::k), kPositiveGain, "N, N m", "K, the switching gain of K sat(s/φ)")
      .required();
  gain(s, "k_d", at(&G::k_d), kNonNegativeGain, "", "K_d, the linear gain of K_d s").required();
  gain(s, "phi", at(&G::phi), kPositiveGain, "m/s, rad/s", "φ, the boundary layer of sat(s/φ)")
      .defaultText("**required** unless `ideal_sign`");
  s.boolean("ideal_sign", at(&G::ideal_sign),
            "sgn(s) instead of sat(s/φ) (sgn(0) = +1); `phi` may then be left out");
  s.finally([](const YamlNode& node, G& g, const GainsContext& c) {
    if (node.has("phi")) return;
    if (!g.ideal_sign) node.required("phi");  // missing: an error at the map
    g.phi = VecX::Ones(c.nv);                 // unused by the ideal sign
  });
  return s;
}

GainsSchema<GstaGains> makeGstaGains() {
  using G = GstaGains;
  GainsSchema<G> s("gains.gsta");
  gain(s, "beta", at(&G::beta), kPositiveGain, "", "β of φ₁(s) = ⌈s⌋^½ + β s").required();
  gain(s, "epsilon", at(&G::epsilon), kPositiveGain, "", "ε of k₂ = 2εk₁ + λ + 4ε²").required();
  gain(s, "lambda", at(&G::lambda), kPositiveGain, "", "λ of k₂ = 2εk₁ + λ + 4ε²").required();
  gain(s, "gamma1", at(&G::gamma1), kPositiveGain, "", "γ₁ of the adaptation k̇₁ = ω₁ √(γ₁/2)")
      .required();
  gain(s, "omega1", at(&G::omega1), kPositiveGain, "", "ω₁ of the adaptation k̇₁ = ω₁ √(γ₁/2)")
      .required();
  gain(s, "alpha_m", at(&G::alpha_m), kPositiveGain, "m/s, rad/s",
       "α_m, the dead band of the adaptation: k₁,ᵢ grows while |sᵢ| > α_m,ᵢ")
      .required();
  gain(s, "k1_0", at(&G::k1_0), kPositiveGain, "",
       "k₁(0), the adaptive gain's initial value "
       "(not in the paper)")
      .required();
  s.custom<GstaSign>("sign", at(&G::sign), FieldType::kChoice, "", io::anyValue(),
                     "how ⌈s⌋⁰ and ⌈s⌋^½ are evaluated: `exact` as written (fixed-step RK4 "
                     "only), `band` or `smooth` regularised within `sign_band` (for CVODE), "
                     "see below",
                     [](const YamlNode& form, const G&, const GainsContext&) {
                       const std::string name = form.asString();
                       if (name == "exact") return GstaSign::kExact;
                       if (name == "band") return GstaSign::kBand;
                       if (name == "smooth") return GstaSign::kSmooth;
                       form.fail("unknown GSTA sign form '" + name + "' (exact, band, smooth)");
                     })
      .typeText("`exact`, `band` or `smooth`")
      .defaultText("`exact`")
      .json(io::Json::object()
                .set("enum", io::Json::strings({"exact", "band", "smooth"}))
                .set("default", "exact"));
  s.custom<VecX>("sign_band", at(&G::sign_band), FieldType::kNumberOrList, "m/s, rad/s",
                 kPositiveGain,
                 "δ, the half-width of the regularisation band, at most 0.1 `alpha_m` in each "
                 "component",
                 [](const YamlNode& v, const G& g, const GainsContext& c) {
                   if (g.sign == GstaSign::kExact) v.fail("sign_band needs sign: band or smooth");
                   return readGain(v, c.nv, kPositiveGain);
                 })
      .typeText(gainTypeText(kPositiveGain))
      .defaultText("**required** with `band` or `smooth`; refused with `exact`");
  s.finally([](const YamlNode& node, G& g, const GainsContext&) {
    if (g.sign != GstaSign::kExact) node.required("sign_band");  // missing: an error at the map
  });
  return s;
}

GainsSchema<PidGains> makePidGains() {
  using G = PidGains;
  GainsSchema<G> s("gains.pid");
  gain(s, "k_p", at(&G::k_p), kPositiveGain, "", "the proportional gain on s").required();
  gain(s, "k_i", at(&G::k_i), kNonNegativeGain, "", "the integral gain on ∫s dt").required();
  gain(s, "k_d", at(&G::k_d), kNonNegativeGain, "",
       "multiplies ζ̇_r, a reference-acceleration feed-forward")
      .required();
  return s;
}

GainsSchema<FeedbackLinearisationGains> makeFeedbackLinearisationGains() {
  using G = FeedbackLinearisationGains;
  GainsSchema<G> s("gains.feedback_linearisation");
  gain(s, "k_p", at(&G::k_p), kPositiveGain, "1/s",
       "the rate of s's decay: ṡ = −k_p s with a perfect model")
      .required();
  return s;
}

/// The law's constructor checks what the reader has not (sizes, signs); its message is
/// reported at the gains map.
template <typename Law, typename Gains>
std::shared_ptr<const VelocityLaw> build(const YamlNode& gains, int nv, Gains g) {
  try {
    return std::make_shared<const Law>(nv, std::move(g));
  } catch (const std::invalid_argument& e) {
    gains.fail(e.what());
  }
}

/// A law's entry: its name, its declared gains and a build that reads them.
template <typename Law, typename Gains>
VelocityLawEntry entry(GainsSchema<Gains> (*declare)()) {
  auto schema = std::make_shared<const GainsSchema<Gains>>(declare());
  return {Law::kName, schema->info(), [schema](const YamlNode& node, int nv) {
            Gains gains;
            schema->read(node, gains, GainsContext{nv});
            return build<Law>(node, nv, std::move(gains));
          }};
}

}  // namespace

const Registry<VelocityLawEntry>& velocityLawRegistry() {
  // One line per law; the names are those the laws report (VelocityLaw::name).
  static const Registry<VelocityLawEntry> registry(
      "velocity law", {
                          entry<FirstOrderSmc>(&makeSmcGains),
                          entry<AdaptiveGsta>(&makeGstaGains),
                          entry<Pid>(&makePidGains),
                          entry<FeedbackLinearisation>(&makeFeedbackLinearisationGains),
                      });
  return registry;
}

}  // namespace aiauv::app
