// The declared keys of robot files (src/io/robot_schema.cpp): the loader reads every declared key
// at its key path and its allowed keys are the declared ones.
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "aiauv/io/robot_loader.hpp"
#include "io/robot_schema.hpp"

namespace aiauv::test {
namespace {

// A robot with a joint, a hull link and one actuator of each type: every section of the format.
const char* const kBase = R"(name: probe
fluid: {density_kg_m3: 1000}
hydrodynamics: {drag_surge: 0.2}
crossflow: {points: 10}
restoring: {cb_above_cg_m: 0}
base_link: a
links:
  - {name: a, length_m: 1, radius_m: 0.1, mass_kg: 10}
  - name: b
    parent: a
    length_m: 1
    radius_m: 0.1
    mass_kg: 10
    joint: {axis: [0, 0, 1]}
  - name: c
    parent: b
    length_m: 1
    radius_m: 0.1
    mass_kg: 10
    hydrodynamic_model: hull
    hull: {added_mass: [1, 1, 1, 1, 1, 1]}
    joint: {axis: [0, 1, 0]}
thrusters:
  - {name: t, link: a, position_m: [0, 0, 0], direction: [1, 0, 0]}
  - {name: r, type: rotor, link: b, position_m: [0, 0, 0], direction: [1, 0, 0]}
  - {name: w, type: torque, link: c, direction: [1, 0, 0], max_torque_nm: 1}
)";

/// The map that holds a section's keys in kBase, and its key path.
YAML::Node sectionNode(YAML::Node root, const std::string& section, const std::string& key,
                       std::string& path) {
  if (section == "top") return root;
  if (section == "links") {
    path = "links[1].";
    return root["links"][1];
  }
  if (section == "joint") {
    path = "links[1].joint.";
    return root["links"][1]["joint"];
  }
  if (section == "hull") {
    path = "links[2].hull.";
    return root["links"][2]["hull"];
  }
  if (section == "thrusters") {
    // A key only some types take goes to an actuator of such a type.
    std::size_t index = 0;
    for (const io::ActuatorTypedKey& k : io::actuatorTypedKeys())
      if (key == k.key) index = k.thruster ? 0 : k.rotor ? 1 : 2;
    path = "thrusters[" + std::to_string(index) + "].";
    return root["thrusters"][index];
  }
  path = section + ".";
  return root[section];
}

TEST(IoRobotSchema, TheBaseRobotReads) {
  EXPECT_NO_THROW(parseRobotModel(kBase, "r.yaml"));
}

/// Every declared key of every robot section is read by the loader: a value of the wrong kind
/// (a map where a plain value goes, a number where a map or list goes) fails at its key path.
TEST(IoRobotSchema, TheLoaderReadsEveryKeyTheRobotDeclares) {
  int checked = 0;
  for (const io::SectionInfo& section : io::robotSections()) {
    for (const io::FieldInfo& f : section.fields) {
      YAML::Node root = YAML::Load(kBase);
      std::string path;
      YAML::Node map = sectionNode(root, section.name, f.key, path);
      map[f.key] = YAML::Load(f.type == io::FieldType::kStructure ? "7" : "{x: [1]}");
      YAML::Emitter out;
      out << root;
      try {
        parseRobotDescription(out.c_str(), "r.yaml");
        ADD_FAILURE() << path << f.key << " read a wrong value without error";
      } catch (const InputError& e) {
        EXPECT_EQ(e.keyPath().rfind(path + f.key, 0), 0u) << path << f.key << ": " << e.what();
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 8 + 3 + 8 + 2 + 1 + 15 + 4 + 5 + 9);
}

TEST(IoRobotSchema, TheAllowedKeysAreTheDeclaredOnes) {
  EXPECT_EQ(robotFileKeys(), io::robotTopLevelSchema().keys());
  try {
    parseRobotDescription(std::string(kBase) + "thruster: []\n", "r.yaml");
    FAIL() << "an unknown key read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'thrusters'?"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aiauv::test
