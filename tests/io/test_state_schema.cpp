// The declared keys of state files and of a scenario's initial_state (src/io/state_schema.cpp):
// the loader reads every declared key at its key path, its allowed keys are the declared ones,
// the scenario's JSON Schema describes initial_state by them, and the orientation's rule is part
// of the JSON Schema too.
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "aiauv/io/robot_loader.hpp"
#include "aiauv/io/state_loader.hpp"
#include "app/scenario_schema.hpp"
#include "io/state_schema.hpp"

namespace aiauv::test {
namespace {

const std::string kTable1 = std::string(AIAUV_SOURCE_DIR) + "/configs/robots/eelume_table1.yaml";

/// Every declared key is read by the loader: a value of the wrong kind (a map where a list
/// goes) fails at its key path and line.
TEST(IoStateSchema, TheLoaderReadsEveryKeyTheStateDeclares) {
  const RobotModel model = loadRobotModel(kTable1);
  int checked = 0;
  for (const io::SectionInfo& section : io::stateSections()) {
    for (const io::FieldInfo& f : section.fields) {
      const std::string text = "position: [0, 0, 0]\n" + f.key + ": {x: [1]}\n";
      try {
        parsePlantState(f.key == "position" ? "position: {x: [1]}\n" : text, "s.yaml", model);
        ADD_FAILURE() << f.key << " read a wrong value without error";
      } catch (const InputError& e) {
        EXPECT_EQ(e.keyPath().rfind(f.key, 0), 0u) << f.key << ": " << e.what();
        EXPECT_EQ(e.line(), f.key == "position" ? 1 : 2) << f.key << ": " << e.what();
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 5);
}

TEST(IoStateSchema, TheAllowedKeysAreTheDeclaredOnes) {
  EXPECT_EQ(stateFileKeys(), io::stateSchema().keys());
  EXPECT_EQ(stateFileKeys(), (std::vector<std::string>{"position", "quaternion", "euler",
                                                       "joint_angles", "velocity"}));
}

TEST(IoStateSchema, EveryKeyIsReadIntoTheState) {
  const RobotModel model = loadRobotModel(kTable1);
  const PlantState s = parsePlantState(
      "position: [1, 2, 3]\nquaternion: [0, 1, 0, 0]\njoint_angles: {deg: [90, 0, 0, 0, 0, 0, 0, "
      "0]}\nvelocity: [1, 0, 0, {deg_s: 180}, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2]\n",
      "s.yaml", model);
  EXPECT_EQ(s.config.p_world_base_m, Vec3(1, 2, 3));
  EXPECT_EQ(s.config.q_world_base.x(), 1.0);
  EXPECT_NEAR(s.config.joint_angles_rad[0], M_PI / 2, 1e-15);
  EXPECT_NEAR(s.zeta[3], M_PI, 1e-15);
  EXPECT_EQ(s.zeta[13], 2.0);
}

TEST(IoStateSchema, TheScenarioDescribesItsInitialStateByTheStateSchema) {
  io::Json expected = io::stateSectionJsonSchema();
  expected.set("description", "see `initial_state`");
  // The state's schema as it is nested two levels deep (properties.initial_state).
  std::string nested = expected.dump();
  while (!nested.empty() && nested.back() == '\n')
    nested.pop_back();
  for (std::size_t i = nested.find('\n'); i != std::string::npos; i = nested.find('\n', i + 1))
    nested.insert(i + 1, "    ");
  const std::string scenario = app::scenarioJsonSchema().dump();
  EXPECT_NE(scenario.find("\"initial_state\": " + nested), std::string::npos) << nested;
}

TEST(IoStateSchema, TheJsonSchemaRefusesBothOrientations) {
  const std::string json = io::stateJsonSchema().dump();
  EXPECT_NE(json.find("\"not\": {\n    \"required\": [\n      \"quaternion\",\n      \"euler\"\n"),
            std::string::npos)
      << json;
}

}  // namespace
}  // namespace aiauv::test
