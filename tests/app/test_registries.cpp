// The registries the scenario loader and runner dispatch on (src/app/*_registry.cpp): every
// registered velocity law, controller type, integrator and task type round-trips from a YAML
// snippet through loadScenario, and an unknown name fails at its key with the list of the
// registered names.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "aiauv/control/dynamic_control.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "app/controller_registry.hpp"
#include "app/integrator_registry.hpp"
#include "app/task_type_registry.hpp"
#include "app/velocity_law_registry.hpp"
#include "support/input_error_capture.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

// One task stack with every task type; with a one-line controller section, line 12 holds the
// type of the first task.
std::string scenario(const std::string& controller, const std::string& integrator = "rk4",
                     const std::string& first_task_type = "link_pose") {
  return "name: registry\n"                                   // 1
         "robot: robots/eelume_table1.yaml\n"                 // 2
         "duration_s: 0.01\n"                                 // 3
         "integrator: {method: " + integrator + "}\n"         // 4
         "output: {rate_hz: 100, links: false}\n"             // 5
         "controller:\n"                                      // 6
         + controller +                                       // 7, 8, ...
         "kinematic_control:\n"
         "  coordinate_link: link5\n"
         "  tasks:\n"
         "    - name: first\n"
         "      type: " + first_task_type + "\n"
         "      link: link5\n"
         "      gain: [0.5]\n"
         "      priority: 1\n"
         "      position_frame: inertial\n"
         "      components: [" +
         (first_task_type == "link_position" ? "x" : "yaw") + "]\n"
         "      setpoints: [{time_s: 0, value: [0]}]\n"
         "    - name: position\n"
         "      type: link_position\n"
         "      link: link9\n"
         "      position_frame: inertial\n"
         "      components: [z]\n"
         "      gain: [0.5]\n"
         "      priority: 2\n"
         "      setpoints: [{time_s: 0, value: [0]}]\n"
         "    - name: orientation\n"
         "      type: link_orientation\n"
         "      link: link1\n"
         "      components: [yaw]\n"
         "      gain: [0.5]\n"
         "      priority: 2\n"
         "      setpoints: [{time_s: 0, value: [0]}]\n"
         "    - name: joints\n"
         "      type: joint_configuration\n"
         "      components: [joint1]\n"
         "      gain: [0.5]\n"
         "      priority: 3\n"
         "      setpoints: [{time_s: 0, value: [0]}]\n";
}

// The gains of every registered law, as a controller section's lines. A law registered
// without an entry here fails EveryVelocityLawBuildsFromYaml.
const std::map<std::string, std::string>& lawSnippets() {
  static const std::map<std::string, std::string> snippets = {
      {"smc", "  gains: {k: 50, k_d: 30, phi: 0.07}\n"},
      {"gsta",
       "  gains: {beta: 80, epsilon: 1.0e-5, lambda: 0.1, gamma1: 1, omega1: 1, "
       "alpha_m: 0.005, k1_0: 0.4}\n"},
      {"pid", "  gains: {k_p: 250, k_i: 10, k_d: 80}\n"},
      {"feedback_linearisation", "  gains: {k_p: 10}\n"},
      // A plug-in law (tests/plugins/smc_plugin.cpp, built beside the tests).
      {"plugin", "  library: " AIAUV_TEST_SMC_PLUGIN "\n  gains: {k: 50, k_d: 30, phi: 0.07}\n"},
      // A law written in Python: free gains, the law set only by the Python package.
      {"python", "  gains: {k: 50, k_d: [1, 2], phi: 0.07}\n"},
  };
  return snippets;
}

std::string controllerSection(const std::string& type) {
  const auto it = lawSnippets().find(type);
  return "  type: " + type + "\n" + (it == lawSnippets().end() ? "" : it->second);
}

/// The message lists every name, in registry order, each quoted.
template <typename Entry>
void expectListsNames(const std::string& message, const Registry<Entry>& registry) {
  size_t at = 0;
  for (const std::string& name : registry.names()) {
    const size_t found = message.find("'" + name + "'", at);
    ASSERT_NE(found, std::string::npos) << "'" << name << "' missing from: " << message;
    at = found;
  }
}

class AppRegistries : public ::testing::Test {
 protected:
  Scenario load(const std::string& text) { return loadScenario(dir_.write("s.yaml", text)); }
  InputError loadError(const std::string& text) {
    const std::string path = dir_.write("s.yaml", text);
    return catchInputError([&] { loadScenario(path); });
  }
  TempDir dir_;
};

TEST_F(AppRegistries, EveryVelocityLawBuildsFromYaml) {
  const auto& laws = app::velocityLawRegistry();
  ASSERT_EQ(laws.entries().size() + 2, lawSnippets().size());  // + the plug-in and Python ones
  for (const std::string& name : laws.names()) {
    ASSERT_TRUE(lawSnippets().count(name)) << "no YAML snippet for the law '" << name << "'";
    const Scenario sc = load(scenario(controllerSection(name)));
    EXPECT_EQ(sc.controller, ControllerType::kDynamic);
    EXPECT_EQ(sc.controller_name, name);
    ASSERT_TRUE(sc.dynamic_control.law);
    EXPECT_EQ(std::string(sc.dynamic_control.law->name()), name);
    EXPECT_EQ(sc.dynamic_control.law->dim(), 14);
  }
}

TEST_F(AppRegistries, EveryControllerTypeBuildsFromYaml) {
  std::set<ControllerType> types;
  for (const app::ControllerEntry& entry : app::controllerRegistry().entries()) {
    const Scenario sc = load(scenario(controllerSection(entry.name)));
    EXPECT_EQ(sc.controller, entry.type) << entry.name;
    EXPECT_EQ(sc.controller_name, entry.name);
    types.insert(entry.type);
    const RobotModel plant(sc.robot), controller_model(sc.controller_robot);
    if (entry.name == "python") {
      // The gains as written, for the Python law's factory; no law until Python gives one.
      ASSERT_EQ(sc.python_law_gains.size(), 3u);
      EXPECT_EQ(sc.python_law_gains[1].name, "k_d");
      EXPECT_FALSE(sc.python_law_gains[1].scalar);
      EXPECT_EQ(sc.python_law_gains[1].values, (std::vector<double>{1.0, 2.0}));
      EXPECT_TRUE(sc.python_law_gains[2].scalar);
      EXPECT_FALSE(sc.dynamic_control.law);
      continue;
    }
    // What the runner builds from it.
    const std::unique_ptr<ControlSystem> control = entry.make(sc, plant, controller_model);
    ASSERT_TRUE(control) << entry.name;
    const auto* dynamic = dynamic_cast<const DynamicControl*>(control.get());
    EXPECT_EQ(dynamic != nullptr, entry.type == ControllerType::kDynamic) << entry.name;
    if (dynamic) {
      EXPECT_EQ(std::string(dynamic->law().name()),
                entry.name == "plugin" ? "smc_plugin" : entry.name);
    }
    EXPECT_EQ(dynamic_cast<const KinematicOnlyControl*>(control.get()) != nullptr,
              entry.type == ControllerType::kKinematicOnly)
        << entry.name;
  }
  EXPECT_EQ(types.size(), 3u);  // open loop, kinematic only, dynamic
  // The controller types are the two without a law, then the laws in their registry's order,
  // then the plug-in law and the Python law.
  std::vector<std::string> expected = {"open_loop", "kinematic_only"};
  for (const std::string& law : app::velocityLawRegistry().names())
    expected.push_back(law);
  expected.push_back("plugin");
  expected.push_back("python");
  EXPECT_EQ(app::controllerRegistry().names(), expected);
}

TEST_F(AppRegistries, EveryIntegratorBuildsFromYamlAndIntegrates) {
  for (const app::IntegratorEntry& entry : app::integratorRegistry().entries()) {
    const Scenario sc = load(scenario(controllerSection("kinematic_only"), entry.name));
    EXPECT_EQ(sc.integrator.method, entry.name);
    EXPECT_EQ(sc.integrator.quaternion_tolerance, entry.default_quaternion_tolerance);
    // What the runner builds from it: x' = -x from x(0) = 1 to t = 1.
    const OdeRhs rhs = [](double, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> xd) {
      xd = -x;
    };
    std::unique_ptr<Integrator> integrator = entry.make(sc.integrator, rhs, 1, nullptr);
    VecX x = VecX::Ones(1);
    integrator->reset(0.0, x);
    integrator->advanceTo(1.0, x);
    EXPECT_NEAR(x[0], std::exp(-1.0), 1e-5) << entry.name;
    EXPECT_FALSE(entry.attributes(sc.integrator).empty()) << entry.name;
  }
  EXPECT_EQ(load(scenario(controllerSection("kinematic_only"), "cvode_adams")).integrator.cvode.method,
            CvodeMethod::kAdams);
  EXPECT_EQ(load(scenario(controllerSection("kinematic_only"), "cvode_bdf")).integrator.cvode.method,
            CvodeMethod::kBdf);
}

TEST_F(AppRegistries, EveryTaskTypeBuildsFromYaml) {
  const Scenario sc = load(scenario(controllerSection("kinematic_only")));
  ASSERT_TRUE(sc.kinematic_control);
  std::set<TaskType> seen;
  for (const TaskSpec& t : sc.kinematic_control->tasks)
    seen.insert(t.type);
  // Every built-in type; a plugin task needs a library (tests/app/test_task_plugin.cpp).
  EXPECT_EQ(seen.size(), app::taskTypeRegistry().entries().size() - 1);
  for (const app::TaskTypeEntry& entry : app::taskTypeRegistry().entries()) {
    if (entry.type == TaskType::kPlugin) continue;
    EXPECT_TRUE(seen.count(entry.type)) << entry.name;
    if (entry.type == TaskType::kJointConfiguration) continue;  // has no link: not first
    const Scenario one =
        load(scenario(controllerSection("kinematic_only"), "rk4", entry.name));
    EXPECT_EQ(one.kinematic_control->tasks[0].type, entry.type) << entry.name;
  }
}

TEST_F(AppRegistries, AnUnknownLawListsTheRegisteredControllerTypes) {
  const InputError e = loadError(scenario("  type: smcc\n  gains: {k: 1}\n"));
  EXPECT_EQ(e.keyPath(), "controller.type");
  EXPECT_EQ(e.line(), 7);
  expectListsNames(e.message(), app::controllerRegistry());
  EXPECT_NE(e.message().find("did you mean 'smc'?"), std::string::npos) << e.message();
}

TEST_F(AppRegistries, AnUnknownIntegratorListsTheRegisteredOnes) {
  const InputError e = loadError(scenario(controllerSection("kinematic_only"), "rk5"));
  EXPECT_EQ(e.keyPath(), "integrator.method");
  EXPECT_EQ(e.line(), 4);
  expectListsNames(e.message(), app::integratorRegistry());
  EXPECT_NE(e.message().find("did you mean 'rk4'?"), std::string::npos) << e.message();
}

TEST_F(AppRegistries, AnUnknownTaskTypeListsTheRegisteredOnes) {
  const InputError e =
      loadError(scenario(controllerSection("kinematic_only"), "rk4", "link_pos"));
  EXPECT_EQ(e.keyPath(), "kinematic_control.tasks[0].type");
  EXPECT_EQ(e.line(), 12);
  expectListsNames(e.message(), app::taskTypeRegistry());
}

TEST(Registry, LooksUpByNameAndRejectsDuplicates) {
  struct Entry {
    std::string name;
    int value;
  };
  const Registry<Entry> r("widget", {{"a", 1}, {"b", 2}});
  EXPECT_EQ(r.at("b").value, 2);
  EXPECT_EQ(r.find("c"), nullptr);
  try {
    r.at("c");
    ADD_FAILURE() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_STREQ(e.what(), "unknown widget 'c'; registered: 'a', 'b'");
  }
  EXPECT_THROW(Registry<Entry>("widget", {{"a", 1}, {"a", 2}}), std::logic_error);
}

}  // namespace
}  // namespace aiauv::test
