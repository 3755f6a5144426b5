// The controller section's declarations (src/app/controller_schema.cpp) and each law's gains
// (src/app/velocity_law_registry.cpp): every declared key is read by the loader at its key
// path, a key a type does not take is refused with its own message, and each law's gains are a
// section of the docs' tables.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "aiauv/app/scenario_loader.hpp"
#include "app/controller_registry.hpp"
#include "app/controller_schema.hpp"
#include "app/velocity_law_registry.hpp"
#include "support/input_error_capture.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

class AppControllerSchema : public ::testing::Test {
 protected:
  /// The error of a scenario whose controller section is `controller` (one line).
  InputError loadError(const std::string& controller) {
    const std::string path =
        dir_.write("s.yaml", "robot: " + table1RobotPath() +
                                 "\nduration_s: 2\ncontroller: " + controller + "\n");
    return catchInputError([&] { loadScenario(path); });
  }
  TempDir dir_;
};

const char* const kSmc = "type: smc, gains: {k: 50, k_d: 30, phi: 0.07}";

/// A map where a plain value goes, or a number where a map goes: wrong for every key.
std::string wrongValue(const app::FieldInfo& f) {
  return f.type == app::FieldType::kStructure ? "7" : "{x: [1]}";
}

TEST_F(AppControllerSchema, TheLoaderReadsEveryDeclaredKeyAtItsPath) {
  int checked = 0;
  const auto expectAt = [&](const std::string& controller, const std::string& key_path) {
    const InputError e = loadError("{" + controller + "}");
    EXPECT_EQ(e.keyPath().rfind(key_path, 0), 0u) << controller << ": " << e.what();
    ++checked;
  };
  for (const app::FieldInfo& f : app::controllerSchema().info().fields) {
    const std::string value = wrongValue(f);
    if (f.key == "type") {
      expectAt("type: " + value, "controller.type");
    } else if (f.key == "library") {
      expectAt("type: plugin, library: " + value, "controller.library");
    } else if (f.key == "gains") {
      expectAt("type: smc, gains: " + value, "controller.gains");
    } else {
      expectAt(std::string(kSmc) + ", " + f.key + ": " + value, "controller." + f.key);
    }
  }
  for (const app::FieldInfo& f : app::allocationSchema().info().fields)
    expectAt(std::string(kSmc) + ", allocation: {" + f.key + ": " + wrongValue(f) + "}",
             "controller.allocation." + f.key);
  // Each law's gains: the required ones given (1 is a valid value of each), one key wrong.
  for (const app::VelocityLawEntry& law : app::velocityLawRegistry().entries())
    for (const app::FieldInfo& wrong : law.gains.fields) {
      std::string gains;
      for (const app::FieldInfo& f : law.gains.fields)
        if (f.key == wrong.key || f.required)
          gains += (gains.empty() ? "" : ", ") + f.key + ": " +
                   (f.key == wrong.key ? wrongValue(f) : "1");
      expectAt("type: " + law.name + ", gains: {" + gains + "}", "controller.gains." + wrong.key);
    }
  EXPECT_GT(checked, 20);
}

// The keys a type does not take are refused with the messages of the former hand-written
// checks: the types without a law take none of them, every type but plugin refuses library.
TEST_F(AppControllerSchema, ATypeRefusesTheKeysItDoesNotTake) {
  const std::vector<std::pair<std::string, std::string>> keys = {
      {"library: law.so", "only controller type plugin loads a library"},
      {"gains: {k: 1}", "this controller type has no gains"},
      {"allocation: {mode: damped}", "this controller type has no allocation"},
      {"restoring_compensation: model", "this controller type has no restoring term"},
      {"zeta_r_dot: exact", "this controller type has no velocity law to use zeta_r_dot"},
  };
  int refused = 0;
  for (const std::string& type : app::controllerRegistry().names()) {
    const bool without_law = type == "open_loop" || type == "kinematic_only";
    for (const auto& [key, message] : keys) {
      const bool is_library = key.rfind("library", 0) == 0;
      if (!(without_law || (is_library && type != "plugin"))) continue;
      const InputError e = loadError("{type: " + type + ", " + key + "}");
      EXPECT_EQ(e.keyPath(), "controller." + key.substr(0, key.find(':'))) << type << ": " << key;
      EXPECT_EQ(e.message(), message) << type << ": " << e.what();
      EXPECT_EQ(e.line(), 3) << e.what();
      ++refused;
    }
  }
  EXPECT_EQ(refused, 2 * 5 + 5);  // open_loop, kinematic_only; library for the five other laws
  // A refused key is reported before a missing one and before the law's gains are read.
  EXPECT_EQ(loadError("{type: smc, library: law.so}").message(),
            "only controller type plugin loads a library");
  // The keys a type requires: missing, an error at the section's line.
  EXPECT_EQ(loadError("{type: pid}").message(), "missing required key 'gains'");
  EXPECT_EQ(loadError("{type: pid}").keyPath(), "controller.gains");
  EXPECT_EQ(loadError("{type: plugin}").message(), "missing required key 'library'");
}

TEST_F(AppControllerSchema, AllocationAndSettingsReadIntoTheDynamicControl) {
  const std::string path = dir_.write(
      "s.yaml", "robot: " + table1RobotPath() +
                    "\nduration_s: 2\nkinematic_control: tasks/paper_three_tasks.yaml\n"
                    "controller: {" +
                    kSmc +
                    ", allocation: {mode: variable, damping: 0.5, singular_threshold: 0.2}, "
                    "restoring_compensation: -2.5, zeta_r_dot: central_difference}\n");
  const Scenario sc = loadScenario(path);
  const DynamicControlConfig& dc = sc.dynamic_control;
  EXPECT_FALSE(dc.ideal_actuation);
  EXPECT_EQ(dc.allocation.mode, AllocationDamping::kVariable);
  EXPECT_EQ(dc.allocation.damping_squared, 0.5);
  EXPECT_EQ(dc.allocation.singular_threshold, 0.2);
  EXPECT_EQ(dc.restoring_scale, -2.5);
  EXPECT_EQ(dc.zeta_r_dot, ZetaRDotMethod::kCentralDifference);
  ASSERT_TRUE(dc.law);
  EXPECT_STREQ(dc.law->name(), "smc");
  const Scenario ideal = loadScenario(
      dir_.write("i.yaml", "robot: " + table1RobotPath() +
                               "\nduration_s: 2\nkinematic_control: tasks/paper_three_tasks.yaml\n"
                               "controller: {" +
                               kSmc + ", allocation: {mode: ideal}}\n"));
  EXPECT_TRUE(ideal.dynamic_control.ideal_actuation);
  EXPECT_EQ(ideal.dynamic_control.allocation.mode, AllocationDamping::kConstant);
  EXPECT_EQ(ideal.dynamic_control.allocation.damping_squared, 0.02);  // the default
  EXPECT_FALSE(ideal.dynamic_control.restoring_scale);                // the law's own
}

// The docs' tables: the controller, its allocation and each registered law's gains.
TEST(AppControllerSections, EveryLawsGainsAreASection) {
  std::set<std::string> names;
  for (const app::SectionInfo& s : app::controllerSections())
    names.insert(s.name);
  EXPECT_TRUE(names.count("controller") && names.count("allocation"));
  for (const std::string& law : app::velocityLawRegistry().names())
    EXPECT_TRUE(names.count("gains." + law)) << law;
  const app::SectionInfo smc = app::velocityLawRegistry().entries().front().gains;
  ASSERT_EQ(smc.name, "gains.smc");
  std::vector<std::string> keys;
  for (const app::FieldInfo& f : smc.fields)
    keys.push_back(f.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"k", "k_d", "phi", "ideal_sign"}));
}

}  // namespace
}  // namespace aiauv::test
