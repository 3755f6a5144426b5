// The field declarations of configuration sections (src/app/config_schema.hpp): one declaration
// drives the reader (values, the accessor of its range and that accessor's message, the
// allowed-key check), the docs' key table and the JSON Schema; and every key the scenario's
// sections declare is read by the loader at its key path.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/schema.hpp"
#include "app/config_schema.hpp"
#include "app/scenario_schema.hpp"
#include "app/task_schema.hpp"
#include "app/task_type_registry.hpp"
#include "io/yaml_reader.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

using app::at;
using app::SectionSchema;

struct Inner {
  double tolerance = 1e-6;
};

enum class Mode { kSlow, kFast };

struct Settings {
  double gain = 2.5;
  int count = 4;
  bool on = true;
  std::string label = "x";
  Mode mode = Mode::kFast;
  double limit = 50.0;
  double angle_rad = 0.0;
  Inner inner;
};

const SectionSchema<Settings>& settingsSchema() {
  static const SectionSchema<Settings> schema = [] {
    SectionSchema<Settings> s("settings");
    s.number("gain", at(&Settings::gain), "1/s", app::positive(10.0), "the gain");
    s.integer("count", at(&Settings::count), app::inRange(1, 9), "how many");
    s.boolean("on", at(&Settings::on), "switch");
    s.string("label", at(&Settings::label), true, "a name");
    s.choice<Mode>("mode", at(&Settings::mode), {{"slow", Mode::kSlow}, {"fast", Mode::kFast}},
                   "speed");
    s.number("limit", at(&Settings::limit), "m", app::positive(), "a limit").acceptsNone();
    s.angle("angle_rad", at(&Settings::angle_rad), "tilt", app::nonNegative(6.283185307179586),
            "an angle");
    s.number("tolerance", at(&Settings::inner, &Inner::tolerance), "", app::inRange(0.0, 1.0),
             "nested");
    return s;
  }();
  return schema;
}

Settings read(const std::string& text) {
  const io::YamlNode node = io::parseString(text, "t.yaml");
  Settings s;
  settingsSchema().read(node, s, app::ReadContext{});
  return s;
}

/// The message of the InputError reading text throws, with its key path and line.
std::string error(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.keyPath() + ":" + std::to_string(e.line()) + ": " + e.message();
  }
  return "(no error)";
}

TEST(AppConfigSchema, ReadsEveryDeclaredKeyIntoItsMember) {
  const Settings s = read(
      "gain: 3\ncount: 7\non: false\nlabel: y\nmode: slow\nlimit: none\nangle_rad: {deg: 90}\n"
      "tolerance: 0.5\n");
  EXPECT_EQ(s.gain, 3.0);
  EXPECT_EQ(s.count, 7);
  EXPECT_FALSE(s.on);
  EXPECT_EQ(s.label, "y");
  EXPECT_EQ(s.mode, Mode::kSlow);
  EXPECT_TRUE(std::isinf(s.limit));
  EXPECT_NEAR(s.angle_rad, M_PI / 2, 1e-15);
  EXPECT_EQ(s.inner.tolerance, 0.5);
  // Absent keys keep the member's initial value.
  const Settings d = read("{}");
  EXPECT_EQ(d.gain, 2.5);
  EXPECT_EQ(d.count, 4);
  EXPECT_EQ(d.mode, Mode::kFast);
  EXPECT_EQ(d.inner.tolerance, 1e-6);
}

TEST(AppConfigSchema, EachRangeReadsWithItsAccessorsMessage) {
  EXPECT_EQ(error("gain: 0"), "gain:1: must be positive, got 0");
  EXPECT_EQ(error("gain: 11"), "gain:1: outside the plausible range [0, 10], got 11");
  EXPECT_EQ(error("count: 10"), "count:1: must be in [1, 9], got 10");
  EXPECT_EQ(error("count: 1.5"), "count:1: expected an integer, got '1.5'");
  EXPECT_EQ(error("tolerance: 2"), "tolerance:1: must be in [0, 1], got 2");
  EXPECT_EQ(error("limit: -1"), "limit:1: must be positive, got -1");
  EXPECT_EQ(error("label: ''"), "label:1: must not be empty");
  EXPECT_EQ(error("on: maybe"), "on:1: expected true or false, got 'maybe'");
  EXPECT_EQ(error("angle_rad: {deg: -10}"), "angle_rad:1: must not be negative");
  EXPECT_NE(error("angle_rad: 45").find("45 rad is not a plausible tilt"), std::string::npos);
  EXPECT_NE(error("mode: fats").find("did you mean 'fast'?"), std::string::npos);
}

TEST(AppConfigSchema, TheAllowedKeysAreTheDeclaredOnes) {
  EXPECT_EQ(error("gain: 1\ngian: 2"), "gian:2: unknown key 'gian'; did you mean 'gain'?");
  EXPECT_EQ(settingsSchema().keys(),
            (std::vector<std::string>{"gain", "count", "on", "label", "mode", "limit", "angle_rad",
                                      "tolerance"}));
}

TEST(AppConfigSchema, TheTableSaysTypeRangeUnitAndTheInitialValue) {
  EXPECT_EQ(app::markdownTable(settingsSchema().info()),
            "| key | type | unit | default | meaning |\n"
            "|---|---|---|---|---|\n"
            "| `gain` | number in (0, 10] | 1/s | 2.5 | the gain |\n"
            "| `count` | integer in [1, 9] |  | 4 | how many |\n"
            "| `on` | true or false |  | true | switch |\n"
            "| `label` | string, non-empty |  | `x` | a name |\n"
            "| `mode` | `slow` or `fast` |  | `fast` | speed |\n"
            "| `limit` | number > 0 or `none` | m | 50 | a limit |\n"
            "| `angle_rad` | number in [0, 2π] or `{deg: x}` | rad | 0 | an angle |\n"
            "| `tolerance` | number in [0, 1] |  | 1e-6 | nested |\n");
}

TEST(AppConfigSchema, TheJsonSchemaHasTheBoundsAndDefaults) {
  const std::string json = app::jsonSchema(settingsSchema().info()).dump();
  for (const char* fragment :
       {"\"gain\": {\n      \"type\": \"number\",\n      \"exclusiveMinimum\": 0,\n"
        "      \"maximum\": 10,\n      \"description\": \"the gain [1/s]\",\n"
        "      \"default\": 2.5\n    }",
        "\"enum\": [\n        \"slow\",\n        \"fast\"\n      ]", "\"const\": \"none\"",
        "\"maximum\": 360", "\"additionalProperties\": false"})
    EXPECT_NE(json.find(fragment), std::string::npos) << fragment << "\nin\n" << json;
}

/// Every declared key of every scenario section is read by the loader: a value of the wrong
/// kind (a map where a plain value goes, or a number where a map goes) fails at its key path.
TEST(AppConfigSchema, TheLoaderReadsEveryKeyTheScenarioDeclares) {
  TempDir dir;
  const std::string base =
      "robot: " + table1RobotPath() + "\nduration_s: 2\ncontrol_timing: {mode: sampled}\n";
  int checked = 0;
  const std::vector<std::string> top_keys = app::scenarioTopLevelSchema().keys();
  for (const app::SectionInfo& section : app::scenarioSections()) {
    // The sections inside kinematic_control and a schedule: the test below.
    if (section.name == "top" || section.name == "kinematic_control" ||
        std::find(top_keys.begin(), top_keys.end(), section.name) == top_keys.end())
      continue;
    for (const app::FieldInfo& f : section.fields) {
      const std::string value = f.type == app::FieldType::kStructure ? "7" : "{x: [1]}";
      std::string text = base;
      if (section.name == "control_timing")
        text = "robot: " + table1RobotPath() + "\nduration_s: 2\n";
      text += section.name + ": {" + f.key + ": " + value + "}\n";
      const std::string path = dir.write("s.yaml", text);
      try {
        loadScenario(path);
        ADD_FAILURE() << section.name << "." << f.key << " read " << value << " without error";
      } catch (const InputError& e) {
        EXPECT_EQ(e.keyPath().rfind(section.name + "." + f.key, 0), 0u)
            << section.name << "." << f.key << ": " << e.what();
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 30);
}

// ---- the read order: readAfter, rules, requiredWhen and the loader's steps --------------------

struct Ordered {
  double low = 0.0;
  double high = 10.0;  ///< read after `limit`: it must stay below it
  double limit = 100.0;
  bool big = false;
  double size = 1.0;  ///< required when big
  std::vector<std::string> turns;
};

const io::SectionSchema<Ordered>& orderedSchema() {
  static const io::SectionSchema<Ordered> schema = [] {
    io::SectionSchema<Ordered> s("ordered");
    s.number("low", io::at(&Ordered::low), "", io::anyValue(), "first");
    s.number("high", io::at(&Ordered::high), "", io::anyValue(), "below limit")
        .readAfter({"limit"})
        .checkWith([](const io::YamlNode& n, const Ordered& o, const io::NoContext&) {
          if (!(o.high < o.limit)) n.fail("must be below limit");
        });
    s.rule([](const io::YamlNode& n, Ordered& o, const io::NoContext&) {
      o.turns.push_back("rule");
      if (n.has("low") && n.has("big")) n.required("big").fail("not with low");
    });
    s.number("limit", io::at(&Ordered::limit), "", io::positive(), "the limit");
    s.boolean("big", io::at(&Ordered::big), "big");
    s.number("size", io::at(&Ordered::size), "", io::positive(), "required when big")
        .requiredWhen([](const Ordered& o, const io::NoContext&) { return o.big; });
    s.structure("items", "list", io::Json::object(), "the loader's").required();
    return s;
  }();
  return schema;
}

/// Reads text with a loader step at every key that records its turn; "items" is read by it.
Ordered readOrdered(const std::string& text) {
  Ordered o;
  io::LoaderSteps steps;
  for (const std::string& key : orderedSchema().keys())
    steps.push_back({key, [&o, key](const io::YamlNode&) { o.turns.push_back(key); }});
  orderedSchema().read(io::parseString(text, "o.yaml"), o, {}, steps);
  return o;
}

std::string orderedError(const std::string& text) {
  try {
    readOrdered(text);
  } catch (const InputError& e) {
    return e.keyPath() + ":" + std::to_string(e.line()) + ": " + e.message();
  }
  return "(no error)";
}

TEST(AppConfigSchema, ASectionIsReadInItsDeclaredOrderWithReadAfterAndRules) {
  const Ordered o = readOrdered("high: 5\nlow: 1\nlimit: 6\nitems: []\n");
  // The list's order, but `high` once `limit` is read; the rule at its place; then the loader's
  // step of each key at its turn (items, a structure key, only through its step).
  EXPECT_EQ(o.turns,
            (std::vector<std::string>{"low", "rule", "limit", "high", "big", "size", "items"}));
  EXPECT_EQ(o.high, 5.0);
  // The docs and the allowed keys keep the order of the list.
  EXPECT_EQ(orderedSchema().keys(),
            (std::vector<std::string>{"low", "high", "limit", "big", "size", "items"}));
  EXPECT_EQ(orderedError("items: []\nhigh: 7\nlimit: 6\n"), "high:2: must be below limit");
  // The first error in the read order is the one reported: `limit` before `high`, the rule
  // before both.
  EXPECT_EQ(orderedError("items: []\nhigh: x\nlimit: -1\n"), "limit:3: must be positive, got -1");
  EXPECT_EQ(orderedError("items: []\nlow: 1\nbig: true\nlimit: -1\n"), "big:3: not with low");
}

TEST(AppConfigSchema, AKeyIsRequiredWhenWhatIsReadBeforeItSaysSo) {
  EXPECT_EQ(readOrdered("items: []\n").size, 1.0);
  EXPECT_EQ(orderedError("items: []\nbig: true\n"), "size:1: missing required key 'size'");
  EXPECT_EQ(readOrdered("items: []\nbig: true\nsize: 3\n").size, 3.0);
  // A required structure key with a step of the loader: missing, an error at the section.
  EXPECT_EQ(orderedError("low: 1\n"), "items:1: missing required key 'items'");
}

TEST(AppConfigSchema, AStepForAnUndeclaredKeyOrACycleIsAMistakeOfTheCode) {
  Ordered o;
  const io::YamlNode node = io::parseString("items: []\n", "o.yaml");
  EXPECT_THROW(orderedSchema().read(node, o, {}, {{"itmes", [](const io::YamlNode&) {}}}),
               std::logic_error);
  io::SectionSchema<Ordered> cycle("cycle");
  cycle.number("low", io::at(&Ordered::low), "", io::anyValue(), "").readAfter({"high"});
  cycle.number("high", io::at(&Ordered::high), "", io::anyValue(), "").readAfter({"low"});
  EXPECT_THROW(cycle.read(io::parseString("{}\n", "c.yaml"), o), std::logic_error);
}

/// A map's text from (key, value) pairs, with key set to value (added if absent).
std::string flowMap(std::vector<std::pair<std::string, std::string>> entries,
                    const std::string& key = "", const std::string& value = "") {
  bool found = false;
  for (auto& [k, v] : entries)
    if (k == key) v = value, found = true;
  if (!key.empty() && !found) entries.emplace_back(key, value);
  std::string out;
  for (const auto& [k, v] : entries)
    out += (out.empty() ? "{" : ", ") + k + ": " + v;
  return out + "}";
}

/// Every declared key of a task, of its filter and of a set-point knot is read by the loader at
/// its key path: a value of the wrong kind fails there (a type key the task's type does not
/// take fails there too). The task is valid without the wrong value.
TEST(AppConfigSchema, TheLoaderReadsEveryKeyATaskItsFilterAndAKnotDeclare) {
  TempDir dir;
  const std::vector<std::pair<std::string, std::string>> knot = {{"time_s", "0"},
                                                                 {"value", "[0.5]"}};
  const std::vector<std::pair<std::string, std::string>> filter = {
      {"natural_frequency_rad_s", "1"}};
  const std::vector<std::pair<std::string, std::string>> task = {
      {"name", "a"},
      {"type", "link_pose"},
      {"link", "link5"},
      {"components", "[yaw]"},
      {"gain", "[1]"},
      {"priority", "1"},
      {"setpoints", "[" + flowMap(knot) + "]"},
      {"filter", flowMap(filter)}};
  const auto load = [&](const std::vector<std::pair<std::string, std::string>>& t) {
    const std::string text = "robot: " + table1RobotPath() +
                             "\nduration_s: 2\ncontroller: {type: kinematic_only}\n"
                             "kinematic_control: {tasks: [" +
                             flowMap(t) + "]}\n";
    return loadScenario(dir.write("s.yaml", text));
  };
  const std::string wrong = "{x: [1]}";
  ASSERT_NO_THROW(load(task));
  int checked = 0;
  for (const char* name : {"task", "filter", "knot"}) {
    const app::SectionInfo section = [&] {
      for (const app::SectionInfo& s : app::scenarioSections())
        if (s.name == name) return s;
      throw std::logic_error(std::string("no section ") + name);
    }();
    for (const app::FieldInfo& f : section.fields) {
      std::vector<std::pair<std::string, std::string>> t = task;
      std::string path = "kinematic_control.tasks[0]." + f.key;
      if (section.name == "filter") {
        t.back().second = flowMap(filter, f.key, wrong);
        path = "kinematic_control.tasks[0].filter." + f.key;
      } else if (section.name == "knot") {
        t[6].second = "[" + flowMap(knot, f.key, wrong) + "]";
        path = "kinematic_control.tasks[0].setpoints[0]." + f.key;
      } else {
        bool found = false;
        for (auto& [k, v] : t)
          if (k == f.key) v = wrong, found = true;
        if (!found) t.emplace_back(f.key, wrong);
      }
      try {
        load(t);
        ADD_FAILURE() << path << " read " << wrong << " without error";
      } catch (const InputError& e) {
        EXPECT_EQ(e.keyPath().rfind(path, 0), 0u) << path << ": " << e.what();
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked,
            static_cast<int>(app::taskSchema().keys().size() + app::filterSchema().keys().size() +
                             app::knotSchema().keys().size()));
}

/// Which type keys a task type takes follows from its registry entry's list of declared keys:
/// a key it does not take is refused at the key, one it requires is missing at the task.
TEST(AppConfigSchema, EachTaskTypeRefusesTheTypeKeysItDoesNotTakeAtTheKey) {
  TempDir dir;
  const std::vector<std::string>& type_keys = app::taskTypeKeys();
  const std::vector<std::string> task_keys = app::taskSchema().keys();
  const auto error = [&](const std::string& type, const std::string& extra) -> InputError {
    const std::string text =
        "robot: " + table1RobotPath() +
        "\nduration_s: 2\ncontroller: {type: kinematic_only}\nkinematic_control: {tasks: "
        "[{name: a, type: " +
        type + ", gain: [1], priority: 1, setpoints: [{time_s: 0, value: [0]}]" + extra + "}]}\n";
    try {
      loadScenario(dir.write("s.yaml", text));
    } catch (const InputError& e) {
      return e;
    }
    return InputError("", "", 0, "(no error)");
  };
  int refused = 0, required = 0;
  for (const app::TaskTypeEntry& entry : app::taskTypeRegistry().entries()) {
    for (const std::string& k : entry.keys) {
      EXPECT_NE(std::find(type_keys.begin(), type_keys.end(), k), type_keys.end())
          << entry.name << " takes '" << k << "', which is not a declared type key";
    }
    for (const std::string& k : entry.required)
      EXPECT_NE(std::find(entry.keys.begin(), entry.keys.end(), k), entry.keys.end()) << k;
    for (const std::string& k : type_keys) {
      EXPECT_NE(std::find(task_keys.begin(), task_keys.end(), k), task_keys.end()) << k;
      if (std::find(entry.keys.begin(), entry.keys.end(), k) != entry.keys.end()) continue;
      const InputError e = error(entry.name, ", " + k + ": 1");
      EXPECT_EQ(e.keyPath(), "kinematic_control.tasks[0]." + k) << entry.name << ": " << e.what();
      EXPECT_NE(e.message().find("task has"), std::string::npos) << e.what();
      ++refused;
    }
    for (const std::string& k : entry.required) {
      const InputError e = error(entry.name, "");
      EXPECT_EQ(e.keyPath(), "kinematic_control.tasks[0]." + k) << entry.name << ": " << e.what();
      EXPECT_NE(e.message().find("missing required key '" + k + "'"), std::string::npos)
          << e.what();
      ++required;
    }
  }
  EXPECT_GT(refused, 10);
  EXPECT_GE(required, 4);
}

TEST(AppConfigSchema, TheSchemaCommandKindsNameTheirSections) {
  ASSERT_FALSE(schemaKinds().empty());
  const SchemaKind& scenario = schemaKinds().front();
  EXPECT_EQ(scenario.name, "scenario");
  for (const std::string& section : scenario.sections())
    EXPECT_EQ(scenario.markdown(section).rfind("| key | type | unit | default | meaning |", 0), 0u)
        << section;
  EXPECT_EQ(scenarioFileKeys(), app::scenarioTopLevelSchema().keys());
}

}  // namespace
}  // namespace aiauv::test
