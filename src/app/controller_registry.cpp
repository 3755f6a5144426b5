#include "app/controller_registry.hpp"

#include "aiauv/control/dynamic_control.hpp"
#include "aiauv/kinematic_control/kinematic_controller.hpp"
#include "aiauv/sim/open_loop_control.hpp"
#include "app/velocity_law_plugin.hpp"
#include "app/velocity_law_registry.hpp"
#include "app/yaml_values.hpp"

namespace aiauv::app {
namespace {

/// `restoring_compensation`: model (1), none (0), or a number k: the law uses k g_hat.
double readRestoringScale(const io::YamlNode& node) {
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

/// open_loop and kinematic_only: nothing but the type.
void readWithoutLaw(const io::YamlNode& node, const RobotModel& /*model*/, Scenario& /*sc*/) {
  if (node.has("library"))
    node.required("library").fail("only controller type plugin loads a library");
  if (node.has("gains")) node.required("gains").fail("this controller type has no gains");
  if (node.has("allocation"))
    node.required("allocation").fail("this controller type has no allocation");
  if (node.has("restoring_compensation"))
    node.required("restoring_compensation").fail("this controller type has no restoring term");
  if (node.has("zeta_r_dot"))
    node.required("zeta_r_dot").fail("this controller type has no velocity law to use zeta_r_dot");
}

/// A dynamic controller's settings besides its law: the allocation and the restoring assumption.
void readDynamicSettings(const io::YamlNode& node, Scenario& sc) {
  DynamicControlConfig& dc = sc.dynamic_control;
  if (auto a = node.find("allocation")) {
    a->checkKeys({"mode", "damping", "singular_threshold"});
    if (auto m = a->find("mode")) {
      const size_t mode = m->asChoice({"damped", "variable", "ideal"});
      dc.ideal_actuation = mode == 2;
      dc.allocation.mode = mode == 1 ? AllocationDamping::kVariable : AllocationDamping::kConstant;
    }
    if (auto d = a->find("damping"))
      dc.allocation.damping_squared = d->asNonNegativeDoubleAtMost(kMaxDamping);
    if (auto d = a->find("singular_threshold"))
      dc.allocation.singular_threshold = d->asPositiveDoubleAtMost(kMaxDamping);
  }
  if (auto r = node.find("restoring_compensation")) dc.restoring_scale = readRestoringScale(*r);
  // How zeta_r_dot is obtained (laws that use it: pid, feedback_linearisation; others ignore it).
  if (auto z = node.find("zeta_r_dot"))
    dc.zeta_r_dot = z->asChoice({"exact", "central_difference"}) == 0
                        ? ZetaRDotMethod::kExact
                        : ZetaRDotMethod::kCentralDifference;
}

/// A dynamic controller with a built-in law: its gains, then the settings.
void readDynamic(const VelocityLawEntry& law, const io::YamlNode& node, const RobotModel& model,
                 Scenario& sc) {
  if (node.has("library"))
    node.required("library").fail("only controller type plugin loads a library");
  sc.dynamic_control.law = law.build(node.required("gains"), model.numVelocities());
  readDynamicSettings(node, sc);
}

/// A dynamic controller whose law comes from a plug-in library (docs/extending.md).
void readPlugin(const io::YamlNode& node, const RobotModel& model, Scenario& sc) {
  LoadedVelocityLawPlugin loaded = loadVelocityLawPlugin(node, model.numVelocities());
  sc.dynamic_control.law = std::move(loaded.law);
  sc.velocity_law_plugin = std::move(loaded.record);
  readDynamicSettings(node, sc);
}

/// Largest magnitude of a `type: python` gain: a typo such as 1e300 is refused at load.
constexpr double kMaxPythonGain = 1e12;

/// A dynamic controller whose law is written in Python (docs/python.md, "Velocity laws in
/// Python"): its gains are a free map of numbers and lists of numbers, handed to the law's
/// factory; the law is set by the Python package's in-process run.
void readPython(const io::YamlNode& node, const RobotModel& /*model*/, Scenario& sc) {
  if (node.has("library"))
    node.required("library").fail("only controller type plugin loads a library");
  if (auto g = node.find("gains")) {
    g->expectMap("a map of gain names to numbers or lists of numbers");
    for (const io::YamlEntry& e : g->entries()) {
      PythonLawParameter p;
      p.name = e.key;
      if (e.value.isSequence()) {
        p.scalar = false;
        if (e.value.size() == 0) e.value.fail("expected a number or a non-empty list of numbers");
        for (const io::YamlNode& x : e.value.elements())
          p.values.push_back(x.asPlausibleDouble(kMaxPythonGain));
      } else {
        p.values.push_back(e.value.asPlausibleDouble(kMaxPythonGain));
      }
      sc.python_law_gains.push_back(std::move(p));
    }
  }
  readDynamicSettings(node, sc);
}

/// Scheduled actuation on the plant's own dimensions.
std::unique_ptr<ControlSystem> makeOpenLoop(const Scenario& sc, const RobotModel& plant,
                                            const RobotModel& /*controller_model*/) {
  const OpenLoopScheduleConfig& ol = sc.open_loop;
  OpenLoopConfig config;
  config.thrust_n = Schedule(ol.thrust_n, ol.interpolation, plant.numThrusters());
  config.joint_torque_nm = Schedule(ol.joint_torque_nm, ol.interpolation, plant.numJoints());
  config.generalized_force =
      Schedule(ol.generalized_force, ol.interpolation, plant.numVelocities());
  return std::make_unique<OpenLoopControl>(plant, std::move(config));
}

std::unique_ptr<ControlSystem> makeKinematicOnly(const Scenario& sc, const RobotModel& /*plant*/,
                                                 const RobotModel& controller_model) {
  return std::make_unique<KinematicOnlyControl>(controller_model, *sc.kinematic_control);
}

std::unique_ptr<ControlSystem> makeDynamic(const Scenario& sc, const RobotModel& /*plant*/,
                                           const RobotModel& controller_model) {
  return std::make_unique<DynamicControl>(controller_model, *sc.kinematic_control,
                                          sc.dynamic_control);
}

std::vector<ControllerEntry> entries() {
  std::vector<ControllerEntry> out = {
      {"open_loop", ControllerType::kOpenLoop, &readWithoutLaw, &makeOpenLoop},
      {"kinematic_only", ControllerType::kKinematicOnly, &readWithoutLaw, &makeKinematicOnly},
  };
  for (const VelocityLawEntry& law : velocityLawRegistry().entries())
    out.push_back({law.name, ControllerType::kDynamic,
                   [&law](const io::YamlNode& node, const RobotModel& model, Scenario& sc) {
                     readDynamic(law, node, model, sc);
                   },
                   &makeDynamic});
  out.push_back({"plugin", ControllerType::kDynamic, &readPlugin, &makeDynamic});
  out.push_back({"python", ControllerType::kDynamic, &readPython, &makeDynamic});
  return out;
}

}  // namespace

const Registry<ControllerEntry>& controllerRegistry() {
  static const Registry<ControllerEntry> registry("controller type", entries());
  return registry;
}

}  // namespace aiauv::app
