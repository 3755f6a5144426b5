#include "aiauv/replay/replay_scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>

#include "aiauv/dynamics/kinematics.hpp"
#include "aiauv/dynamics/workspace.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/math/rotation.hpp"
#include "aiauv/model/robot_model.hpp"

namespace aiauv {
namespace {

using A = OutputAttribute;
using D = OutputDataset;

std::string stringAttribute(const Hdf5Reader& f, OutputAttribute id) {
  return outputStringAttribute(f, "/", id);
}

double doubleAttribute(const Hdf5Reader& f, OutputAttribute id) {
  return outputNumberAttribute(f, "/", id, 0.0);
}

/// A series of the layout that must hold n samples of the shape the layout gives for `sizes`.
Hdf5Array readSeries(const Hdf5Reader& f, OutputDataset id, std::size_t n,
                     const OutputSizes& sizes) {
  const std::string path = outputPath(id);
  Hdf5Array a = f.readDoubles(path);
  std::vector<std::int64_t> want{static_cast<std::int64_t>(n)};
  for (const int e : outputShape(id, sizes))
    want.push_back(e);
  if (a.shape != want) {
    std::string got, expected;
    for (std::int64_t d : a.shape) got += (got.empty() ? "" : " x ") + std::to_string(d);
    for (std::int64_t d : want) expected += (expected.empty() ? "" : " x ") + std::to_string(d);
    throw ReplayInputError(f.path() + ": " + path + " has shape " + got + ", expected " +
                           expected + " (docs/output.md)");
  }
  return a;
}

/// The plant's robot description: the robot file kept as provenance, else an inline robot of
/// the stored scenario. Empty when neither is there or it does not parse (the note says why).
std::optional<RobotDescription> storedRobot(const Hdf5Reader& f, std::vector<std::string>& notes) {
  try {
    if (hasOutput(f, D::kRobotFile)) {
      const std::vector<std::string> text = readOutputStrings(f, D::kRobotFile);
      if (!text.empty())
        return parseRobotDescription(text.front(), f.path() + ":" + outputPath(D::kRobotFile));
    }
    const std::string scenario = stringAttribute(f, A::kScenario);
    if (!scenario.empty()) {
      const YAML::Node root = YAML::Load(scenario);
      if (root.IsMap() && root["robot"] && root["robot"].IsMap()) {
        YAML::Emitter out;
        out << root["robot"];
        return parseRobotDescription(out.c_str(),
                                     f.path() + ":" + outputAttributeName(A::kScenario) + ".robot");
      }
    }
    notes.push_back("the file holds no robot description: links are drawn as markers");
  } catch (const std::exception& e) {
    notes.push_back(std::string("the stored robot description could not be read (") + e.what() +
                    "): links are drawn as markers");
  }
  return std::nullopt;
}

ReplayShape shapeOf(const LinkDescription& link) {
  return link.hydrodynamic_model == HydrodynamicModel::kHull ? ReplayShape::kBox
                                                            : ReplayShape::kCylinder;
}

const char* actuatorType(ActuatorType t) {
  switch (t) {
    case ActuatorType::kRotor: return "rotor";
    case ActuatorType::kTorque: return "torque";
    case ActuatorType::kThruster: break;
  }
  return "thruster";
}

void fillRobot(ReplayRun& run, const RobotDescription& d, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const auto it = std::find_if(d.links.begin(), d.links.end(),
                                 [&](const LinkDescription& l) { return l.name == name; });
    ReplayLink link;
    link.name = name;
    link.shape = shapeOf(*it);
    link.length_m = it->length_m;
    link.radius_m = it->radius_m;
    link.in_fluid = it->hydrodynamic_model != HydrodynamicModel::kNone;
    if (it->hull) link.centre_m = it->hull->origin_m;
    run.links.push_back(link);
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto it = std::find_if(d.links.begin(), d.links.end(),
                                 [&](const LinkDescription& l) { return l.name == names[i]; });
    const auto parent = std::find(names.begin(), names.end(), it->parent);
    run.links[i].parent = parent == names.end() ? -1 : static_cast<int>(parent - names.begin());
  }
  run.liquid = d.fluid.density_kg_m3 > 100.0;
  std::string base = d.base_link;  // empty: the root of the tree
  for (const LinkDescription& l : d.links)
    if (base.empty() && l.parent.empty()) base = l.name;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == base) run.base_link = static_cast<int>(i);
}

void markerLinks(ReplayRun& run, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    ReplayLink link;
    link.name = name;
    link.shape = ReplayShape::kSphere;
    link.radius_m = 0.05;
    run.links.push_back(link);
  }
}

/// Poses of every link at the kept samples by forward kinematics of the recorded configuration.
void posesFromKinematics(ReplayRun& run, const Hdf5Reader& f, const RobotModel& model,
                         const std::vector<std::size_t>& keep, std::size_t n) {
  const int joints = model.numJoints();
  OutputSizes sizes;
  sizes.joints = joints;
  const Hdf5Array p = readSeries(f, D::kBasePosition, n, sizes);
  const Hdf5Array q = readSeries(f, D::kBaseQuaternion, n, sizes);
  const Hdf5Array a = readSeries(f, D::kJointAngle, n, sizes);
  DynamicsWorkspace ws(model);
  Configuration c = Configuration::zero(model);
  for (std::size_t k : keep) {
    c.p_world_base_m = Vec3(p.data[3 * k], p.data[3 * k + 1], p.data[3 * k + 2]);
    c.q_world_base = Quat(q.data[4 * k], q.data[4 * k + 1], q.data[4 * k + 2], q.data[4 * k + 3]);
    c.q_world_base.normalize();
    for (int j = 0; j < joints; ++j) c.joint_angles_rad[j] = a.data[k * joints + j];
    updateKinematics(model, ws, c);
    for (int i = 0; i < model.numLinks(); ++i) {
      const Transform& t = ws.T_world_link[i];
      const Quat r(t.R);
      run.link_position.insert(run.link_position.end(), {t.p.x(), t.p.y(), t.p.z()});
      run.link_quaternion.insert(run.link_quaternion.end(), {r.w(), r.x(), r.y(), r.z()});
    }
  }
}

void readTasks(ReplayRun& run, const Hdf5Reader& f, const std::vector<std::size_t>& keep,
               std::size_t n) {
  if (!f.isGroup(outputPath(OutputGroup::kTasks))) return;
  std::vector<std::pair<std::int64_t, ReplayTask>> tasks;
  for (const std::string& name : f.groupMembers(outputPath(OutputGroup::kTasks))) {
    const std::string g = outputPath(OutputGroup::kTask, name);
    if (!f.isGroup(g) || !hasOutput(f, D::kTaskValue, name)) continue;
    ReplayTask task;
    task.name = name;
    const std::vector<std::int64_t> shape = f.shape(outputPath(D::kTaskValue, name));
    if (shape.size() != 2 || shape[0] != static_cast<std::int64_t>(n)) continue;
    const int m = static_cast<int>(shape[1]);
    auto strings = [&](OutputAttribute id) {
      const char* attr = outputAttributeName(id);
      return f.hasAttribute(g, attr) && f.attributeKind(g, attr) == Hdf5ValueKind::kString
                 ? f.readStringsAttribute(g, attr)
                 : std::vector<std::string>{};
    };
    const char* type = outputAttributeName(A::kTaskType);
    task.type = f.hasAttribute(g, type) ? f.readStringAttribute(g, type) : "";
    task.components = strings(A::kTaskComponentNames);
    task.units = strings(A::kTaskUnits);
    if (static_cast<int>(task.components.size()) != m) {
      task.components.clear();
      for (int c = 0; c < m; ++c) task.components.push_back("c" + std::to_string(c));
    }
    if (static_cast<int>(task.units.size()) != m) task.units.assign(m, "");
    if (const char* link_name = outputAttributeName(A::kTaskLink); f.hasAttribute(g, link_name)) {
      const std::string link = f.readStringAttribute(g, link_name);
      for (int i = 0; i < run.numLinks(); ++i)
        if (run.links[i].name == link) task.link = i;
    }
    auto take = [&](OutputDataset id, std::vector<double>& out) {
      const std::string path = outputPath(id, name);
      if (!f.isDataset(path) || f.shape(path) != shape) {
        out.assign(keep.size() * m, std::nan(""));
        return;
      }
      const Hdf5Array a = f.readDoubles(path);
      for (std::size_t k : keep)
        out.insert(out.end(), a.data.begin() + k * m, a.data.begin() + (k + 1) * m);
    };
    take(D::kTaskValue, task.value);
    take(D::kTaskSetpoint, task.setpoint);
    take(D::kTaskReference, task.reference);
    take(D::kTaskError, task.error);
    const char* index = outputAttributeName(A::kTaskStackIndex);
    const std::int64_t order = f.hasAttribute(g, index) ? f.readIntAttribute(g, index) : 1000;
    tasks.emplace_back(order, std::move(task));
  }
  std::stable_sort(tasks.begin(), tasks.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& t : tasks) run.tasks.push_back(std::move(t.second));
}

}  // namespace

Vec3 ReplayRun::linkPosition(std::size_t frame, int link) const {
  const std::size_t i = (frame * links.size() + static_cast<std::size_t>(link)) * 3;
  return {link_position[i], link_position[i + 1], link_position[i + 2]};
}

Quat ReplayRun::linkQuaternion(std::size_t frame, int link) const {
  const std::size_t i = (frame * links.size() + static_cast<std::size_t>(link)) * 4;
  return {link_quaternion[i], link_quaternion[i + 1], link_quaternion[i + 2],
          link_quaternion[i + 3]};
}

std::vector<std::size_t> replayFrameIndices(std::size_t n, double rate_hz,
                                            const ReplayOptions& options, std::size_t* stride) {
  std::size_t k = 1;
  if (options.max_rate_hz > 0.0 && rate_hz > options.max_rate_hz * (1.0 + 1e-9))
    k = static_cast<std::size_t>(std::ceil(rate_hz / options.max_rate_hz - 1e-9));
  if (options.max_frames > 1 && n > options.max_frames)
    k = std::max(k, (n - 1 + options.max_frames - 2) / (options.max_frames - 1));
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < n; i += k) keep.push_back(i);
  if (n > 0 && keep.back() != n - 1) keep.push_back(n - 1);
  if (stride) *stride = k;
  return keep;
}

ReplayRun loadReplayRun(const std::string& path, const ReplayOptions& options) {
  const Hdf5Reader f(path);
  const std::string time_path = outputPath(D::kTime);
  if (!f.isDataset(time_path) || !f.hasAttribute("/", outputAttributeName(A::kStatus)))
    throw ReplayInputError(path + ": not a run file of aiauv-sim (no " + time_path +
                           " or no root status attribute; docs/output.md)");
  ReplayRun run;
  run.file = path;
  run.status = stringAttribute(f, A::kStatus);
  run.status_message = stringAttribute(f, A::kStatusMessage);
  run.name = stringAttribute(f, A::kRunName);
  if (run.name.empty()) run.name = stringAttribute(f, A::kScenarioName);
  if (run.name.empty()) run.name = std::filesystem::path(path).stem().string();
  run.robot = stringAttribute(f, A::kRobotName);
  run.controller = stringAttribute(f, A::kController);
  run.duration_s = doubleAttribute(f, A::kDuration);
  run.output_rate_hz = doubleAttribute(f, A::kOutputRate);
  if (const std::string sig = stringAttribute(f, A::kInterruptSignal); !sig.empty())
    run.status_message += (run.status_message.empty() ? "" : " ") + ("(" + sig + ")");

  const Hdf5Array time = f.readDoubles(time_path);
  if (time.rank() != 1) throw ReplayInputError(path + ": " + time_path + " is not a vector");
  const std::size_t n = time.data.size();
  if (n == 0)
    throw ReplayInputError(path + ": the run recorded no samples (status " + run.status +
                           (run.status_message.empty() ? "" : ": " + run.status_message) + ")");
  for (double t : time.data)
    if (!std::isfinite(t))
      throw ReplayInputError(path + ": " + time_path + " holds a non-finite value");
  run.recorded_samples = n;
  run.end_time_s = time.data.back();
  if (run.output_rate_hz <= 0.0 && n > 1 && run.end_time_s > time.data.front())
    run.output_rate_hz = static_cast<double>(n - 1) / (run.end_time_s - time.data.front());
  const std::vector<std::size_t> keep = replayFrameIndices(n, run.output_rate_hz, options,
                                                           &run.stride);
  for (std::size_t k : keep) run.time.push_back(time.data[k]);
  if (run.stride > 1)
    run.notes.push_back("decimated for the replay: every " + std::to_string(run.stride) +
                        "th of " + std::to_string(n) + " samples and the last (" +
                        std::to_string(keep.size()) + " frames)");

  std::vector<std::string> names;
  if (hasOutput(f, D::kLinkNames)) names = readOutputStrings(f, D::kLinkNames);
  const bool has_links = hasOutput(f, D::kLinkPosition);
  if (names.empty() && has_links) {
    const std::vector<std::int64_t> s = f.shape(outputPath(D::kLinkPosition));
    for (std::int64_t i = 0; s.size() == 3 && i < s[1]; ++i)
      names.push_back("link" + std::to_string(i));
  }
  std::optional<RobotDescription> robot = storedRobot(f, run.notes);
  if (robot) {  // the description must be the recorded robot's: same links by name
    bool same = robot->links.size() == names.size();
    for (const std::string& name : names)
      same = same && std::any_of(robot->links.begin(), robot->links.end(),
                                 [&](const LinkDescription& l) { return l.name == name; });
    if (!same) {
      run.notes.push_back("the stored robot description does not match " +
                          outputPath(D::kLinkNames) + ": links are drawn as markers");
      robot.reset();
    }
  }
  if (names.empty() && robot)
    for (const LinkDescription& l : robot->links) names.push_back(l.name);
  if (names.empty())
    throw ReplayInputError(path + ": no link names and no robot description: nothing to draw");
  if (robot)
    fillRobot(run, *robot, names);
  else
    markerLinks(run, names);
  const auto links = static_cast<std::int64_t>(names.size());
  OutputSizes sizes;
  sizes.links = static_cast<int>(links);
  const std::string links_group = outputPath(OutputGroup::kLinks) + "/*";

  if (has_links) {
    const Hdf5Array p = readSeries(f, D::kLinkPosition, n, sizes);
    const bool has_quaternion = hasOutput(f, D::kLinkQuaternion);
    const Hdf5Array q = has_quaternion ? readSeries(f, D::kLinkQuaternion, n, sizes)
                                       : readSeries(f, D::kLinkEuler, n, sizes);
    run.link_position.reserve(keep.size() * links * 3);
    run.link_quaternion.reserve(keep.size() * links * 4);
    for (std::size_t k : keep) {
      run.link_position.insert(run.link_position.end(), p.data.begin() + k * links * 3,
                               p.data.begin() + (k + 1) * links * 3);
      for (std::int64_t i = 0; i < links; ++i) {
        Quat r;
        if (has_quaternion) {
          const double* v = &q.data[(k * links + i) * 4];
          r = Quat(v[0], v[1], v[2], v[3]);
        } else {
          const double* e = &q.data[(k * links + i) * 3];
          r = Quat(Eigen::AngleAxisd(e[2], Vec3::UnitZ()) * Eigen::AngleAxisd(e[1], Vec3::UnitY()) *
                   Eigen::AngleAxisd(e[0], Vec3::UnitX()));
        }
        run.link_quaternion.insert(run.link_quaternion.end(), {r.w(), r.x(), r.y(), r.z()});
      }
    }
  } else if (robot) {
    try {
      const RobotModel model(*robot);
      posesFromKinematics(run, f, model, keep, n);
      run.notes.push_back("the file has no " + links_group + ": link poses computed from " +
                          outputPath(OutputGroup::kBase) + "/* and " + outputPath(D::kJointAngle) +
                          " with the stored robot description");
    } catch (const ModelError& e) {
      throw ReplayInputError(
          path + ": no " + links_group +
          " and the stored robot description does not build a model: " + e.what());
    }
  } else {
    throw ReplayInputError(path + ": no " + outputPath(D::kLinkPosition) +
                           " and no robot description to compute the link poses from");
  }
  for (double v : run.link_position)
    if (!std::isfinite(v))
      throw ReplayInputError(path + ": " + outputPath(D::kLinkPosition) +
                             " holds a non-finite value");

  if (robot) {
    for (const ThrusterDescription& t : robot->thrusters) {
      ReplayActuator a;
      a.name = t.name;
      a.type = actuatorType(t.type);
      const auto it = std::find(names.begin(), names.end(), t.link);
      a.link = it == names.end() ? -1 : static_cast<int>(it - names.begin());
      a.position_m = t.position_m;
      a.direction = t.direction.norm() > 0 ? t.direction.normalized() : Vec3::UnitX();
      a.limit = t.type == ActuatorType::kTorque ? t.max_torque_nm.value_or(0.0) : t.max_thrust_n;
      if (a.link >= 0) run.actuators.push_back(a);
    }
  }
  const auto k = static_cast<std::int64_t>(run.actuators.size());
  run.thrust.assign(keep.size() * k, 0.0);
  run.saturated.assign(keep.size() * k, 0);
  if (k > 0 && hasOutput(f, D::kThrust) &&
      f.shape(outputPath(D::kThrust)) ==
          std::vector<std::int64_t>{static_cast<std::int64_t>(n), k}) {
    const Hdf5Array u = readOutput(f, D::kThrust);
    for (std::size_t j = 0; j < keep.size(); ++j)
      std::copy(u.data.begin() + keep[j] * k, u.data.begin() + (keep[j] + 1) * k,
                run.thrust.begin() + j * k);
    if (hasOutput(f, D::kSaturated)) {
      const Hdf5Array s = readOutput(f, D::kSaturated);
      if (s.rank() == 2 && s.shape[0] == static_cast<std::int64_t>(n) && s.shape[1] >= k)
        for (std::size_t j = 0; j < keep.size(); ++j)
          for (std::int64_t c = 0; c < k; ++c)
            run.saturated[j * k + c] = s.data[keep[j] * s.shape[1] + c] != 0.0 ? 1 : 0;
    }
  }
  readTasks(run, f, keep, n);
  return run;
}

}  // namespace aiauv
