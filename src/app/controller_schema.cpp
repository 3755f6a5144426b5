#include "app/controller_schema.hpp"

#include <string>
#include <utility>

#include "aiauv/model/robot_model.hpp"
#include "app/controller_registry.hpp"
#include "app/velocity_law_registry.hpp"
#include "app/yaml_values.hpp"

namespace aiauv::app {

namespace {

using io::YamlNode;

/// A key of the controller section that not every type takes, with its rule beside its
/// declaration: the types that take it and those that require it (from their registry
/// entries), and the loader's error where a type that does not take it finds it.
struct TypedKey {
  std::string key;
  bool (*takes)(const ControllerEntry&);
  bool (*needs)(const ControllerEntry&);
  std::string refused;
};

struct ControllerDeclaration {
  SectionSchema<Scenario> schema{"controller"};
  std::vector<TypedKey> typed;
};

bool loadsLibrary(const ControllerEntry& e) {
  return e.loads_library;
}
bool takesGains(const ControllerEntry& e) {
  return e.gains.has_value();
}
bool needsGains(const ControllerEntry& e) {
  return e.gains && e.gains->required;
}
bool hasLaw(const ControllerEntry& e) {
  return e.type == ControllerType::kDynamic;
}
bool never(const ControllerEntry&) {
  return false;
}

/// The names of the types for which rule holds, "a, b" (quoted: "`a`, `b`").
std::string typeNames(bool (*rule)(const ControllerEntry&), bool holds, bool quoted) {
  std::string out;
  for (const ControllerEntry& e : controllerRegistry().entries())
    if (rule(e) == holds) out += (out.empty() ? "" : ", ") + (quoted ? "`" + e.name + "`" : e.name);
  return out;
}

/// The default column's note of a typed key: who requires it, who refuses it (the other types,
/// when fewer take it than refuse it).
std::string typedText(const TypedKey& k) {
  int taking = 0, refusing = 0;
  for (const ControllerEntry& e : controllerRegistry().entries())
    ++(k.takes(e) ? taking : refusing);
  const std::string needed = typeNames(k.needs, true, true);
  std::string out = needed.empty() ? "" : "**required** for " + needed + "; ";
  return out + "refused by " +
         (taking < refusing ? "the other types" : typeNames(k.takes, false, true));
}

/// `restoring_compensation`: model (1), none (0), or a number k: the law uses k g_hat.
double readRestoringScale(const YamlNode& node) {
  if (node.isScalar() && (node.asString() == "model" || node.asString() == "none"))
    return node.asString() == "model" ? 1.0 : 0.0;
  if (node.isScalar() && node.isPlainScalar()) {
    try {
      return node.asDoubleInRange(-10.0, 10.0);
    } catch (const InputError&) {
    }
  }
  node.fail("expected 'model', 'none' or a scale factor in [-10, 10], got " + node.describe());
}

/// The allocation settings of a dynamic controller, read into its DynamicControlConfig.
DynamicControlConfig readAllocation(const YamlNode& node, const Scenario& sc,
                                    const ReadContext& context) {
  DynamicControlConfig dc = sc.dynamic_control;
  AllocationSection a;
  a.mode = dc.ideal_actuation                                   ? AllocationMode::kIdeal
           : dc.allocation.mode == AllocationDamping::kVariable ? AllocationMode::kVariable
                                                                : AllocationMode::kDamped;
  a.options = dc.allocation;
  allocationSchema().read(node, a, context);
  dc.ideal_actuation = a.mode == AllocationMode::kIdeal;
  dc.allocation = a.options;
  dc.allocation.mode = a.mode == AllocationMode::kVariable ? AllocationDamping::kVariable
                                                           : AllocationDamping::kConstant;
  return dc;
}

SectionSchema<AllocationSection> makeAllocation() {
  using C = AllocationSection;
  SectionSchema<C> s("allocation");
  s.choice<AllocationMode>(
      "mode", at(&C::mode),
      {{"damped", AllocationMode::kDamped},
       {"variable", AllocationMode::kVariable},
       {"ideal", AllocationMode::kIdeal}},
      "`damped`: eq. 32, T⁺ = Tᵀ(TTᵀ + qI)⁻¹ with q = `damping`; `variable`: q = `damping`·(1 − "
      "(σ_min(T)/`singular_threshold`)²) below the threshold, 0 above (exact when T has full "
      "rank; the SRMTP's law); `ideal`: the commanded generalized force is applied directly "
      "(paper Fig. 6)");
  s.number("damping", at(&C::options, &AllocationOptions::damping_squared), "",
           nonNegative(kMaxDamping),
           "q = λ², the damping *squared* (the SRMTP's `damping_max` is λ itself)");
  s.number("singular_threshold", at(&C::options, &AllocationOptions::singular_threshold), "",
           positive(kMaxDamping),
           "σ_min(T) below which `variable` damps (units of T: N/N and N m/N)");
  return s;
}

ControllerDeclaration makeController() {
  ControllerDeclaration c;
  SectionSchema<Scenario>& s = c.schema;
  const auto typed = [&c](const std::string& key, bool (*takes)(const ControllerEntry&),
                          bool (*needs)(const ControllerEntry&), std::string refused) {
    c.typed.push_back({key, takes, needs, std::move(refused)});
    return typedText(c.typed.back());
  };
  // The order of the keys is the order of the allowed-key list in messages.
  std::vector<std::pair<std::string, std::string>> types;
  for (const std::string& name : controllerRegistry().names())
    types.emplace_back(name, name);
  s.choice<std::string>(
       "type", at(&Scenario::controller_name), types,
       "`open_loop`: the [`open_loop`](#open_loop) schedules drive the plant. `kinematic_only`: "
       "the plant's velocity is set to the SRMTP's ζ_r (no dynamics, no actuators), the "
       "assumption ζ = ζ_r of the kinematic literature, as a baseline. The others: the SRMTP's "
       "ζ_r followed by a velocity-control law on s = ζ − ζ_r (paper eq. 13) and thruster "
       "allocation; `plugin` loads the law from a library, `python` takes one written in "
       "Python. All but `open_loop` need `kinematic_control` and no `open_loop`")
      .required();
  s.structure("library", "path", Json::object().set("type", "string").set("minLength", 1),
              "the velocity-law plug-in (a shared library, [docs/extending.md](extending.md)); "
              "a relative path is relative to the directory of the file that holds the key (the "
              "scenario, or the referenced controller file)")
      .defaultText(typed(
          "library", &loadsLibrary, &loadsLibrary,
          "only controller type " + typeNames(&loadsLibrary, true, false) + " loads a library"));
  s.structure("gains", "map", Json::object().set("type", "object"),
              "the law's gains: a built-in law's are below (each one number for every "
              "component of ζ or a list of 6 + n numbers: base u v w p q r, then the joints); "
              "`plugin`: the parameters the plug-in declares; `python`: a free map")
      .defaultText(typed("gains", &takesGains, &needsGains, "this controller type has no gains"));
  s.custom<DynamicControlConfig>(
       "allocation", at(&Scenario::dynamic_control), FieldType::kStructure, "", anyValue(),
       "the thruster allocation, see [`allocation`](#allocation)", &readAllocation)
      .typeText("map")
      .json(jsonSchema(allocationSchema().info()))
      .defaultText("the defaults below; " +
                   typed("allocation", &hasLaw, &never, "this controller type has no allocation"));
  s.custom<std::optional<double>>(
       "restoring_compensation",
       at(&Scenario::dynamic_control, &DynamicControlConfig::restoring_scale), FieldType::kNumber,
       "", io::inRange(-10.0, 10.0),
       "what the law assumes about gravity and buoyancy: it uses k·ĝ(q, R), ĝ the restoring "
       "force of the controller's model (`model` = 1: the controller knows the restoring "
       "forces; `none` = 0: it does not). SMC: ĝ of eq. 20; FL: the g in C ζ + D ζ + g of "
       "eq. 37; GSTA and PID: k·ĝ added to τ",
       [](const YamlNode& v, const Scenario&, const ReadContext&) {
         return std::optional<double>(readRestoringScale(v));
       })
      .typeText("`model`, `none` or a number k in [−10, 10]")
      .json(Json::object().set(
          "anyOf",
          Json::array()
              .push(Json::object().set("enum", Json::strings({"model", "none"})))
              .push(
                  Json::object().set("type", "number").set("minimum", -10.0).set("maximum", 10.0))))
      .defaultText(
          "the law's: `model` for `smc` and `feedback_linearisation`, `none` for "
          "`gsta` and `pid` (the paper's laws as written: eqs. 20 and 37 contain ĝ, "
          "eqs. 27 and 36 do not); " +
          typed("restoring_compensation", &hasLaw, &never,
                "this controller type has no restoring term"));
  Field<Scenario>& zeta = s.choice<ZetaRDotMethod>(
      "zeta_r_dot", at(&Scenario::dynamic_control, &DynamicControlConfig::zeta_r_dot),
      {{"exact", ZetaRDotMethod::kExact},
       {"central_difference", ZetaRDotMethod::kCentralDifference}},
      "how ζ̇_r is obtained for `pid` and `feedback_linearisation` (the other laws do not use "
      "it and ignore the key): `exact`, the analytic derivative of the kinematic layer along "
      "the motion (one evaluation with its rate; docs/performance.md, \"Exact ζ̇_r\"); "
      "`central_difference`, the former directional central difference with δ = 1e-6 s (two "
      "extra evaluations, error ~1e-10 from rounding), kept for comparison");
  zeta.info.default_text += "; " + typed("zeta_r_dot", &hasLaw, &never,
                                         "this controller type has no velocity law to use "
                                         "zeta_r_dot");
  return c;
}

const ControllerDeclaration& controllerDeclaration() {
  static const ControllerDeclaration c = makeController();
  return c;
}

}  // namespace

const SectionSchema<AllocationSection>& allocationSchema() {
  static const SectionSchema<AllocationSection> s = makeAllocation();
  return s;
}

const SectionSchema<Scenario>& controllerSchema() {
  return controllerDeclaration().schema;
}

void readControllerSection(const YamlNode& node, const RobotModel& controller_model, Scenario& sc) {
  const ControllerDeclaration& c = controllerDeclaration();
  const ReadContext context{&sc, &controller_model};
  // At the turn of `type` (the first key): the keys the type refuses or requires, then the
  // entry's own read (its law, its gains); the settings after it by their declarations.
  const io::LoaderSteps steps = {{"type", [&](const YamlNode& section) {
                                    const ControllerEntry& entry =
                                        controllerRegistry().at(sc.controller_name);
                                    sc.controller = entry.type;
                                    for (const TypedKey& k : c.typed)
                                      if (!k.takes(entry) && section.has(k.key))
                                        section.required(k.key).fail(k.refused);
                                    for (const TypedKey& k : c.typed)
                                      if (k.needs(entry))
                                        section.required(k.key);  // at the section
                                    if (entry.read) entry.read(section, controller_model, sc);
                                  }}};
  c.schema.read(node, sc, context, steps);
}

std::vector<SectionInfo> controllerSections() {
  std::vector<SectionInfo> out = {controllerSchema().info(), allocationSchema().info()};
  for (const VelocityLawEntry& law : velocityLawRegistry().entries())
    out.push_back(law.gains);
  return out;
}

Json controllerJsonSchema() {
  const ControllerDeclaration& c = controllerDeclaration();
  Json conditions = Json::array();
  for (const ControllerEntry& e : controllerRegistry().entries()) {
    Json properties = Json::object();
    std::vector<std::string> required;
    for (const TypedKey& k : c.typed) {
      // {not: {}} rather than false: validators report it at the key, not at the section.
      if (!k.takes(e)) properties.set(k.key, Json::object().set("not", Json::object()));
      if (k.needs(e)) required.push_back(k.key);
    }
    if (e.gains) properties.set("gains", e.gains->json);
    Json then = Json::object().set("properties", std::move(properties));
    if (!required.empty()) then.set("required", Json::strings(required));
    Json condition =
        Json::object()
            .set("properties", Json::object().set("type", Json::object().set("const", e.name)))
            .set("required", Json::strings({"type"}));
    conditions.push(Json::object().set("if", std::move(condition)).set("then", std::move(then)));
  }
  return jsonSchema(c.schema.info()).set("allOf", std::move(conditions));
}

}  // namespace aiauv::app
