#include "aiauv/app/study.hpp"
#include "app/fnv1a.hpp"
#include "app/key_path.hpp"
#include "app/study_schema.hpp"
#include "app/text_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>
#include <memory>
#include <optional>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/model/robot_model.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv {
namespace fs = std::filesystem;
using io::YamlNode;

namespace {

using app::KeyPathSegment;
using app::keyPathText;

/// The shortest text that reads back as the same double.
std::string numberText(double v) {
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

void setFlowStyle(YAML::Node node) {
  if (!node.IsMap() && !node.IsSequence()) return;
  node.SetStyle(YAML::EmitterStyle::Flow);
  for (auto it = node.begin(); it != node.end(); ++it)
    setFlowStyle(node.IsMap() ? it->second : *it);
}

/// The node on one line. The emitter follows a node's own style before the Flow manipulator, so
/// a value written in block style (a map over several lines) is set to flow style first: the
/// text goes into the case files' one-line comments and the manifest's cells.
std::string flowText(const YAML::Node& node) {
  YAML::Node flow = YAML::Clone(node);
  setFlowStyle(flow);
  YAML::Emitter out;
  out << YAML::Flow << flow;
  return out.c_str();
}

std::vector<double> rangeTriple(const YamlNode& n, const std::string& what) {
  n.expectSequence("a list [start, stop, count]");
  if (n.size() != 3) n.fail(what + " takes [start, stop, count], got " + std::to_string(n.size()) + " values");
  const double a = n.at(0).asPlausibleDouble(app::kMaxAxisParameter),
               b = n.at(1).asPlausibleDouble(app::kMaxAxisParameter);
  const int count = n.at(2).asIntInRange(1, app::kMaxRangeCount);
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

// ---- key paths with [*] on the base scenario ------------------------------------------------

using Segment = KeyPathSegment;

/// The segments of an axis key path (app/key_path.hpp, with [*]). An index is digits or `*`
/// and nothing else: `links[-1]`, `links[x]` or `links[1x]` name no link (read loosely they
/// became [*], [0] and [1]). Throws std::invalid_argument saying what is wrong.
std::vector<Segment> splitKey(const std::string& path) {
  try {
    return app::parseKeyPath(path, app::Wildcard::kAllowed);
  } catch (const app::KeyPathError& e) {
    if (e.kind() != app::KeyPathError::Kind::kMalformed) throw;
    throw std::invalid_argument("malformed key path '" + path + "': " + e.what());
  }
}

std::string pathText(const std::vector<Segment>& segs, std::size_t n) {
  return keyPathText(segs, n);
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

/// The node at segments [from, end) below node, or a null node. Walks by reference: no copy of
/// the tree per key (that made planning quadratic in the number of links).
YAML::Node descend(const YAML::Node& node, const std::vector<Segment>& segs, std::size_t from) {
  YAML::Node cur = node;  // shares the tree; reset() below rebinds, never assigns into it
  for (std::size_t i = from; i < segs.size(); ++i) {
    const YAML::Node& c = cur;
    if (!segs[i].key.empty() ? !c.IsMap()
                             : !c.IsSequence() || segs[i].index < 0 ||
                                   static_cast<std::size_t>(segs[i].index) >= c.size())
      return YAML::Node();
    // Const lookups: a missing key gives an undefined node instead of inserting one.
    const YAML::Node child =
        !segs[i].key.empty() ? c[segs[i].key] : c[static_cast<std::size_t>(segs[i].index)];
    if (!child.IsDefined()) return YAML::Node();
    cur.reset(child);
  }
  return cur;
}

StudyAxisKey readAxisKey(const YamlNode& n, bool in_zip) {
  n.expectMap("an axis: a map with key and values, linspace, logspace, uniform, normal or lognormal");
  StudyAxisKey a;
  a.line = n.line();
  // The value sources are the loader's structure, read at their turns; the rule that exactly
  // one is given, and the checks of common and fixed_volume, are the schema's.
  io::LoaderSteps steps = {{"key", [&](const YamlNode& axis) {
                              try {
                                splitKey(a.key);
                              } catch (const std::invalid_argument& e) {
                                axis.required("key").fail(e.what());
                              }
                            }},
                           {"values", [&](const YamlNode& axis) {
                              if (auto v = axis.find("values")) {
                                v->expectSequence();
                                if (v->size() == 0) v->fail("expected at least one value");
                                for (const YamlNode& e : v->elements())
                                  a.values.push_back(flowText(e.raw()));
                              }
                            }}};
  for (const char* k : {"linspace", "logspace"})
    steps.push_back({k, [&a, k](const YamlNode& axis) {
                       if (auto v = axis.find(k))
                         for (double x : rangeTriple(*v, k))
                           a.values.push_back(numberText(x));
                     }});
  const std::vector<std::pair<std::string, Distribution>> dists = {
      {"uniform", Distribution::kUniform},
      {"normal", Distribution::kNormal},
      {"lognormal", Distribution::kLognormal}};
  for (const auto& [key, dist] : dists)
    steps.push_back({key, [&a, in_zip, k = key, d = dist](const YamlNode& axis) {
                       const std::optional<YamlNode> v = axis.find(k);
                       if (!v) return;
                       if (in_zip)
                         v->fail("a random axis cannot be zipped (draws are independent)");
                       v->expectSequence();
                       if (v->size() != 2)
                         v->fail(k + (d == Distribution::kUniform  ? " takes [low, high]"
                                      : d == Distribution::kNormal ? " takes [mean, std]"
                                                  : " takes [mu, sigma] (of the logarithm)"));
                       a.distribution = d;
                       a.p1 = v->at(0).asPlausibleDouble(app::kMaxAxisParameter);
                       a.p2 = v->at(1).asPlausibleDouble(app::kMaxAxisParameter);
                       if (d == Distribution::kUniform && !(a.p1 < a.p2))
                         v->fail("uniform needs low < high, got [" + numberText(a.p1) + ", " +
                                 numberText(a.p2) + "]");
                       if (d != Distribution::kUniform && a.p2 < 0.0)
                         v->fail(k + " needs a non-negative deviation, got " + numberText(a.p2));
                     }});
  app::studyAxisSchema().read(n, a, {}, steps);
  // Each case writes its own output (DIR/runs/case_NNNN.h5): an axis on the path would be
  // overridden by it, yet listed in the manifest as if it had been used.
  if (a.target == StudyTarget::kScenario) {
    const std::vector<Segment> segs = splitKey(a.key);
    bool path = segs.size() >= 2 && segs[0].key == "output" && segs[1].key == "path";
    if (segs.size() == 1 && segs[0].key == "output")
      for (const std::string& v : a.values) {
        const YAML::Node value = YAML::Load(v);
        path = path || (value.IsMap() && value["path"]);
      }
    if (path)
      n.required("key").fail(
          "output.path cannot be swept: every case writes its own output, DIR/runs/"
          "case_NNNN.h5 (sweep -o DIR chooses the directory)");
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

YAML::Node inlinedBase(const Study& study, const std::string& base_dir, bool& pinned) {
  const YamlNode root = io::loadFile(study.scenario_path);
  if (!root.isMap()) root.fail("a scenario must be a map of keys");
  YAML::Node tree = YAML::Clone(root.raw());
  anchorLibraries(tree, base_dir);
  for (const app::FileSection& section : app::fileSections()) {
    const std::string& key = section.key;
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
  pinned = one_model && !tree["controller_robot"];
  if (pinned) tree["controller_robot"] = YAML::Clone(tree["robot"]);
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
  std::vector<Segment> segs;
  try {
    segs = app::parseKeyPath(scenario_key);
  } catch (const app::KeyPathError&) {
    return {};
  }
  if (segs.size() != 4 || (segs[0].key != "robot" && segs[0].key != "controller_robot") ||
      segs[1].key != "links" || !segs[2].isIndex() || segs[3].key != leaf)
    return {};
  return LinkKey{segs[0].key, static_cast<std::size_t>(segs[2].index)};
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

/// A case's scenario while its overrides are chosen: the base tree under the overrides chosen
/// so far, as the loader applies them (a section-replacing key before the keys inside it, so
/// the deepest overridden prefix of a path holds its value). Nominal values of relative axes
/// and the lists [*] expands over are read here, so they come from the robot or controller the
/// case really uses, not from the base scenario's.
class CaseTree {
 public:
  explicit CaseTree(const YAML::Node& base) : base_(base) {}

  void set(const std::string& key, const std::string& value) {
    const std::string k = pathText(splitKey(key), std::string::npos);
    values_[k] = value;
    parsed_.erase(k);
  }

  struct Found {
    YAML::Node node;
    std::string via;  ///< the override whose value holds the path; "" for the base scenario
  };
  Found at(const std::string& path) {
    const std::vector<Segment> segs = splitKey(path);
    for (std::size_t n = segs.size(); n > 0; --n) {
      const auto it = values_.find(pathText(segs, n));
      if (it == values_.end()) continue;
      auto p = parsed_.find(it->first);
      if (p == parsed_.end()) {
        YAML::Node v;
        try {
          v = YAML::Load(it->second);
        } catch (const YAML::Exception&) {
          v = YAML::Node(it->second);
        }
        p = parsed_.emplace(it->first, v).first;
      }
      return {descend(p->second, segs, n), it->first};
    }
    return {descend(base_, segs, 0), ""};
  }

 private:
  YAML::Node base_;
  std::map<std::string, std::string> values_;
  std::map<std::string, YAML::Node> parsed_;
};

/// The value text of relative axis key a at x (grid value or draw) for the concrete scenario
/// path: nominal * (1 + x), the nominal from the case's own scenario.
std::string relativeValue(const Study& study, const StudyAxisKey& a, CaseTree& view,
                          const std::string& full_key, const std::string& x_text,
                          NominalModels& nominal_models) {
  const double x = std::strtod(x_text.c_str(), nullptr);
  const CaseTree::Found found = view.at(full_key);
  YAML::Node nominal = found.node;
  const std::string where =
      found.via.empty() ? std::string("the base scenario") : "the case's " + found.via;
  // A link's volume left to the model's default (mass / density) has that default as nominal
  // (the base scenario's robot only: the model of a swept robot is not built here).
  if (!nominal.IsDefined() || nominal.IsNull()) {
    if (!found.via.empty())
      throw axisError(study, a, "relative: " + full_key + " has no nominal value in " + where);
    if (const std::optional<LinkKey> k = linkKey(full_key, "displaced_volume_m3");
        k && nominal_models.hasLink(*k) && nominal_models.displaces(*k))
      nominal = YAML::Node(nominal_models.volume(*k));
  }
  const auto scaled = [&](const YAML::Node& n) {
    try {
      return numberText(n.as<double>() * (1.0 + x));
    } catch (const YAML::Exception&) {
      throw axisError(study, a, "relative: " + full_key + " is not a number in " + where);
    }
  };
  if (nominal.IsScalar()) return scaled(nominal);
  if (nominal.IsSequence()) {
    std::string out = "[";
    for (std::size_t i = 0; i < nominal.size(); ++i)
      out += (i ? ", " : "") + scaled(nominal[i]);
    return out + "]";
  }
  throw axisError(study, a, "relative: " + full_key + " has no nominal value in " + where);
}

/// A file reference given as an axis value of a file section is inlined too.
std::string inlineReference(const Study& study, const StudyAxisKey& a, const std::string& key,
                            const std::string& value) {
  if (!app::findFileSection(key)) return value;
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

/// Why name cannot be a study's name ("" when it can).
std::string studyNameProblem(const std::string& name) {
  const std::string allowed =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._+-";
  if (name.empty()) return "a study name must not be empty";
  if (name.size() > 200) return "a study name has at most 200 characters";
  if (std::any_of(name.begin(), name.end(), [](char c) { return c >= 0 && c < 0x20; }))
    return "a study name must not contain control characters (a line break, a tab)";
  if (name == "." || name == ".." || name.find_first_not_of(allowed) != std::string::npos)
    return "a study name is a plain file name (letters, digits, '.', '_', '+', '-'; not '.' "
           "or '..'), got '" +
           (name.size() > 60 ? name.substr(0, 57) + "..." : name) + "'";
  return "";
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
    Study s;
    s.file = path;
    s.name = fs::path(path).stem().string();
    // The set overrides and the axes are the loader's structure, read at their turns.
    const auto checkName = [&](const YamlNode& top) {
      // The name is the default directory (results/NAME) and goes into generated files: a plain
      // file name, so that it neither leaves results/ nor breaks a YAML comment.
      if (const std::string why = studyNameProblem(s.name); !why.empty()) {
        if (auto n = top.find("name")) n->fail(why);
        throw InputError(path, "name", 0, why + " (the study's name defaults to the file's stem; "
                                                "give a name: key)");
      }
    };
    const auto readSet = [&](const YamlNode& top) {
      if (auto set = top.find("set")) {
        set->expectMap("a map of key paths to values");
        for (const io::YamlEntry& e : set->entries()) {
          const ScenarioOverride o = parseOverride(e.key + "=" + flowText(e.value.raw()));
          if (o.key_path == "output.path" || o.key_path.rfind("output.path.", 0) == 0 ||
              (o.key_path == "output" && e.value.isMap() && e.value.has("path")))
            e.value.fail(
                "output.path cannot be set for a study: every case writes its own output, "
                "DIR/runs/case_NNNN.h5 (sweep -o DIR chooses the directory)");
          s.fixed.push_back(o);
        }
      }
    };
    const auto readAxes = [&](const YamlNode& top) {
      const YamlNode axes = top.required("axes");
      axes.expectSequence("a list of axes");
      for (const YamlNode& n : axes.elements()) {
        StudyAxis axis;
        if (n.isMap() && n.has("zip")) {
          n.checkKeys(app::studyZipSchema().keys());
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
    };
    app::studyTopLevelSchema().read(root, s, app::StudyReadContext{path},
                                    {{"name", checkName}, {"set", readSet}, {"axes", readAxes}});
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
  // Saturating: four axes of 65536 values are 2^64 cases, which must not wrap to 0 (or to the
  // first few hundred points of the last axis) and be planned as a small study.
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  std::size_t n = static_cast<std::size_t>(study.samples);
  for (const StudyAxis& a : study.axes)
    if (!a.random()) {
      if (a.size() != 0 && n > kMax / a.size()) return kMax;
      n *= a.size();
    }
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

StudyDirLock::StudyDirLock(const std::string& dir) {
  const std::string path = dir + "/.lock";
  // No O_CLOEXEC: the workers keep the lock (study.hpp).
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW, 0644);
  if (fd_ < 0) throw OutputError(path + ": cannot create the lock file: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    char holder[32] = {0};
    [[maybe_unused]] const ssize_t n = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    fd_ = -1;
    if (err == EWOULDBLOCK) {
      std::string pid(holder);
      while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
      throw StudyLocked(dir + ": another sweep is working in this study directory" +
                        (pid.empty() ? std::string() : " (pid " + pid + ")") +
                        "; wait for it to end or stop it: two sweeps would run the same cases");
    }
    throw OutputError(path + ": cannot lock: " + std::strerror(err));
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
    // The lock holds without the pid; only the refusal message of another sweep is shorter.
  }
}

StudyDirLock::~StudyDirLock() {
  if (fd_ >= 0) ::close(fd_);
}

std::vector<std::string> caseCommand(const PlannedCase& c, const std::string& executable) {
  return {executable, "run", c.scenario_file, "-o", c.output_file, "-q", "--label", caseLabel(c.spec)};
}

namespace {

/// The output samples of a completed run of duration_s at rate_hz: the run loop's grid
/// (src/sim/run_loop.cpp: a sample at 0, at every k / rate within the run, and at the end),
/// counted the same way, so that resume can tell a complete output from a cut one.
long expectedOutputSamples(double duration_s, double rate_hz) {
  const double t_end = duration_s;
  const double eps = 1e-9 * std::max(1.0, std::abs(t_end));
  long samples = 1, k = 1;
  double t = 0.0;
  while (t < t_end - eps) {
    t = std::min(static_cast<double>(k) / rate_hz, t_end);
    ++samples;
    const double estimate = std::floor((t + eps) * rate_hz) - 1.0;
    if (estimate > static_cast<double>(k) && estimate < 9.0e18 &&
        static_cast<double>(static_cast<long>(estimate)) / rate_hz <= t + eps)
      k = static_cast<long>(estimate);
    while (static_cast<double>(k) / rate_hz <= t + eps)
      ++k;
  }
  return samples;
}

bool isFileSection(const std::string& key) { return app::findFileSection(key) != nullptr; }

/// The job list, written line by line under a temporary name and renamed when complete.
class JobList {
 public:
  explicit JobList(std::string path)
      : path_(std::move(path)), tmp_(path_ + ".tmp-" + std::to_string(::getpid())) {
    out_.open(tmp_, std::ios::binary | std::ios::trunc);
    if (!out_) throw OutputError(path_ + ": cannot write");
  }
  ~JobList() {
    if (!done_) {
      out_.close();
      std::error_code ignored;
      fs::remove(tmp_, ignored);
    }
  }
  void add(const std::string& line) { out_ << line << '\n'; }
  void finish() {
    out_.close();
    if (!out_) throw OutputError(path_ + ": cannot write");
    std::error_code ec;
    fs::rename(tmp_, path_, ec);
    if (ec) throw OutputError(path_ + ": cannot write: " + ec.message());
    done_ = true;
  }

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool done_ = false;
};

}  // namespace

StudyPlan planStudy(const Study& study, const std::string& dir, const std::string& executable,
                    const std::atomic<int>* stop_signal) {
  const std::size_t count = studyCaseCount(study);
  if (count > kMaxStudyCases) {
    // The exact product when it fits, else its size (it saturated).
    double product = static_cast<double>(study.samples);
    for (const StudyAxis& a : study.axes)
      if (!a.random()) product *= static_cast<double>(a.size());
    char approx[32];
    std::snprintf(approx, sizeof approx, "%.4g", product);
    const bool saturated = count == std::numeric_limits<std::size_t>::max();
    throw InputError(study.file, "axes", 0,
                     "the study expands to " +
                         (saturated ? std::string(approx) : std::to_string(count)) +
                         " cases, more than " + std::to_string(kMaxStudyCases));
  }
  StudyPlan plan;
  plan.name = study.name;
  std::error_code ec;
  plan.dir = fs::absolute(dir, ec).lexically_normal().string();
  // A study that fails planning (an invalid case, a signal) must not leave a new, half-planned
  // study directory behind; a directory that existed (a resumed study) is left as it was
  // found, apart from case files already rewritten. Anything at the path, a dangling symbolic
  // link included, existed: it is the user's, never removed.
  struct RemoveIfNew {
    std::string dir;
    bool armed;
    ~RemoveIfNew() {
      std::error_code ignored;
      if (armed) fs::remove_all(dir, ignored);
    }
  } cleanup{plan.dir, fs::symlink_status(plan.dir, ec).type() == fs::file_type::not_found};
  for (const char* sub : {"cases", "runs", "logs"}) {
    fs::create_directories(fs::path(plan.dir) / sub, ec);
    if (ec) throw OutputError(plan.dir + "/" + sub + ": cannot create the directory: " + ec.message());
  }
  try {
    plan.lock = std::make_shared<StudyDirLock>(plan.dir);
  } catch (const OutputError&) {
    cleanup.armed = false;  // the directory is the other sweep's now
    throw;
  }
  const auto checkStop = [&] {
    if (stop_signal && stop_signal->load() != 0) throw StudyInterrupted(stop_signal->load());
  };
  const std::string base_dir = fs::path(study.scenario_path).parent_path().string();
  bool pinned = false;
  const YAML::Node tree = io::rethrowYamlErrors(
      study.scenario_path, [&] { return inlinedBase(study, base_dir, pinned); });
  const std::string base_file = plan.dir + "/base.yaml";
  YAML::Emitter emitted;
  emitted << tree;
  writeFileAtomically(base_file, "# " + study.name + ": the base scenario of the study " + study.file +
                           ", file references inlined\n" + emitted.c_str() + "\n");

  const auto scenarioKeys = [](const StudyAxisKey& a, const std::string& p) {
    std::vector<std::string> keys;
    const std::string sep = !p.empty() && p[0] == '[' ? "" : ".";
    if (a.target == StudyTarget::kScenario) keys = {p};
    if (a.target == StudyTarget::kPlant || a.target == StudyTarget::kBoth)
      keys.push_back("robot" + sep + p);
    if (a.target == StudyTarget::kController || a.target == StudyTarget::kBoth)
      keys.push_back("controller_robot" + sep + p);
    return keys;
  };
  // The concrete paths of an axis key: [*] expanded over the list the case's scenario has there.
  const auto expand = [&](const StudyAxisKey& a, CaseTree& view) {
    const std::vector<Segment> segs = splitKey(a.key);
    std::size_t star = 0;
    while (star < segs.size() && !segs[star].isEveryElement())
      ++star;
    if (star == segs.size()) return std::vector<std::string>{a.key};
    const std::string scope = pathText(segs, star);
    const std::string section = a.target == StudyTarget::kScenario ? "" : modelSection(a.target);
    const std::string full =
        section.empty() ? scope
        : scope.empty() ? section
                        : section + (scope[0] == '[' ? "" : ".") + scope;
    const CaseTree::Found found = full.empty() ? CaseTree::Found{tree, ""} : view.at(full);
    std::vector<std::string> paths;
    expandPaths(found.node, segs, star, scope, paths);
    if (paths.empty())
      throw axisError(study, a,
                      "'" + a.key + "': [*] matches no list in " +
                          (found.via.empty() ? std::string("the base scenario")
                                             : "the case's " + found.via));
    return paths;
  };

  // fixed_volume: every link whose mass an axis changes keeps its nominal displaced volume,
  // written out explicitly (before the axes' values, so that an axis on the volume itself wins).
  NominalModels nominal_models(study, base_file);
  std::vector<ScenarioOverride> held;
  {
    CaseTree base_view(tree);
    for (const StudyAxis& axis : study.axes)
      for (const StudyAxisKey& a : axis.keys) {
        if (!a.fixed_volume) continue;
        for (const std::string& p : expand(a, base_view))
          for (const std::string& key : scenarioKeys(a, p)) {
            const std::optional<LinkKey> link = linkKey(key, "mass_kg");
            if (!link)
              throw axisError(study, a,
                              "fixed_volume: '" + key +
                                  "' is not the mass_kg of a link of robot or "
                                  "controller_robot");
            if (!nominal_models.hasLink(*link))
              throw axisError(study, a, "fixed_volume: '" + key + "' names no link of the robot");
            // A link out of the fluid displaces nothing: its mass is all weight already.
            if (!nominal_models.displaces(*link)) continue;
            const std::string volume_key = link->section + ".links[" +
                                           std::to_string(link->index) + "].displaced_volume_m3";
            if (std::none_of(held.begin(), held.end(),
                             [&](const ScenarioOverride& o) { return o.key_path == volume_key; }))
              held.push_back({volume_key, numberText(nominal_models.volume(*link))});
          }
      }
  }

  // The manifest's order of values: axis by axis, key by key.
  std::vector<const StudyAxisKey*> axis_keys;
  std::vector<std::size_t> axis_of_key;
  for (std::size_t i = 0; i < study.axes.size(); ++i)
    for (const StudyAxisKey& a : study.axes[i].keys) {
      axis_keys.push_back(&a);
      axis_of_key.push_back(i);
    }
  std::vector<std::string> held_prefixes;  // strict prefixes of the held keys
  for (const ScenarioOverride& h : held) {
    const std::vector<Segment> segs = splitKey(h.key_path);
    for (std::size_t n = 1; n < segs.size(); ++n)
      held_prefixes.push_back(pathText(segs, n));
  }
  std::sort(held_prefixes.begin(), held_prefixes.end());
  held_prefixes.erase(std::unique(held_prefixes.begin(), held_prefixes.end()), held_prefixes.end());

  JobList jobs(plan.dir + "/jobs.txt");
  std::set<std::string> value_columns, factor_columns;
  const std::size_t samples = static_cast<std::size_t>(study.samples);
  for (std::size_t c = 0; c < count; ++c) {
    checkStop();
    PlannedCase pc;
    pc.spec.number = static_cast<int>(c + 1);
    pc.spec.name = caseName(pc.spec.number);
    pc.spec.sample = static_cast<int>(c % samples);
    CaseTree view(tree);
    std::vector<ScenarioOverride> overrides = study.fixed;
    overrides.insert(overrides.end(), held.begin(), held.end());
    for (const ScenarioOverride& o : overrides)
      view.set(o.key_path, o.value);
    // Grid indices: the last grid axis varies fastest, samples fastest of all.
    std::vector<std::size_t> index(study.axes.size(), 0);
    std::size_t g = c / samples;
    for (std::size_t i = study.axes.size(); i-- > 0;)
      if (!study.axes[i].random()) {
        index[i] = g % study.axes[i].size();
        g /= study.axes[i].size();
      }
    // Each scenario key has one axis: a second would make the grid larger while the first had
    // no effect.
    std::unordered_map<std::string, const StudyAxisKey*> assigned;
    std::vector<std::vector<StudyValue>> values(axis_keys.size());
    // Absolute values without [*] first: they may replace a section (robot, controller) that
    // the nominal of a relative axis or the list of a [*] axis is read from.
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 1) {
        // A plant-only axis pins the controller's model to the nominal robot: the swept one
        // when an axis chose the robot.
        const auto robot = assigned.find("robot");
        if (pinned && robot != assigned.end() && !assigned.count("controller_robot"))
          for (const ScenarioOverride& o : overrides)
            if (o.key_path == "robot") {
              view.set("controller_robot", o.value);
              overrides.push_back({"controller_robot", o.value});
              break;
            }
        for (const std::string& prefix : held_prefixes)
          if (const auto it = assigned.find(prefix); it != assigned.end())
            throw axisError(study, *it->second,
                            "fixed_volume holds the displaced volumes of the base scenario's "
                            "robot, and this axis replaces '" +
                                prefix +
                                "': not supported (write the volumes into the swept robot "
                                "files instead)");
      }
      for (std::size_t k = 0; k < axis_keys.size(); ++k) {
        const StudyAxisKey& a = *axis_keys[k];
        const bool late = a.relative || a.key.find("[*]") != std::string::npos;
        if (late != (pass == 1)) continue;
        for (const std::string& p : expand(a, view)) {
          // A common draw is keyed by the pattern: every element of [*] gets the same x.
          const std::string x =
              a.distribution == Distribution::kNone
                  ? a.values[index[axis_of_key[k]]]
                  : numberText(studyDraw(a, study.seed, static_cast<std::uint64_t>(pc.spec.sample),
                                         a.common ? a.key : p));
          std::string shown;
          const std::vector<std::string> keys = scenarioKeys(a, p);
          for (const std::string& key : keys) {
            const std::string canonical = pathText(splitKey(key), std::string::npos);
            const auto [it, fresh] = assigned.emplace(canonical, &a);
            if (!fresh)
              throw axisError(study, a,
                              "sets " + key + ", which the axis on '" + it->second->key +
                                  "' (line " + std::to_string(it->second->line) +
                                  ") sets already: one axis per value");
            std::string v =
                a.relative ? relativeValue(study, a, view, key, x, nominal_models) : x;
            if (shown.empty()) shown = v;
            v = inlineReference(study, a, key, v);
            if (!late) view.set(key, v);
            overrides.push_back({key, std::move(v)});
          }
          const std::string factor =
              a.relative ? numberText(1.0 + std::strtod(x.c_str(), nullptr)) : std::string();
          values[k].push_back({keys.front(), shown, factor});
        }
      }
    }
    for (std::vector<StudyValue>& v : values)
      for (StudyValue& sv : v)
        pc.spec.values.push_back(std::move(sv));
    // The loader applies overrides in order: a key that replaces a section goes before the
    // keys inside it, or it would wipe them out (a controller axis after controller.gains.phi).
    std::vector<std::pair<std::size_t, std::size_t>> depth_order;
    for (std::size_t i = 0; i < overrides.size(); ++i)
      depth_order.push_back({splitKey(overrides[i].key_path).size(), i});
    std::stable_sort(depth_order.begin(), depth_order.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<ScenarioOverride> ordered;
    ordered.reserve(overrides.size() + 1);
    for (const auto& [depth, i] : depth_order)
      ordered.push_back(std::move(overrides[i]));
    pc.scenario_file = plan.dir + "/cases/" + pc.spec.name + ".yaml";
    pc.output_file = plan.dir + "/runs/" + pc.spec.name + ".h5";
    pc.log_file = plan.dir + "/logs/" + pc.spec.name + ".log";
    ordered.push_back({"output.path", pc.output_file});
    Scenario sc;
    try {
      sc = loadScenario(base_file, ordered);
    } catch (const InputError& e) {
      // base.yaml is the study's own inlined copy (removed again if the plan fails): name the
      // key, not that file.
      std::string why = e.what();
      if (why.rfind(base_file + ": ", 0) == 0) why.erase(0, base_file.size() + 2);
      throw InputError(study.file, pc.spec.name, 0, "the case is not a valid scenario: " + why);
    }
    // The values the case runs with, read back from its resolved scenario (a file a section
    // axis chose stays named by its file).
    const YAML::Node resolved = YAML::Load(sc.resolved_yaml);
    for (StudyValue& v : pc.spec.values)
      if (!isFileSection(v.key)) v.shown = flowText(descend(resolved, splitKey(v.key), 0));
    pc.expected_samples = expectedOutputSamples(sc.duration_s, sc.output.rate_hz);
    std::string text = "# " + pc.spec.name + " of the study " + study.name + " (" + study.file + ")";
    for (const StudyValue& v : pc.spec.values)
      text += "\n#   " + v.key + " = " + v.shown;
    for (const ScenarioOverride& h : held)
      text +=
          "\n#   " + h.key_path + " = " + h.value + " (held at its nominal value: fixed_volume)";
    text += "\n" + sc.resolved_yaml;
    const bool exists = fs::exists(pc.scenario_file, ec);
    const bool same = exists && readTextFile(pc.scenario_file) == text;
    if (exists && !same) {
      // Another study (or an edited one) planned this case before: its output is stale.
      fs::remove(pc.output_file, ec);
      fs::remove(pc.log_file, ec);
    }
    if (!same) writeFileAtomically(pc.scenario_file, text);
    for (const StudyValue& v : pc.spec.values) {
      if (value_columns.insert(v.key).second) plan.value_columns.push_back(v.key);
      if (!v.factor.empty() && factor_columns.insert(v.key).second)
        plan.factor_columns.push_back(v.key);
    }
    std::string line;
    for (const std::string& arg : caseCommand(pc, executable))
      line += (line.empty() ? "" : " ") + shellWord(arg);
    jobs.add(line);
    plan.cases.push_back(std::move(pc));
  }
  checkStop();
  jobs.finish();
  cleanup.armed = false;
  return plan;
}

}  // namespace aiauv
