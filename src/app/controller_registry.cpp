#include "app/controller_registry.hpp"

#include "aiauv/control/dynamic_control.hpp"
#include "aiauv/kinematic_control/kinematic_controller.hpp"
#include "aiauv/sim/open_loop_control.hpp"
#include "app/velocity_law_plugin.hpp"
#include "app/velocity_law_registry.hpp"
#include "io/config_schema.hpp"

namespace aiauv::app {
namespace {

/// A dynamic controller with a built-in law: the law its declared gains give.
void readLaw(const VelocityLawEntry& law, const io::YamlNode& node, const RobotModel& model,
             Scenario& sc) {
  sc.dynamic_control.law = law.build(node.required("gains"), model.numVelocities());
}

/// A dynamic controller whose law comes from a plug-in library (docs/extending.md): `library`
/// and the gains the plug-in declares (read by velocity_law_plugin.cpp).
void readPlugin(const io::YamlNode& node, const RobotModel& model, Scenario& sc) {
  LoadedVelocityLawPlugin loaded = loadVelocityLawPlugin(node, model.numVelocities());
  sc.dynamic_control.law = std::move(loaded.law);
  sc.velocity_law_plugin = std::move(loaded.record);
}

/// Largest magnitude of a `type: python` gain: a typo such as 1e300 is refused at load.
constexpr double kMaxPythonGain = 1e12;

/// A dynamic controller whose law is written in Python (docs/python.md, "Velocity laws in
/// Python"): its gains are a free map of numbers and lists of numbers, handed to the law's
/// factory; the law is set by the Python package's in-process run.
void readPython(const io::YamlNode& node, const RobotModel& /*model*/, Scenario& sc) {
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
}

/// A map of free names to a number or a non-empty list of numbers, each within bound: the
/// gains of the types whose names are not known before load (a plug-in's declared parameters,
/// a Python law's factory arguments).
io::Json freeGainsJson(std::optional<double> bound) {
  io::Json number = io::Json::object().set("type", "number");
  if (bound) number.set("minimum", -*bound).set("maximum", *bound);
  io::Json list = io::Json::object().set("type", "array").set("minItems", 1).set("items", number);
  return io::Json::object()
      .set("type", "object")
      .set("additionalProperties",
           io::Json::object().set("anyOf", io::Json::array().push(number).push(std::move(list))));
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
      {"open_loop", ControllerType::kOpenLoop, std::nullopt, false, nullptr, &makeOpenLoop},
      {"kinematic_only", ControllerType::kKinematicOnly, std::nullopt, false, nullptr,
       &makeKinematicOnly},
  };
  for (const VelocityLawEntry& law : velocityLawRegistry().entries())
    out.push_back({law.name, ControllerType::kDynamic,
                   ControllerGains{io::jsonSchema(law.gains), true}, false,
                   [&law](const io::YamlNode& node, const RobotModel& model, Scenario& sc) {
                     readLaw(law, node, model, sc);
                   },
                   &makeDynamic});
  // The plug-in's parameters are checked against its declaration at load (names, required
  // ones, lengths, ranges); a Python law's gains are free.
  out.push_back({"plugin", ControllerType::kDynamic, ControllerGains{freeGainsJson({}), false},
                 true, &readPlugin, &makeDynamic});
  out.push_back({"python", ControllerType::kDynamic,
                 ControllerGains{freeGainsJson(kMaxPythonGain), false}, false, &readPython,
                 &makeDynamic});
  return out;
}

}  // namespace

const Registry<ControllerEntry>& controllerRegistry() {
  static const Registry<ControllerEntry> registry("controller type", entries());
  return registry;
}

}  // namespace aiauv::app
