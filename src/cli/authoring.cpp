#include "cli/authoring.hpp"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "aiauv/actuation/thruster_map.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/io/state_loader.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::cli {
namespace {

// Top-level keys that only one kind of file has (docs/cli.md, `validate`), from the loaders'
// own key lists: a key of two kinds (`name`, in scenarios and robots alike) decides nothing.
struct KindKeys {
  InputKind kind;
  std::vector<std::string> keys;
};
const std::vector<KindKeys>& kindKeys() {
  static const std::vector<KindKeys> keys = [] {
    const std::vector<KindKeys> all = {{InputKind::kScenario, scenarioFileKeys()},
                                       {InputKind::kRobot, robotFileKeys()},
                                       {InputKind::kState, stateFileKeys()}};
    std::vector<KindKeys> own;
    for (const KindKeys& k : all) {
      KindKeys mine{k.kind, {}};
      for (const std::string& key : k.keys) {
        const auto holds = [&](const KindKeys& o) {
          return std::find(o.keys.begin(), o.keys.end(), key) != o.keys.end();
        };
        if (std::count_if(all.begin(), all.end(), holds) == 1) mine.keys.push_back(key);
      }
      own.push_back(std::move(mine));
    }
    return own;
  }();
  return keys;
}

std::string joined(const std::vector<std::string>& items, const char* separator = ", ") {
  std::string out;
  for (const std::string& s : items)
    out += (out.empty() ? "" : separator) + s;
  return out;
}

const char* const kAxisNames[6] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

/// "roll" for a unit axis, else "0.71 sway + 0.71 yaw" (signs relative to the largest entry).
std::string describeDirection(const Eigen::Matrix<double, 6, 1>& u) {
  Eigen::Index largest = 0;
  u.cwiseAbs().maxCoeff(&largest);
  const Eigen::Matrix<double, 6, 1> v = u[largest] < 0.0 ? Eigen::Matrix<double, 6, 1>(-u) : u;
  std::string out;
  for (int i = 0; i < 6; ++i) {
    if (std::abs(v[i]) < 0.005) continue;
    char buf[48];
    std::snprintf(buf, sizeof buf, "%s%.2f %s",
                  out.empty() ? (v[i] < 0 ? "-" : "") : (v[i] < 0 ? " - " : " + "), std::abs(v[i]),
                  kAxisNames[i]);
    out += buf;
  }
  return out;
}

}  // namespace

const char* toString(InputKind kind) {
  switch (kind) {
    case InputKind::kScenario:
      return "scenario";
    case InputKind::kRobot:
      return "robot";
    case InputKind::kState:
      return "state";
  }
  return "?";
}

InputKind inputKind(const std::string& path) {
  const io::YamlNode root = io::rethrowYamlErrors(path, [&] { return io::loadFile(path); });
  if (!root.isMap())
    root.fail("expected a map of a scenario, a robot or a state file, got " + root.describe());
  std::vector<std::string> keys;
  for (const io::YamlEntry& e : root.entries())
    keys.push_back(e.key);
  std::vector<std::pair<InputKind, std::vector<std::string>>> found;
  for (const KindKeys& k : kindKeys()) {
    std::vector<std::string> mine;
    for (const std::string& key : keys)
      if (std::find(k.keys.begin(), k.keys.end(), key) != k.keys.end()) mine.push_back(key);
    if (!mine.empty()) found.emplace_back(k.kind, mine);
  }
  if (found.size() == 1) return found.front().first;
  if (found.empty()) {
    std::string kinds;
    for (const KindKeys& k : kindKeys())
      kinds += std::string(kinds.empty() ? "" : "; ") + "a " + toString(k.kind) + " has " +
               joined(std::vector<std::string>(
                   k.keys.begin(), k.keys.begin() + std::min<std::size_t>(k.keys.size(), 3))) +
               ", ...";
    throw InputError(path, "", 0,
                     "cannot tell what this file is: none of its top-level keys (" +
                         (keys.empty() ? std::string("none") : joined(keys)) +
                         ") belongs to a scenario, a robot or a state file (" + kinds + ")");
  }
  std::vector<std::string> parts;
  for (const auto& [kind, mine] : found)
    parts.push_back(std::string("a ") + toString(kind) + " (" + joined(mine) + ")");
  throw InputError(path, "", 0,
                   "the top-level keys are those of " + joined(parts, " and of ") +
                       ": one file is one scenario, robot or state (docs/cli.md, validate)");
}

InputPeek peekInput(const std::string& path) {
  InputPeek peek;
  try {
    const io::YamlNode root = io::rethrowYamlErrors(path, [&] { return io::loadFile(path); });
    if (!root.isMap()) return peek;
    for (const io::YamlEntry& e : root.entries())
      peek.keys.push_back(e.key);
    std::vector<InputKind> kinds;
    for (const KindKeys& k : kindKeys())
      if (std::any_of(peek.keys.begin(), peek.keys.end(), [&](const std::string& key) {
            return std::find(k.keys.begin(), k.keys.end(), key) != k.keys.end();
          }))
        kinds.push_back(k.kind);
    if (kinds.size() == 1) peek.kind = kinds.front();
  } catch (const InputError&) {
    // Missing, unreadable or not YAML: the command's loader says so at the right place.
  }
  return peek;
}

void expectKind(const std::string& path, InputKind expected, const std::string& usage) {
  const InputPeek peek = peekInput(path);
  if (peek.kind && *peek.kind != expected)
    throw InputError(path, "", 0, std::string("a ") + toString(*peek.kind) + " file: " + usage);
}

ResolvedInput resolveInput(const std::string& given, const std::string& what) {
  const ConfigSearch found = searchConfigPath(given, "");
  if (found.path.empty())
    throw InputError(
        given, "", 0,
        what + " file not found (searched: " +
            (found.searched.empty() ? std::string("nothing") : joined(found.searched)) + ")");
  // The first step of the search is the path itself, relative to the working directory.
  if (found.path == found.searched.front()) return {given, kAsGiven, false};
  return {found.path, found.origin, found.fallback};
}

std::vector<std::string> unactuatedDirections(const RobotModel& model, const Configuration& config,
                                              int& rank) {
  DynamicsWorkspace ws(model);
  updateKinematics(model, ws, config);
  computeActuationMatrix(model, ws);
  rank = thrusterMatrixRank(model, ws);
  if (rank >= 6) return {};
  // The left singular vectors of the zero singular values (with thrusterMatrixRank's relative
  // tolerance) span the wrenches T cannot produce; fewer than 6 thrusters leave 6 - k more.
  const int k = model.numThrusters();
  MatX T = MatX::Zero(6, std::max(k, 6));
  T.leftCols(k) = ws.actuation_matrix.topLeftCorner(6, k);
  const Eigen::JacobiSVD<MatX> svd(T, Eigen::ComputeFullU);
  const MatX null = svd.matrixU().rightCols(6 - rank);
  // Name the axes that lie in the null space (the common case: a straight Eelume cannot roll),
  // then describe what of it is left, orthogonal to those axes.
  std::vector<std::string> out;
  MatX rest = null;
  for (int i = 0; i < 6; ++i)
    if (null.row(i).norm() > 0.999) {
      out.push_back(kAxisNames[i]);
      rest.row(i).setZero();
    }
  const auto left = static_cast<Eigen::Index>(6 - rank) - static_cast<Eigen::Index>(out.size());
  if (left > 0) {
    const Eigen::JacobiSVD<MatX> basis(rest, Eigen::ComputeThinU);
    for (Eigen::Index c = 0; c < left; ++c)
      out.push_back(describeDirection(basis.matrixU().col(c)));
  }
  return out;
}

std::string directionList(const std::vector<std::string>& directions) {
  std::string list;
  for (std::size_t i = 0; i < directions.size(); ++i)
    list += (i == 0 ? "" : i + 1 == directions.size() ? " and " : ", ") + directions[i];
  return list;
}

std::string thrusterRankWarning(const RobotModel& model, const Configuration& config,
                                const std::string& where, const std::string& pose) {
  if (model.numThrusters() == 0) return "";
  int rank = 0;
  const std::vector<std::string> directions = unactuatedDirections(model, config, rank);
  if (rank >= 6) return "";
  return where + ": the thruster block T has rank " + std::to_string(rank) + " of 6 at " + pose +
         ": " + directionList(directions) +
         " cannot be actuated there (the allocation applies the rest of each command)";
}

bool usesThrusters(const Scenario& scenario) {
  if (scenario.controller == ControllerType::kDynamic)
    return !scenario.dynamic_control.ideal_actuation;
  if (scenario.controller == ControllerType::kOpenLoop) return !scenario.open_loop.thrust_n.empty();
  return false;
}

std::string robotOrigin(const Scenario& scenario) {
  return scenario.robot_source == "inline" ? scenario.source_file + ": robot"
                                           : scenario.robot_source;
}

}  // namespace aiauv::cli
