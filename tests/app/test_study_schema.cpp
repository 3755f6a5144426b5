// The declared keys of study files (src/app/study_schema.cpp): loadStudy reads every declared key
// at its key path, and its allowed keys are the declared ones.
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "aiauv/app/study.hpp"
#include "app/study_schema.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

/// A study with a plain axis and a zip group: every section of the format.
std::string baseStudy() {
  return "name: probe\ndescription: the keys\nscenario: " + exampleScenarioPath() +
         "\nset: {duration_s: 1}\nsamples: 2\nseed: 3\naxes:\n"
         "  - {key: duration_s, uniform: [1, 2]}\n"
         "  - zip:\n"
         "      - {key: output.rate_hz, values: [10, 20]}\n";
}

/// Every declared key is read: a value of the wrong kind fails at its key path. The
/// description is free text, read as nothing.
TEST(AppStudySchema, TheLoaderReadsEveryKeyTheStudyDeclares) {
  TempDir dir;
  ASSERT_NO_THROW(loadStudy(dir.write("s.yaml", baseStudy())));
  int checked = 0;
  for (const io::SectionInfo& section : app::studySections()) {
    for (const io::FieldInfo& f : section.fields) {
      if (f.key == "description") continue;
      YAML::Node root = YAML::Load(baseStudy());
      // One binding per node: assigning a YAML::Node to another would overwrite its content.
      const bool axis = section.name == "axes", zip = section.name == "zip";
      YAML::Node map = axis ? root["axes"][0] : zip ? root["axes"][1] : root;
      const std::string path = axis ? "axes[0]." : zip ? "axes[1]." : "";
      // One source of values at a time.
      if (axis && f.type == io::FieldType::kStructure) map.remove("uniform");
      map[f.key] = YAML::Load(f.type == io::FieldType::kStructure ? "7" : "{x: [1]}");
      YAML::Emitter out;
      out << root;
      try {
        loadStudy(dir.write("s.yaml", out.c_str()));
        ADD_FAILURE() << path << f.key << " read a wrong value without error";
      } catch (const InputError& e) {
        EXPECT_EQ(e.keyPath().rfind(path + f.key, 0), 0u) << path << f.key << ": " << e.what();
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6 + 11 + 1);
}

TEST(AppStudySchema, TheAllowedKeysAreTheDeclaredOnes) {
  TempDir dir;
  try {
    loadStudy(dir.write("s.yaml", baseStudy() + "sample: 4\n"));
    FAIL() << "an unknown key read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'samples'?"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aiauv::test
