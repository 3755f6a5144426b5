#include "app/study_schema.hpp"

#include <filesystem>
#include <utility>

namespace aiauv::app {

namespace {

namespace fs = std::filesystem;
using io::at;
using io::FieldType;
using io::Json;
using io::YamlNode;

Json number(double bound) {
  return Json::object().set("type", "number").set("minimum", -bound).set("maximum", bound);
}

/// A list of exactly these items, in order.
Json tuple(std::vector<Json> items) {
  Json prefix = Json::array();
  const int n = static_cast<int>(items.size());
  for (Json& item : items)
    prefix.push(std::move(item));
  return Json::object()
      .set("type", "array")
      .set("prefixItems", std::move(prefix))
      .set("minItems", n)
      .set("maxItems", n);
}

Json rangeTriple() {
  return tuple(
      {number(kMaxAxisParameter), number(kMaxAxisParameter),
       Json::object().set("type", "integer").set("minimum", 1).set("maximum", kMaxRangeCount)});
}

Json pair() {
  return tuple({number(kMaxAxisParameter), number(kMaxAxisParameter)});
}

// The keys that give an axis its values: exactly one of them.
const std::vector<std::string> kValueSources = {"values",  "linspace", "logspace",
                                                "uniform", "normal",   "lognormal"};

StudySection<StudyAxisKey> makeAxis() {
  using C = StudyAxisKey;
  StudySection<C> s("axes");
  // The order of the keys is the order of the allowed-key list in messages.
  s.string("key", at(&C::key), true,
           "a `--set` key path (`docs/scenario.md`), `[*]` for every element of a list; with "
           "`target`, a path inside the robot description")
      .required();
  s.choice<StudyTarget>("target", at(&C::target),
                        {{"plant", StudyTarget::kPlant},
                         {"controller", StudyTarget::kController},
                         {"both", StudyTarget::kBoth}},
                        "the key is a model parameter: of the simulated robot (the controller's "
                        "model pinned to the nominal robot), of the controller's model, or of "
                        "both")
      .defaultText("none (a scenario key)");
  s.boolean("relative", at(&C::relative), "the value is nominal · (1 + x)");
  // Read after the value sources (the loader's): whether the axis is random.
  s.boolean("common", at(&C::common),
            "random axes over `[*]`: one draw per sample for every element")
      .readAfter({"lognormal"})
      .checkWith([](const YamlNode& n, const C& a, const StudyReadContext&) {
        if (a.common && a.distribution == Distribution::kNone)
          n.fail(
              "common: true shares one random draw among the elements of [*]; a grid value is "
              "the same for every element already");
        if (a.common && a.key.find("[*]") == std::string::npos)
          n.fail("common: true shares one draw among the elements of [*], and '" + a.key +
                 "' has no [*]");
      });
  s.boolean("fixed_volume", at(&C::fixed_volume),
            "on a link's `mass_kg`: the link keeps its nominal displaced volume")
      .readAfter({"lognormal"})
      .checkWith([](const YamlNode& n, const C& a, const StudyReadContext&) {
        const std::string leaf = ".mass_kg";
        const bool mass = a.key.size() > leaf.size() &&
                          a.key.compare(a.key.size() - leaf.size(), leaf.size(), leaf) == 0;
        if (a.fixed_volume && !mass)
          n.fail(
              "fixed_volume: true holds a link's displaced volume while its mass changes: the "
              "key must be a link's mass_kg (links[...].mass_kg), got '" +
              a.key + "'");
      });
  s.rule([](const YamlNode& n, C&, const StudyReadContext&) {
    int sources = 0;
    for (const std::string& k : kValueSources)
      sources += n.has(k) ? 1 : 0;
    if (sources != 1)
      n.fail("an axis needs exactly one of values, linspace, logspace, uniform, normal, lognormal");
  });
  s.structure("values", "list, non-empty", Json::object().set("type", "array").set("minItems", 1),
              "grid values, any YAML values (a file reference is inlined)");
  const std::string bound = "|x| ≤ " + io::docNumber(kMaxAxisParameter);
  const std::string triple = "[start, stop, count], start and stop " + bound + ", count in [1, " +
                             io::docNumber(kMaxRangeCount) + "]";
  s.structure("linspace", triple, rangeTriple(), "count values from start to stop, equally spaced");
  s.structure("logspace", triple, rangeTriple(),
              "count values from start to stop (both > 0), geometrically spaced");
  s.structure("uniform", "[low, high], each " + bound, pair(), "random: U[low, high), low < high");
  s.structure("normal", "[mean, std], each " + bound, pair(), "random: N(mean, std²), std ≥ 0");
  s.structure("lognormal", "[mu, sigma], each " + bound, pair(),
              "random: exp of N(mu, sigma²), sigma ≥ 0 (the parameters of ln x)");
  return s;
}

StudySection<StudyAxis> makeZip() {
  StudySection<StudyAxis> s("zip");
  Json axes = Json::object()
                  .set("type", "array")
                  .set("minItems", 1)
                  .set("items", io::jsonSchema(studyAxisSchema().info()));
  s.structure("zip", "list of axes", std::move(axes),
              "grid axes side by side: one axis whose members take their i-th values together "
              "(the same number of values each; no random axes)")
      .required();
  return s;
}

StudySection<Study> makeTopLevel() {
  using C = Study;
  StudySection<C> s("top");
  // The order of the keys is the order of the allowed-key list in messages.
  s.custom<std::string>(
       "name", at(&C::name), FieldType::kString, "", io::anyValue(),
       "the default study directory is `results/<name>`; letters, digits, `.`, "
       "`_`, `+`, `-` only",
       [](const YamlNode& n, const C&, const StudyReadContext&) { return n.as<std::string>(); })
      .defaultText("the file's stem");
  s.structure("description", "string", Json::object().set("type", "string"), "free text");
  s.custom<std::string>(
       "scenario", at(&C::scenario_path), FieldType::kString, "", io::anyValue(),
       "the base scenario, relative to the study file",
       [](const YamlNode& n, const C&, const StudyReadContext& context) {
         const fs::path ref(n.asNonEmptyString());
         const std::string path =
             ref.is_absolute()
                 ? ref.string()
                 : (fs::path(context.file).parent_path() / ref).lexically_normal().string();
         if (!fs::exists(path))
           n.fail("scenario file '" + path + "' not found (relative to the study file)");
         return path;
       })
      .typeText("path")
      .json(Json::object().set("type", "string").set("minLength", 1))
      .required();
  s.structure("set", "map of key paths to values", Json::object().set("type", "object"),
              "`--set` overrides of every case, applied first (not `output.path`)")
      .defaultText("none");
  s.integer("samples", at(&C::samples), io::inRange(1, kMaxStudySamples),
            "random draws per grid point; more than 1 needs a random axis");
  s.integer("seed", at(&C::seed), io::atLeast(0), "of the random draws");
  Json axis = io::jsonSchema(studyAxisSchema().info());
  Json one = Json::array();
  for (const std::string& k : kValueSources)
    one.push(Json::object().set("required", Json::strings({k})));
  axis.set("oneOf", std::move(one));
  Json options = Json::array();
  options.push(io::jsonSchema(studyZipSchema().info()));
  options.push(std::move(axis));
  s.structure("axes", "list of axes",
              Json::object()
                  .set("type", "array")
                  .set("items", Json::object().set("anyOf", std::move(options))),
              "the axes, see [Axes](#axes); the last varies fastest")
      .required();
  return s;
}

}  // namespace

const StudySection<StudyAxisKey>& studyAxisSchema() {
  static const StudySection<StudyAxisKey> s = makeAxis();
  return s;
}
const StudySection<StudyAxis>& studyZipSchema() {
  static const StudySection<StudyAxis> s = makeZip();
  return s;
}
const StudySection<Study>& studyTopLevelSchema() {
  static const StudySection<Study> s = makeTopLevel();
  return s;
}

std::vector<io::SectionInfo> studySections() {
  return {studyTopLevelSchema().info(), studyAxisSchema().info(), studyZipSchema().info()};
}

Json studyJsonSchema() {
  Json s = Json::object()
               .set("$schema", "https://json-schema.org/draft/2020-12/schema")
               .set("title", "aiauv-sim study")
               .set("description",
                    "A study file of aiauv-sim (docs/sweeps.md), generated by `aiauv-sim schema "
                    "study` from the loader's declarations");
  return s.merge(io::jsonSchema(studyTopLevelSchema().info()));
}

}  // namespace aiauv::app
