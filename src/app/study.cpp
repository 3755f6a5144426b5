#include "aiauv/app/study.hpp"
#include "app/fnv1a.hpp"
#include "app/text_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/model/robot_model.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv {
namespace fs = std::filesystem;
using io::YamlNode;

namespace {

/// The sections of a scenario that may be a file reference (docs/scenario.md).
const std::vector<std::string> kFileSections = {"robot", "controller_robot", "controller",
                                                "kinematic_control"};

/// The shortest text that reads back as the same double.
std::string numberText(double v) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string flowText(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

std::vector<double> rangeTriple(const YamlNode& n, const std::string& what) {
  n.expectSequence("a list [start, stop, count]");
  if (n.size() != 3) n.fail(what + " takes [start, stop, count], got " + std::to_string(n.size()) + " values");
  const double a = n.at(0).asPlausibleDouble(1e12), b = n.at(1).asPlausibleDouble(1e12);
  const int count = n.at(2).asIntInRange(1, 100000);
  if (what == "logspace" && (a <= 0.0 || b <= 0.0))
    n.fail("logspace needs positive start and stop, got " + numberText(a) + " and " + numberText(b));
  std::vector<double> out;
  for (int i = 0; i < count; ++i) {
    const double f = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);
    // The end points exactly, whatever the rounding in between.
    const double v = i == count - 1 && count > 1 ? b
                     : what == "logspace"         ? a * std::pow(b / a, f)
                                                  : a + (b - a) * f;
    out.push_back(v);
  }
  return out;
}

StudyAxisKey readAxisKey(const YamlNode& n, bool in_zip) {
  n.expectMap("an axis: a map with key and values, linspace, logspace, uniform, normal or lognormal");
  n.checkKeys({"key", "target", "relative", "common", "fixed_volume", "values", "linspace",
               "logspace", "uniform", "normal", "lognormal"});
  StudyAxisKey a;
  a.line = n.line();
  a.key = n.required("key").asNonEmptyString();
  if (auto t = n.find("target"))
    a.target = static_cast<StudyTarget>(
        1 + t->asChoice({"plant", "controller", "both"}));
  if (auto r = n.find("relative")) a.relative = r->asBool();
  int sources = 0;
  for (const char* k : {"values", "linspace", "logspace", "uniform", "normal", "lognormal"})
    sources += n.has(k) ? 1 : 0;
  if (sources != 1)
    n.fail("an axis needs exactly one of values, linspace, logspace, uniform, normal, lognormal");
  if (auto v = n.find("values")) {
    v->expectSequence();
    if (v->size() == 0) v->fail("expected at least one value");
    for (const YamlNode& e : v->elements())
      a.values.push_back(flowText(e.raw()));
  }
  for (const char* k : {"linspace", "logspace"})
    if (auto v = n.find(k))
      for (double x : rangeTriple(*v, k))
        a.values.push_back(numberText(x));
  const std::vector<std::pair<std::string, Distribution>> dists = {
      {"uniform", Distribution::kUniform},
      {"normal", Distribution::kNormal},
      {"lognormal", Distribution::kLognormal}};
  for (const auto& [k, d] : dists)
    if (auto v = n.find(k)) {
      if (in_zip) v->fail("a random axis cannot be zipped (draws are independent)");
      v->expectSequence();
      if (v->size() != 2)
        v->fail(k + (d == Distribution::kUniform ? " takes [low, high]"
                     : d == Distribution::kNormal ? " takes [mean, std]"
                                                  : " takes [mu, sigma] (of the logarithm)"));
      a.distribution = d;
      a.p1 = v->at(0).asPlausibleDouble(1e12);
      a.p2 = v->at(1).asPlausibleDouble(1e12);
      if (d == Distribution::kUniform && !(a.p1 < a.p2))
        v->fail("uniform needs low < high, got [" + numberText(a.p1) + ", " + numberText(a.p2) + "]");
      if (d != Distribution::kUniform && a.p2 < 0.0)
        v->fail(k + " needs a non-negative deviation, got " + numberText(a.p2));
    }
  if (auto c = n.find("common")) {
    a.common = c->asBool();
    if (a.common && a.distribution == Distribution::kNone)
      c->fail(
          "common: true shares one random draw among the elements of [*]; a grid value is "
          "the same for every element already");
    if (a.common && a.key.find("[*]") == std::string::npos)
      c->fail("common: true shares one draw among the elements of [*], and '" + a.key +
              "' has no [*]");
  }
  if (auto f = n.find("fixed_volume")) {
    a.fixed_volume = f->asBool();
    const std::string leaf = ".mass_kg";
    const bool mass = a.key.size() > leaf.size() &&
                      a.key.compare(a.key.size() - leaf.size(), leaf.size(), leaf) == 0;
    if (a.fixed_volume && !mass)
      f->fail(
          "fixed_volume: true holds a link's displaced volume while its mass changes: the key "
          "must be a link's mass_kg (links[...].mass_kg), got '" +
          a.key + "'");
  }
  if (a.relative && !a.values.empty())
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      char* end = nullptr;
      std::strtod(a.values[i].c_str(), &end);
      if (end == a.values[i].c_str() || *end != '\0')
        n.fail("relative values must be numbers (the fraction x of nominal * (1 + x)), got '" +
               a.values[i] + "'");
    }
  return a;
}

// ---- key paths with [*] on the base scenario ------------------------------------------------

struct Segment {
  std::string key;  // empty: list index
  long index = -1;  // -1 with empty key: [*]
};

std::vector<Segment> splitKey(const std::string& path) {
  std::vector<Segment> out;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '.') {
      ++i;
      continue;
    }
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) return {};
      const std::string inner = path.substr(i + 1, close - i - 1);
      out.push_back({"", inner == "*" ? -1 : std::atol(inner.c_str())});
      i = close + 1;
      continue;
    }
    const std::size_t end = path.find_first_of(".[", i);
    out.push_back({path.substr(i, end == std::string::npos ? std::string::npos : end - i), 0});
    i = end == std::string::npos ? path.size() : end;
  }
  return out;
}

/// Every concrete path of pattern under node, [*] expanded over the list found there.
void expandPaths(const YAML::Node& node, const std::vector<Segment>& segs, std::size_t i,
                 const std::string& prefix, std::vector<std::string>& out) {
  if (i == segs.size()) {
    out.push_back(prefix);
    return;
  }
  const Segment& s = segs[i];
  if (!s.key.empty()) {
    // A key that is not there yet (an override may create it): a null node, never yaml-cpp's
    // invalid one, which throws on any use.
    const YAML::Node child = node.IsMap() && node[s.key] ? node[s.key] : YAML::Node();
    expandPaths(child, segs, i + 1, prefix.empty() ? s.key : prefix + "." + s.key, out);
    return;
  }
  if (s.index >= 0) {
    const YAML::Node child =
        node.IsSequence() && static_cast<std::size_t>(s.index) < node.size()
            ? node[static_cast<std::size_t>(s.index)]
            : YAML::Node();
    expandPaths(child, segs, i + 1, prefix + "[" + std::to_string(s.index) + "]", out);
    return;
  }
  if (!node.IsSequence()) return;  // nothing to expand: reported by the caller
  for (std::size_t k = 0; k < node.size(); ++k)
    expandPaths(node[k], segs, i + 1, prefix + "[" + std::to_string(k) + "]", out);
}

YAML::Node nodeAt(const YAML::Node& root, const std::string& path) {
  YAML::Node cur = YAML::Clone(root);
  for (const Segment& s : splitKey(path)) {
    if (!s.key.empty()) {
      if (!cur.IsMap() || !cur[s.key]) return YAML::Node();
      cur = YAML::Clone(cur[s.key]);
    } else {
      if (!cur.IsSequence() || static_cast<std::size_t>(s.index) >= cur.size()) return YAML::Node();
      cur = YAML::Clone(cur[static_cast<std::size_t>(s.index)]);
    }
  }
  return cur;
}

std::string modelSection(StudyTarget t) {
  return t == StudyTarget::kController ? "controller_robot" : "robot";
}

/// The base scenario with every file reference inlined, so that cases are self-contained.
/// A plug-in's `library` is relative to the file that holds it (docs/extending.md): inlined into
/// a case file elsewhere, it keeps pointing at the same library by an absolute path. Returns
/// whether a path changed.
bool anchorLibraries(YAML::Node node, const fs::path& dir) {
  bool changed = false;
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (it->first.IsScalar() && it->first.as<std::string>() == "library" &&
          it->second.IsScalar()) {
        const fs::path p(it->second.as<std::string>());
        if (!p.empty() && p.is_relative()) {
          it->second = (dir / p).lexically_normal().string();
          changed = true;
        }
      } else {
        changed = anchorLibraries(it->second, dir) || changed;
      }
    }
  } else if (node.IsSequence()) {
    for (YAML::Node child : node)
      changed = anchorLibraries(child, dir) || changed;
  }
  return changed;
}

YAML::Node inlinedBase(const Study& study, const std::string& base_dir) {
  const YamlNode root = io::loadFile(study.scenario_path);
  if (!root.isMap()) root.fail("a scenario must be a map of keys");
  YAML::Node tree = YAML::Clone(root.raw());
  anchorLibraries(tree, base_dir);
  for (const std::string& key : kFileSections) {
    const std::optional<YamlNode> node = root.find(key);
    if (!node) continue;
    const std::optional<YamlNode> file_node =
        node->isScalar() ? node : node->isMap() ? node->find("file") : std::nullopt;
    if (!file_node || !file_node->isScalar()) continue;
    const ConfigSearch found = searchConfigPath(file_node->asNonEmptyString(), base_dir);
    if (found.path.empty())
      file_node->fail("file '" + file_node->asString() + "' not found");
    if (node->isScalar()) {
      tree[key] = YAML::Clone(io::loadFile(found.path).raw());
      anchorLibraries(tree[key], fs::path(found.path).parent_path());
    }
    else
      tree[key]["file"] = found.path;  // a robot variant: kept, by absolute path
  }
  const bool one_model =
      std::any_of(study.axes.begin(), study.axes.end(), [](const StudyAxis& a) {
        return std::any_of(a.keys.begin(), a.keys.end(), [](const StudyAxisKey& k) {
          return k.target == StudyTarget::kPlant || k.target == StudyTarget::kController;
        });
      });
  // A plant draw the controller must not see: its model stays the nominal robot (otherwise
  // controller_robot defaults to a copy of the drawn robot).
  if (one_model && !tree["controller_robot"]) tree["controller_robot"] = YAML::Clone(tree["robot"]);
  return tree;
}

InputError axisError(const Study& study, const StudyAxisKey& a, const std::string& message) {
  return InputError(study.file, "axes: " + a.key, a.line, message);
}

/// The link a scenario key of the form SECTION.links[i].LEAF names (SECTION robot or
/// controller_robot); nullopt for any other key.
struct LinkKey {
  std::string section;
  std::size_t index = 0;
};
std::optional<LinkKey> linkKey(const std::string& scenario_key, const std::string& leaf) {
  for (const std::string section : {"robot", "controller_robot"}) {
    const std::string head = section + ".links[";
    if (scenario_key.rfind(head, 0) != 0) continue;
    const std::size_t close = scenario_key.find(']', head.size());
    if (close == std::string::npos || scenario_key.substr(close + 1) != "." + leaf) return {};
    const std::string digits = scenario_key.substr(head.size(), close - head.size());
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) return {};
    return LinkKey{section, static_cast<std::size_t>(std::stoul(digits))};
  }
  return {};
}

/// The nominal robots (the base scenario with the study's `set:`) as models, built on first
/// use: the values a robot file may leave to the model's defaults (the displaced volume).
class NominalModels {
 public:
  NominalModels(const Study& study, std::string base_file)
      : study_(study), base_file_(std::move(base_file)) {}

  const RobotModel& model(const std::string& section) {
    if (!scenario_) {
      try {
        scenario_ = loadScenario(base_file_, study_.fixed);
      } catch (const InputError& e) {
        std::string why = e.what();
        if (why.rfind(base_file_ + ": ", 0) == 0) why.erase(0, base_file_.size() + 2);
        throw InputError(study_.file, "scenario", 0,
                         "the nominal values of the robot need the base scenario with `set:` "
                         "to be valid on its own: " +
                             why);
      }
    }
    std::unique_ptr<RobotModel>& m = section == "robot" ? plant_ : controller_;
    if (!m)
      m = std::make_unique<RobotModel>(section == "robot" ? scenario_->robot
                                                          : scenario_->controller_robot);
    return *m;
  }

  /// The displaced volume [m^3] the model gives link k of section (explicit or mass / density).
  double volume(const LinkKey& k) {
    const RobotModel& m = model(k.section);
    return m.link(static_cast<int>(k.index)).displaced_volume_m3;
  }
  bool displaces(const LinkKey& k) {
    const RobotModel& m = model(k.section);
    return m.link(static_cast<int>(k.index)).hydrodynamic_model != HydrodynamicModel::kNone;
  }
  bool hasLink(const LinkKey& k) { return static_cast<int>(k.index) < model(k.section).numLinks(); }

 private:
  const Study& study_;
  std::string base_file_;
  std::optional<Scenario> scenario_;
  std::unique_ptr<RobotModel> plant_, controller_;
};

/// The value text of axis key a at grid value x (or random draw x) for the concrete path.
std::string valueText(const Study& study, const StudyAxisKey& a, const YAML::Node& tree,
                      const std::string& full_key, const std::string& x_text,
                      NominalModels& nominal_models) {
  if (!a.relative) return x_text;
  const double x = std::strtod(x_text.c_str(), nullptr);
  YAML::Node nominal = nodeAt(tree, full_key);
  // A link's volume left to the model's default (mass / density) has that default as nominal.
  if (!nominal.IsDefined() || nominal.IsNull())
    if (const std::optional<LinkKey> k = linkKey(full_key, "displaced_volume_m3");
        k && nominal_models.hasLink(*k) && nominal_models.displaces(*k))
      nominal = YAML::Node(nominal_models.volume(*k));
  const auto scaled = [&](const YAML::Node& n) {
    try {
      return numberText(n.as<double>() * (1.0 + x));
    } catch (const YAML::Exception&) {
      throw axisError(study, a, "relative: " + full_key + " is not a number in the base scenario");
    }
  };
  if (nominal.IsScalar()) return scaled(nominal);
  if (nominal.IsSequence()) {
    std::string out = "[";
    for (std::size_t i = 0; i < nominal.size(); ++i)
      out += (i ? ", " : "") + scaled(nominal[i]);
    return out + "]";
  }
  throw axisError(study, a, "relative: " + full_key + " has no nominal value in the base scenario");
}

/// A file reference given as an axis value of a file section is inlined too.
std::string inlineReference(const Study& study, const StudyAxisKey& a, const std::string& key,
                            const std::string& value) {
  if (std::find(kFileSections.begin(), kFileSections.end(), key) == kFileSections.end())
    return value;
  YAML::Node v = YAML::Load(value);
  const std::string dir = fs::path(study.file).parent_path().string();
  if (!v.IsScalar()) return anchorLibraries(v, dir) ? flowText(v) : value;
  const ConfigSearch found = searchConfigPath(v.as<std::string>(), dir);
  if (found.path.empty())
    throw axisError(study, a, "file '" + value + "' not found");
  YAML::Node inlined = YAML::Clone(io::loadFile(found.path).raw());
  anchorLibraries(inlined, fs::path(found.path).parent_path());
  return flowText(inlined);
}

/// An argument as /bin/sh reads it: quoted unless it is plain.
std::string shellWord(const std::string& s) {
  if (!s.empty() && s.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                        "0123456789_./-+=:,") == std::string::npos)
    return s;
  std::string q = "'";
  for (char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string caseName(int number) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "case_%04d", number);
  return buf;
}

}  // namespace

Study loadStudy(const std::string& path) {
  return io::rethrowYamlErrors(path, [&] {
    const YamlNode root = io::loadFile(path);
    root.expectMap("a study: a map with scenario and axes");
    root.checkKeys({"name", "description", "scenario", "set", "samples", "seed", "axes"});
    Study s;
    s.file = path;
    s.name = root.getOr<std::string>("name", fs::path(path).stem().string());
    const YamlNode scenario = root.required("scenario");
    const fs::path ref(scenario.asNonEmptyString());
    s.scenario_path = ref.is_absolute() ? ref.string()
                                        : (fs::path(path).parent_path() / ref).lexically_normal().string();
    if (!fs::exists(s.scenario_path))
      scenario.fail("scenario file '" + s.scenario_path + "' not found (relative to the study file)");
    if (auto set = root.find("set")) {
      set->expectMap("a map of key paths to values");
      for (const io::YamlEntry& e : set->entries()) {
        const ScenarioOverride o = parseOverride(e.key + "=" + flowText(e.value.raw()));
        s.fixed.push_back(o);
      }
    }
    if (auto v = root.find("samples")) s.samples = v->asIntInRange(1, 10000000);
    if (auto v = root.find("seed")) s.seed = static_cast<std::uint64_t>(v->asIntAtLeast(0));
    const YamlNode axes = root.required("axes");
    axes.expectSequence("a list of axes");
    for (const YamlNode& n : axes.elements()) {
      StudyAxis axis;
      if (n.isMap() && n.has("zip")) {
        n.checkKeys({"zip"});
        const YamlNode zip = n.required("zip");
        zip.expectSequence("a list of axes zipped together");
        for (const YamlNode& k : zip.elements())
          axis.keys.push_back(readAxisKey(k, true));
        if (axis.keys.empty()) zip.fail("expected at least one axis");
        for (const StudyAxisKey& k : axis.keys)
          if (k.values.size() != axis.keys.front().values.size())
            zip.fail("zipped axes need the same number of values: " + axis.keys.front().key +
                     " has " + std::to_string(axis.keys.front().values.size()) + ", " + k.key +
                     " has " + std::to_string(k.values.size()));
      } else {
        axis.keys.push_back(readAxisKey(n, false));
      }
      s.axes.push_back(std::move(axis));
    }
    const bool any_random = std::any_of(s.axes.begin(), s.axes.end(),
                                        [](const StudyAxis& a) { return a.random(); });
    if (s.samples > 1 && !any_random)
      root.required("samples").fail("samples > 1 needs a random axis (uniform, normal, lognormal)");
    return s;
  });
}

// ---- draws ------------------------------------------------------------------------------------

namespace {
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t fnv1a(const std::string& s) {
  app::Fnv1a64 h;
  h.update(s.data(), s.size());
  return h.value();
}
}  // namespace

double studyUniform(std::uint64_t seed, std::uint64_t sample, const std::string& key,
                    std::uint64_t stream) {
  const std::uint64_t x = splitmix64(splitmix64(splitmix64(seed ^ fnv1a(key)) + sample) + stream);
  return static_cast<double>(x >> 11) * 0x1.0p-53;
}

double studyDraw(const StudyAxisKey& a, std::uint64_t seed, std::uint64_t sample,
                 const std::string& key) {
  constexpr double kTwoPi = 6.283185307179586;
  const double u = studyUniform(seed, sample, key, 0);
  if (a.distribution == Distribution::kUniform) return a.p1 + (a.p2 - a.p1) * u;
  const double z = std::sqrt(-2.0 * std::log(1.0 - u)) *
                   std::cos(kTwoPi * studyUniform(seed, sample, key, 1));
  const double n = a.p1 + a.p2 * z;
  return a.distribution == Distribution::kLognormal ? std::exp(n) : n;
}

std::string factorColumnName(const std::string& key_path) {
  return "factor:" + key_path;
}

std::size_t studyCaseCount(const Study& study) {
  std::size_t n = static_cast<std::size_t>(study.samples);
  for (const StudyAxis& a : study.axes)
    if (!a.random()) n *= a.size();
  return n;
}

/// A case's displayed name (its `--label`, so the run's `run_name`): the case name with the
/// controller an axis chose, as `run --set` shows one ("case_0002 [controller=gsta]").
std::string caseLabel(const StudyCase& c) {
  std::vector<ScenarioOverride> chosen;
  std::string type;  // of an inline controller map or a controller.type axis
  for (const StudyValue& v : c.values) {
    chosen.push_back({v.key, v.shown});
    if (v.key == "controller.type") type = v.shown;
    if (v.key == "controller" && v.shown.find('{') != std::string::npos) {
      const io::YamlNode map = io::parseString(v.shown, "controller");
      if (map.isMap() && map.has("type")) type = map.required("type").asString();
    }
  }
  return nameWithControllerOverride(c.name, chosen, type);
}

std::vector<std::string> caseCommand(const PlannedCase& c, const std::string& executable) {
  return {executable, "run", c.scenario_file, "-o", c.output_file, "-q", "--label", caseLabel(c.spec)};
}

StudyPlan planStudy(const Study& study, const std::string& dir, const std::string& executable) {
  const std::size_t count = studyCaseCount(study);
  if (count > 1000000)
    throw InputError(study.file, "axes", 0,
                     "the study expands to " + std::to_string(count) + " cases, more than 1000000");
  StudyPlan plan;
  plan.name = study.name;
  std::error_code ec;
  plan.dir = fs::absolute(dir, ec).lexically_normal().string();
  // A study that fails planning (an invalid case) must not leave a new, half-planned study
  // directory behind; a directory that existed (a resumed study) is left as it was found,
  // apart from case files already rewritten.
  struct RemoveIfNew {
    std::string dir;
    bool armed;
    ~RemoveIfNew() {
      std::error_code ignored;
      if (armed) fs::remove_all(dir, ignored);
    }
  } cleanup{plan.dir, !fs::exists(plan.dir, ec)};
  for (const char* sub : {"cases", "runs", "logs"}) {
    fs::create_directories(fs::path(plan.dir) / sub, ec);
    if (ec) throw OutputError(plan.dir + "/" + sub + ": cannot create the directory: " + ec.message());
  }
  const std::string base_dir = fs::path(study.scenario_path).parent_path().string();
  const YAML::Node tree = io::rethrowYamlErrors(study.scenario_path, [&] { return inlinedBase(study, base_dir); });
  const std::string base_file = plan.dir + "/base.yaml";
  YAML::Emitter emitted;
  emitted << tree;
  writeFileAtomically(base_file, "# " + study.name + ": the base scenario of the study " + study.file +
                           ", file references inlined\n" + emitted.c_str() + "\n");

  // Each axis key, expanded over [*] on the base scenario once.
  struct Concrete {
    const StudyAxisKey* axis;
    std::string model_key;  // robot-relative (targets) or scenario key
    std::vector<std::string> scenario_keys;
  };
  std::vector<std::vector<Concrete>> concrete(study.axes.size());
  for (std::size_t i = 0; i < study.axes.size(); ++i)
    for (const StudyAxisKey& a : study.axes[i].keys) {
      const std::vector<Segment> segs = splitKey(a.key);
      if (segs.empty()) throw axisError(study, a, "malformed key path '" + a.key + "'");
      const YAML::Node scope = a.target == StudyTarget::kScenario ? tree : tree[modelSection(a.target)];
      std::vector<std::string> paths;
      expandPaths(scope, segs, 0, "", paths);
      if (paths.empty()) throw axisError(study, a, "'" + a.key + "': [*] matches no list in the base scenario");
      for (const std::string& p : paths) {
        Concrete c{&a, p, {}};
        if (a.target == StudyTarget::kScenario) c.scenario_keys = {p};
        if (a.target == StudyTarget::kPlant || a.target == StudyTarget::kBoth)
          c.scenario_keys.push_back("robot." + p);
        if (a.target == StudyTarget::kController || a.target == StudyTarget::kBoth)
          c.scenario_keys.push_back("controller_robot." + p);
        concrete[i].push_back(std::move(c));
      }
    }

  // fixed_volume: every link whose mass an axis changes keeps its nominal displaced volume,
  // written out explicitly (before the axes' values, so that an axis on the volume itself wins).
  NominalModels nominal_models(study, base_file);
  std::vector<ScenarioOverride> held;
  for (std::size_t i = 0; i < study.axes.size(); ++i)
    for (const Concrete& k : concrete[i]) {
      if (!k.axis->fixed_volume) continue;
      for (const std::string& key : k.scenario_keys) {
        const std::optional<LinkKey> link = linkKey(key, "mass_kg");
        if (!link)
          throw axisError(study, *k.axis,
                          "fixed_volume: '" + key +
                              "' is not the mass_kg of a link of robot or "
                              "controller_robot");
        if (!nominal_models.hasLink(*link))
          throw axisError(study, *k.axis, "fixed_volume: '" + key + "' names no link of the robot");
        // A link out of the fluid displaces nothing: its mass is all weight already.
        if (!nominal_models.displaces(*link)) continue;
        const std::string volume_key =
            link->section + ".links[" + std::to_string(link->index) + "].displaced_volume_m3";
        if (std::none_of(held.begin(), held.end(),
                         [&](const ScenarioOverride& o) { return o.key_path == volume_key; }))
          held.push_back({volume_key, numberText(nominal_models.volume(*link))});
      }
    }

  const std::size_t samples = static_cast<std::size_t>(study.samples);
  for (std::size_t c = 0; c < count; ++c) {
    PlannedCase pc;
    pc.spec.number = static_cast<int>(c + 1);
    pc.spec.name = caseName(pc.spec.number);
    pc.spec.sample = static_cast<int>(c % samples);
    pc.spec.overrides = study.fixed;
    pc.spec.held = held;
    pc.spec.overrides.insert(pc.spec.overrides.end(), held.begin(), held.end());
    // Grid indices: the last grid axis varies fastest, samples fastest of all.
    std::vector<std::size_t> index(study.axes.size(), 0);
    std::size_t g = c / samples;
    for (std::size_t i = study.axes.size(); i-- > 0;)
      if (!study.axes[i].random()) {
        index[i] = g % study.axes[i].size();
        g /= study.axes[i].size();
      }
    for (std::size_t i = 0; i < study.axes.size(); ++i)
      for (const Concrete& k : concrete[i]) {
        const StudyAxisKey& a = *k.axis;
        // A common draw is keyed by the pattern: every element of [*] gets the same x.
        const std::string x =
            a.distribution == Distribution::kNone
                ? a.values[index[i]]
                : numberText(studyDraw(a, study.seed, static_cast<std::uint64_t>(pc.spec.sample),
                                       a.common ? a.key : k.model_key));
        std::string shown;
        for (const std::string& key : k.scenario_keys) {
          std::string v = valueText(study, a, tree, key, x, nominal_models);
          if (shown.empty()) shown = v;
          v = inlineReference(study, a, key, v);
          pc.spec.overrides.push_back({key, v});
        }
        const std::string factor =
            a.relative ? numberText(1.0 + std::strtod(x.c_str(), nullptr)) : std::string();
        pc.spec.values.push_back({k.scenario_keys.front(), shown, factor});
      }
    pc.scenario_file = plan.dir + "/cases/" + pc.spec.name + ".yaml";
    pc.output_file = plan.dir + "/runs/" + pc.spec.name + ".h5";
    pc.log_file = plan.dir + "/logs/" + pc.spec.name + ".log";
    pc.spec.overrides.push_back({"output.path", pc.output_file});
    Scenario sc;
    try {
      sc = loadScenario(base_file, pc.spec.overrides);
    } catch (const InputError& e) {
      // base.yaml is the study's own inlined copy (removed again if the plan fails): name the
      // key, not that file.
      std::string why = e.what();
      if (why.rfind(base_file + ": ", 0) == 0) why.erase(0, base_file.size() + 2);
      throw InputError(study.file, pc.spec.name, 0, "the case is not a valid scenario: " + why);
    }
    std::string text = "# " + pc.spec.name + " of the study " + study.name + " (" + study.file + ")";
    for (const StudyValue& v : pc.spec.values)
      text += "\n#   " + v.key + " = " + v.shown;
    for (const ScenarioOverride& h : pc.spec.held)
      text +=
          "\n#   " + h.key_path + " = " + h.value + " (held at its nominal value: fixed_volume)";
    text += "\n" + sc.resolved_yaml;
    if (fs::exists(pc.scenario_file) && readTextFile(pc.scenario_file) != text) {
      // Another study (or an edited one) planned this case before: its output is stale.
      fs::remove(pc.output_file, ec);
      fs::remove(pc.log_file, ec);
    }
    if (!fs::exists(pc.scenario_file) || readTextFile(pc.scenario_file) != text)
      writeFileAtomically(pc.scenario_file, text);
    for (const StudyValue& v : pc.spec.values) {
      if (std::find(plan.value_columns.begin(), plan.value_columns.end(), v.key) ==
          plan.value_columns.end())
        plan.value_columns.push_back(v.key);
      if (!v.factor.empty() && std::find(plan.factor_columns.begin(), plan.factor_columns.end(),
                                         v.key) == plan.factor_columns.end())
        plan.factor_columns.push_back(v.key);
    }
    plan.cases.push_back(std::move(pc));
  }

  std::string jobs;
  for (const PlannedCase& pc : plan.cases) {
    std::string line;
    for (const std::string& arg : caseCommand(pc, executable))
      line += (line.empty() ? "" : " ") + shellWord(arg);
    jobs += line + "\n";
  }
  writeFileAtomically(plan.dir + "/jobs.txt", jobs);
  cleanup.armed = false;
  return plan;
}

}  // namespace aiauv
