#include "aiauv/analysis/run_metrics.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "aiauv/math/rotation.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv {
namespace {

/// A dataset as N x m (a vector is N x 1), cut to the first `rows` samples.
struct Matrix {
  std::int64_t rows = 0, cols = 0;
  std::vector<double> data;
  double operator()(std::int64_t r, std::int64_t c) const {
    return data[static_cast<std::size_t>(r * cols + c)];
  }
};

Matrix readMatrix(const Hdf5Reader& file, const std::string& path, std::int64_t rows) {
  Hdf5Array a = file.readDoubles(path);
  Matrix m;
  if (a.rank() == 0 || a.shape[0] == 0) return m;
  m.cols = a.size() / a.shape[0];
  m.rows = std::min(a.shape[0], rows);
  a.data.resize(static_cast<std::size_t>(m.rows * m.cols));
  m.data = std::move(a.data);
  return m;
}

std::string stem(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

using A = OutputAttribute;
using D = OutputDataset;

std::string stringAttribute(const Hdf5Reader& file, OutputAttribute id) {
  return outputStringAttribute(file, "/", id);
}

double doubleAttribute(const Hdf5Reader& file, OutputAttribute id) {
  return outputNumberAttribute(file, "/", id, kNoValue);
}

/// Stored provenance YAML, through the limits of every YAML read (an alias bomb in a run file
/// is refused, naming the file and the object, instead of hanging `summary`).
YAML::Node provenanceYaml(const Hdf5Reader& file, const std::string& text,
                          const std::string& object) {
  try {
    const std::vector<YAML::Node> docs = io::loadAllBounded(text, object);
    return docs.empty() ? YAML::Node() : docs.front();
  } catch (const InputError& e) {
    throw Hdf5Error(file.path() + ": " + e.what());
  }
}

enum class Kind { kPosition, kOrientation, kJoint, kUnknown };

/// A task of the file: its name and the kind of each column of its datasets.
struct TaskColumns {
  std::string name;
  std::vector<Kind> kinds;  ///< one per column; empty when unknown (all columns one group)
};

/// The kind of a column from the task's type and the column's unit (the attributes of
/// /tasks/<name>): positions are in m; angles in rad are joint angles for a joint task.
Kind kindOfUnit(const std::string& type, const std::string& unit) {
  if (unit == "m") return Kind::kPosition;
  if (unit == "rad") return type == "joint_configuration" ? Kind::kJoint : Kind::kOrientation;
  return Kind::kUnknown;
}

/// Files written before the task attributes: the kind from the task's type and component index.
Kind legacyKind(const std::string& type, int component) {
  if (type == "link_pose") return component < 3 ? Kind::kPosition : Kind::kOrientation;
  if (type == "link_position") return Kind::kPosition;
  if (type == "link_orientation") return Kind::kOrientation;
  if (type == "joint_configuration") return Kind::kJoint;
  return Kind::kUnknown;
}

bool isStringAttribute(const Hdf5Reader& file, const std::string& object, const std::string& name) {
  return file.hasAttribute(object, name) &&
         file.attributeKind(object, name) == Hdf5ValueKind::kString;
}

/// Tasks that describe themselves (docs/output.md): type and units on each /tasks/<name>, in
/// the order of stack_index. Nothing when any task lacks them (a file from before them).
std::vector<TaskColumns> describedTasks(const Hdf5Reader& file,
                                        const std::vector<std::string>& members) {
  std::vector<std::pair<std::int64_t, TaskColumns>> tasks;
  for (const std::string& m : members) {
    const std::string base = outputPath(OutputGroup::kTask, m);
    const char* type_name = outputAttributeName(A::kTaskType);
    const char* units_name = outputAttributeName(A::kTaskUnits);
    const char* index_name = outputAttributeName(A::kTaskStackIndex);
    if (!isStringAttribute(file, base, type_name) || !isStringAttribute(file, base, units_name))
      return {};
    TaskColumns t;
    t.name = m;
    const std::string type = file.readStringAttribute(base, type_name);
    for (const std::string& unit : file.readStringsAttribute(base, units_name))
      t.kinds.push_back(kindOfUnit(type, unit));
    std::int64_t index = std::numeric_limits<std::int64_t>::max();
    if (file.hasAttribute(base, index_name) &&
        file.attributeKind(base, index_name) == Hdf5ValueKind::kInteger)
      index = file.readIntAttribute(base, index_name);
    tasks.emplace_back(index, std::move(t));
  }
  // Members are sorted by name: a stable sort keeps that order among equal indices.
  std::stable_sort(tasks.begin(), tasks.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<TaskColumns> out;
  for (auto& it : tasks)
    out.push_back(std::move(it.second));
  return out;
}

// Files written before the task attributes record components as indices only; their kind
// (pose, orientation, ...) comes from the task's `type` in the kinematic-control YAML kept as
// provenance. Returns (name, type) in the file's task order (priority order), or nothing when
// there is no such YAML.
std::vector<std::pair<std::string, std::string>> provenanceTaskTypes(const Hdf5Reader& file) {
  std::vector<std::pair<std::string, std::string>> types;
  try {
    YAML::Node tasks;
    const std::string kc_file = outputPath(D::kKinematicControlFile);
    if (file.isDataset(kc_file)) {
      const std::vector<std::string> text = file.readStrings(kc_file);
      if (!text.empty()) tasks = provenanceYaml(file, text[0], kc_file)["tasks"];
    } else {
      const YAML::Node kc =
          provenanceYaml(file, stringAttribute(file, A::kScenario),
                         std::string("attribute '") + outputAttributeName(A::kScenario) +
                             "'")["kinematic_control"];
      if (kc.IsMap()) tasks = kc["tasks"];
    }
    if (!tasks.IsSequence()) return types;
    for (const YAML::Node& t : tasks)
      if (t.IsMap() && t["name"].IsScalar() && t["type"].IsScalar())
        types.emplace_back(t["name"].as<std::string>(), t["type"].as<std::string>());
  } catch (const YAML::Exception&) {
    types.clear();  // provenance is optional: fall back to one group per task
  }
  return types;
}

/// The kinds of a legacy task's columns from its type and /tasks/<name>/components.
std::vector<Kind> legacyKinds(const Hdf5Reader& file, const std::string& task,
                              const std::string& type) {
  if (!hasOutput(file, D::kTaskError, task)) return {};
  const std::vector<std::int64_t> shape = file.shape(outputPath(D::kTaskError, task));
  const std::int64_t m = shape.size() == 2 ? shape[1] : 1;
  std::vector<int> components;
  if (hasOutput(file, D::kTaskComponentIndices, task))
    for (double c : readOutput(file, D::kTaskComponentIndices, task).data) {
      // Component indices of a 6-D pose or a joint list; anything else is a corrupt file
      // (a value like 1e308 must not reach the int conversion: found by fuzz_hdf5).
      if (!(c >= 0.0 && c < 1e6)) {
        components.clear();
        break;
      }
      components.push_back(static_cast<int>(c));
    }
  if (static_cast<std::int64_t>(components.size()) != m) {
    components.clear();
    for (int c = 0; c < m; ++c)
      components.push_back(c);
  }
  std::vector<Kind> kinds;
  for (int c : components)
    kinds.push_back(legacyKind(type, c));
  return kinds;
}

/// The tasks under /tasks with the kinds of their columns: from the tasks' attributes, or for
/// older files those of the provenance YAML in its order, then any others sorted.
std::vector<TaskColumns> orderedTasks(const Hdf5Reader& file) {
  const std::vector<std::string> members = file.groupMembers(outputPath(OutputGroup::kTasks));
  std::vector<TaskColumns> tasks = describedTasks(file, members);
  if (!tasks.empty() || members.empty()) return tasks;
  const auto types = provenanceTaskTypes(file);
  for (const auto& [name, type] : types)
    if (std::find(members.begin(), members.end(), name) != members.end())
      tasks.push_back({name, legacyKinds(file, name, type)});
  for (const std::string& m : members)
    if (std::none_of(types.begin(), types.end(), [&](const auto& nt) { return nt.first == m; }))
      tasks.push_back({m, legacyKinds(file, m, "")});
  return tasks;
}

/// ||a_row - b_row|| over the group's columns, angles wrapped (set-point minus value).
double differenceNorm(const Matrix& a, std::int64_t ra, const Matrix& b, std::int64_t rb,
                      const std::vector<int>& cols, bool wrap) {
  double s = 0.0;
  for (int c : cols) {
    double d = a(ra, c) - b(rb, c);
    if (wrap) d = wrapToPi(d);
    s += d * d;
  }
  return std::sqrt(s);
}

double rowNorm(const Matrix& m, std::int64_t r, const std::vector<int>& cols) {
  double s = 0.0;
  for (int c : cols)
    s += m(r, c) * m(r, c);
  return std::sqrt(s);
}

/// Mean of y over the samples [first, last] with t >= t[last] - window (trapezoid).
double windowMean(const std::vector<double>& t, const std::vector<double>& y, std::size_t first,
                  std::size_t last, double window) {
  std::size_t a = last;
  while (a > first && t[a - 1] >= t[last] - window)
    --a;
  if (a == last) return y[last];
  double integral = 0.0;
  for (std::size_t k = a; k < last; ++k)
    integral += 0.5 * (y[k] + y[k + 1]) * (t[k + 1] - t[k]);
  return integral / (t[last] - t[a]);
}

void computeTaskGroups(const Hdf5Reader& file, const MetricsOptions& opt,
                       const std::vector<double>& t, RunMetrics& out) {
  if (!file.isGroup(outputPath(OutputGroup::kTasks))) return;
  const auto n = static_cast<std::int64_t>(t.size());
  for (const TaskColumns& task_columns : orderedTasks(file)) {
    const std::string& task = task_columns.name;
    if (!hasOutput(file, D::kTaskError, task) || !hasOutput(file, D::kTaskSetpoint, task) ||
        !hasOutput(file, D::kTaskValue, task))
      continue;
    const Matrix err = readMatrix(file, outputPath(D::kTaskError, task), n);
    const Matrix sp = readMatrix(file, outputPath(D::kTaskSetpoint, task), n);
    const Matrix val = readMatrix(file, outputPath(D::kTaskValue, task), n);
    const std::int64_t rows = std::min({err.rows, sp.rows, val.rows});
    const std::int64_t m = err.cols;
    if (rows == 0 || sp.cols != m || val.cols != m) continue;
    const bool known = static_cast<std::int64_t>(task_columns.kinds.size()) == m;

    // Group the columns by kind, in the order the kinds first appear.
    std::vector<std::pair<Kind, std::vector<int>>> kinds;
    for (int c = 0; c < m; ++c) {
      const Kind k = known ? task_columns.kinds[static_cast<std::size_t>(c)] : Kind::kUnknown;
      auto it =
          std::find_if(kinds.begin(), kinds.end(), [k](const auto& p) { return p.first == k; });
      if (it == kinds.end())
        kinds.push_back({k, {c}});
      else
        it->second.push_back(c);
    }
    std::vector<double> sp_rows(sp.data.begin(), sp.data.begin() + rows * m);
    std::vector<std::int64_t> starts = constantSegments(sp_rows, m);
    const std::vector<double> tt(t.begin(), t.begin() + rows);

    for (const auto& [kind, cols] : kinds) {
      TaskGroupMetrics g;
      static const char* suffix[] = {"position", "orientation", "joints", "other"};
      static const char* unit[] = {"m", "rad", "rad", "m, rad"};
      const int ki = static_cast<int>(kind);
      g.name = kinds.size() == 1 ? task : task + "." + suffix[ki];
      g.unit = unit[ki];
      g.columns = cols;
      const bool wrap = kind == Kind::kOrientation;
      const double floor = kind == Kind::kOrientation || kind == Kind::kJoint ? opt.settle_floor_rad
                                                                              : opt.settle_floor_m;
      std::vector<double> e_norm(static_cast<std::size_t>(rows)), sp_norm(e_norm.size());
      for (std::int64_t r = 0; r < rows; ++r) {
        e_norm[static_cast<std::size_t>(r)] = rowNorm(err, r, cols);
        sp_norm[static_cast<std::size_t>(r)] = differenceNorm(sp, r, val, r, cols, wrap);
      }
      g.iae = trapezoid(tt, e_norm);
      g.peak_error = *std::max_element(e_norm.begin(), e_norm.end());
      g.final_error = e_norm.back();
      bool all_settled = true;
      for (std::size_t j = 0; j < starts.size(); ++j) {
        const auto a = static_cast<std::size_t>(starts[j]);
        const bool has_next = j + 1 < starts.size();
        const std::size_t z =
            has_next ? static_cast<std::size_t>(starts[j + 1]) - 1 : tt.size() - 1;
        const std::size_t e = has_next ? z + 1 : z;  // the error is continuous at a step
        SegmentMetrics s;
        s.start_s = tt[a];
        s.end_s = tt[e];
        s.step = j == 0 ? sp_norm[a]
                        : differenceNorm(sp, static_cast<std::int64_t>(a), sp,
                                         static_cast<std::int64_t>(a) - 1, cols, wrap);
        s.band = std::max(opt.settle_band * s.step, floor);
        s.iae = trapezoid(std::vector<double>(tt.begin() + static_cast<std::ptrdiff_t>(a),
                                              tt.begin() + static_cast<std::ptrdiff_t>(e) + 1),
                          std::vector<double>(e_norm.begin() + static_cast<std::ptrdiff_t>(a),
                                              e_norm.begin() + static_cast<std::ptrdiff_t>(e) + 1));
        s.settling_s = settlingTime(tt, sp_norm, a, z, s.band);
        const double window =
            std::min(opt.steady_window_s, opt.steady_window_fraction * (s.end_s - s.start_s));
        s.steady_error = windowMean(tt, sp_norm, a, z, window);
        // A run that ends just after a set-point step (or a step just before the next) has a
        // segment too short to settle: listed, but left out of the run's maxima.
        s.short_segment = s.end_s - s.start_s < opt.min_segment_s;
        if (s.short_segment) {
          g.segments.push_back(s);
          continue;
        }
        all_settled = all_settled && !std::isnan(s.settling_s);
        g.max_steady_error = std::isnan(g.max_steady_error)
                                 ? s.steady_error
                                 : std::max(g.max_steady_error, s.steady_error);
        g.max_settling_s =
            std::isnan(g.max_settling_s) ? s.settling_s : std::max(g.max_settling_s, s.settling_s);
        g.segments.push_back(s);
      }
      if (!all_settled) g.max_settling_s = kNoValue;
      out.groups.push_back(std::move(g));
    }
  }
}

/// The run-level tracking columns from the groups: IAEs added up and final errors maximised
/// per unit (m, rad), the longest settling time over all groups.
void summariseGroups(RunMetrics& out) {
  const auto add = [](double& sum, double v) { sum = std::isnan(sum) ? v : sum + v; };
  const auto max = [](double& m, double v) { m = std::isnan(m) ? v : std::max(m, v); };
  bool settled = !out.groups.empty();
  for (const TaskGroupMetrics& g : out.groups) {
    if (g.unit == "m") {
      add(out.iae_m_s, g.iae);
      max(out.final_error_m, g.final_error);
    } else if (g.unit == "rad") {
      add(out.iae_rad_s, g.iae);
      max(out.final_error_rad, g.final_error);
    }
    if (std::isnan(g.max_settling_s))
      settled = false;
    else
      max(out.max_settling_s, g.max_settling_s);
  }
  if (!settled) out.max_settling_s = kNoValue;
}

double columnPeak(const Matrix& m, std::int64_t c) {
  double peak = 0.0;
  for (std::int64_t r = 0; r < m.rows; ++r)
    peak = std::max(peak, std::abs(m(r, c)));
  return peak;
}

/// Integral of sum_i u_i^2 over t (trapezoid).
double effort(const std::vector<double>& t, const Matrix& u) {
  std::vector<double> sq(static_cast<std::size_t>(u.rows), 0.0);
  for (std::int64_t r = 0; r < u.rows; ++r)
    for (std::int64_t c = 0; c < u.cols; ++c)
      sq[static_cast<std::size_t>(r)] += u(r, c) * u(r, c);
  return trapezoid(std::vector<double>(t.begin(), t.begin() + u.rows), sq);
}

void computeActuatorMetrics(const Hdf5Reader& file, const std::vector<double>& t, RunMetrics& out) {
  const auto n = static_cast<std::int64_t>(t.size());
  const double span = t.back() - t.front();
  const bool ideal = out.actuation == "ideal";
  std::int64_t k = 0;
  if (hasOutput(file, D::kThrust)) {
    const Matrix f = readMatrix(file, outputPath(D::kThrust), n);
    k = f.cols;
    if (!ideal && f.rows > 0 && k > 0) {
      std::vector<double> limits;
      if (hasOutput(file, D::kThrustLimits)) limits = readOutput(file, D::kThrustLimits).data;
      std::vector<std::string> names;
      if (hasOutput(file, D::kThrusterNames)) names = readOutputStrings(file, D::kThrusterNames);
      out.peak_thrust_n = -1.0;
      for (std::int64_t c = 0; c < k; ++c) {
        const double peak = columnPeak(f, c);
        const auto i = static_cast<std::size_t>(c);
        if (peak > out.peak_thrust_n) {
          out.peak_thrust_n = peak;
          out.thrust_limit_n = i < limits.size() ? limits[i] : kNoValue;
          out.peak_thruster = i < names.size() ? names[i] : std::to_string(c);
        }
        if (i < limits.size() && limits[i] > 0.0)
          out.peak_thrust_ratio = std::isnan(out.peak_thrust_ratio)
                                      ? peak / limits[i]
                                      : std::max(out.peak_thrust_ratio, peak / limits[i]);
      }
      out.thrust_effort = effort(t, f);
      out.thrust_tv = totalVariation(f.data, k);
      out.thrust_tv_rate = span > 0.0 ? out.thrust_tv / span : kNoValue;
    }
  }
  if (hasOutput(file, D::kJointTorque)) {
    const Matrix q = readMatrix(file, outputPath(D::kJointTorque), n);
    if (q.rows > 0 && q.cols > 0) {
      out.peak_joint_torque_nm = 0.0;
      for (std::int64_t c = 0; c < q.cols; ++c)
        out.peak_joint_torque_nm = std::max(out.peak_joint_torque_nm, columnPeak(q, c));
      out.joint_effort = effort(t, q);
      out.joint_tv = totalVariation(q.data, q.cols);
      out.joint_tv_rate = span > 0.0 ? out.joint_tv / span : kNoValue;
    }
  }
  if (hasOutput(file, D::kSaturated)) {
    const Matrix s = readMatrix(file, outputPath(D::kSaturated), n);
    const std::vector<double> ts(t.begin(), t.begin() + s.rows);
    if (s.rows > 0 && k <= s.cols) {
      if (!ideal && k > 0) {
        out.thrust_saturation_s = heldTime(ts, s.data, s.cols, 0, k);
        out.saturation_fraction = span > 0.0 ? out.thrust_saturation_s / span : kNoValue;
      }
      if (s.cols > k) out.joint_saturation_s = heldTime(ts, s.data, s.cols, k, s.cols);
    }
  }
  // sigma_min(T) per sample; the required thrust counts only where T is well conditioned.
  std::vector<double> conditioned;
  if (hasOutput(file, D::kAllocationSigmaMin)) {
    const Matrix sigma = readMatrix(file, outputPath(D::kAllocationSigmaMin), n);
    if (sigma.rows > 0 && sigma.cols == 1) {
      out.sigma_min_min = *std::min_element(sigma.data.begin(), sigma.data.end());
      for (double s : sigma.data)
        conditioned.push_back(s > kWellConditionedSigmaMin ? 1.0 : 0.0);
      out.well_conditioned_s =
          heldTime(std::vector<double>(t.begin(), t.begin() + sigma.rows), conditioned, 1, 0, 1);
    }
  }
  // With allocation the applied thrusts (limited, damped) are what counts: T+ is not asked.
  if (ideal && hasOutput(file, D::kThrustRequired)) {
    const Matrix f = readMatrix(file, outputPath(D::kThrustRequired), n);
    std::vector<double> limits;
    if (hasOutput(file, D::kThrustLimits)) limits = readOutput(file, D::kThrustLimits).data;
    const std::int64_t rows = std::min(f.rows, static_cast<std::int64_t>(conditioned.size()));
    std::vector<double> over(static_cast<std::size_t>(rows), 0.0);
    for (std::int64_t r = 0; r < rows; ++r) {
      if (conditioned[static_cast<std::size_t>(r)] == 0.0) continue;
      for (std::int64_t c = 0; c < f.cols; ++c) {
        const double v = std::abs(f(r, c));
        out.peak_thrust_required_n =
            std::isnan(out.peak_thrust_required_n) ? v : std::max(out.peak_thrust_required_n, v);
        const auto i = static_cast<std::size_t>(c);
        if (i < limits.size() && v > limits[i]) over[static_cast<std::size_t>(r)] = 1.0;
      }
    }
    if (!std::isnan(out.peak_thrust_required_n))
      out.infeasible_s = heldTime(std::vector<double>(t.begin(), t.begin() + rows), over, 1, 0, 1);
  }
  if (hasOutput(file, D::kTauError)) {
    const Matrix g = readMatrix(file, outputPath(D::kTauError), n);
    if (g.rows > 0) {
      std::vector<int> all(static_cast<std::size_t>(g.cols));
      for (std::size_t c = 0; c < all.size(); ++c)
        all[c] = static_cast<int>(c);
      std::vector<double> sq(static_cast<std::size_t>(g.rows));
      out.alloc_gap_max = -1.0;
      for (std::int64_t r = 0; r < g.rows; ++r) {
        const double norm = rowNorm(g, r, all);
        sq[static_cast<std::size_t>(r)] = norm * norm;
        if (norm > out.alloc_gap_max) {
          out.alloc_gap_max = norm;
          out.alloc_gap_time_s = t[static_cast<std::size_t>(r)];
        }
      }
      const std::vector<double> tg(t.begin(), t.begin() + g.rows);
      out.alloc_gap_rms = span > 0.0 ? std::sqrt(trapezoid(tg, sq) / span) : std::sqrt(sq[0]);
    }
  }
}

void computeGstaGains(const Hdf5Reader& file, std::int64_t n, RunMetrics& out) {
  if (!hasOutput(file, D::kGstaState)) return;
  const Matrix x = readMatrix(file, outputPath(D::kGstaState), n);
  const std::int64_t nv = x.cols / 2;  // [z (6+n); k1 (6+n)]
  if (x.rows == 0 || nv == 0) return;
  double mx = -std::numeric_limits<double>::infinity(), sum = 0.0;
  for (std::int64_t c = nv; c < 2 * nv; ++c) {
    mx = std::max(mx, x(x.rows - 1, c));
    sum += x(x.rows - 1, c);
  }
  out.k1_final_max = mx;
  out.k1_final_mean = sum / static_cast<double>(nv);
}

/// Metrics need strictly increasing, finite sample times; anything else is a corrupt file.
void checkSampleTimes(const Hdf5Reader& file, const std::vector<double>& t) {
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k]))
      throw Hdf5Error(file.path() + ": " + outputPath(D::kTime) + "[" + std::to_string(k) +
                      "] is not finite");
    if (k > 0 && !(t[k] > t[k - 1])) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s is not strictly increasing: [%zu] = %.17g after %.17g",
                    outputPath(D::kTime).c_str(), k, t[k], t[k - 1]);
      throw Hdf5Error(file.path() + ": " + buf + " (a corrupt run file)");
    }
  }
}

}  // namespace

double trapezoid(const std::vector<double>& t, const std::vector<double>& y) {
  double s = 0.0;
  for (std::size_t k = 0; k + 1 < std::min(t.size(), y.size()); ++k)
    s += 0.5 * (y[k] + y[k + 1]) * (t[k + 1] - t[k]);
  return s;
}

std::vector<std::int64_t> constantSegments(const std::vector<double>& rows, std::int64_t m) {
  std::vector<std::int64_t> starts;
  if (m <= 0) return starts;
  const auto n = static_cast<std::int64_t>(rows.size()) / m;
  for (std::int64_t r = 0; r < n; ++r) {
    const bool same =
        r > 0 && std::equal(rows.begin() + (r - 1) * m, rows.begin() + r * m, rows.begin() + r * m);
    if (!same) starts.push_back(r);
  }
  return starts;
}

double settlingTime(const std::vector<double>& t, const std::vector<double>& y, std::size_t first,
                    std::size_t last, double band) {
  const auto inside = [&](std::size_t k) { return y[k] <= band; };  // NaN is outside
  if (!inside(last)) return kNoValue;
  std::size_t i = last;
  while (i > first && inside(i - 1))
    --i;
  if (i == first) return 0.0;
  // y[i-1] > band >= y[i]: the crossing, linearly interpolated.
  const double crossing = t[i - 1] + (y[i - 1] - band) / (y[i - 1] - y[i]) * (t[i] - t[i - 1]);
  return crossing - t[first];
}

double totalVariation(const std::vector<double>& rows, std::int64_t m) {
  if (m <= 0) return 0.0;
  double tv = 0.0;
  const auto n = static_cast<std::int64_t>(rows.size()) / m;
  for (std::int64_t r = 0; r + 1 < n; ++r)
    for (std::int64_t c = 0; c < m; ++c)
      tv += std::abs(rows[static_cast<std::size_t>((r + 1) * m + c)] -
                     rows[static_cast<std::size_t>(r * m + c)]);
  return tv;
}

double heldTime(const std::vector<double>& t, const std::vector<double>& flags, std::int64_t m,
                std::int64_t begin, std::int64_t end) {
  double held = 0.0;
  const auto n = std::min(static_cast<std::int64_t>(t.size()),
                          m > 0 ? static_cast<std::int64_t>(flags.size()) / m : 0);
  for (std::int64_t r = 0; r + 1 < n; ++r) {
    bool any = false;
    for (std::int64_t c = begin; c < end; ++c)
      any = any || flags[static_cast<std::size_t>(r * m + c)] > 0.5;
    if (any) held += t[static_cast<std::size_t>(r + 1)] - t[static_cast<std::size_t>(r)];
  }
  return held;
}

RunMetrics computeRunMetrics(const Hdf5Reader& file, const MetricsOptions& options) {
  RunMetrics out;
  out.file = file.path();
  out.run = stem(file.path());
  if (!hasOutput(file, D::kTime))
    throw Hdf5Error(file.path() + ": not a run output (no " + outputPath(D::kTime) + " dataset)");
  out.status = stringAttribute(file, A::kStatus);
  if (out.status.empty()) out.status = "unknown";
  out.status_message = stringAttribute(file, A::kStatusMessage);
  out.controller = stringAttribute(file, A::kController);
  out.actuation = stringAttribute(file, A::kActuation);
  out.scenario = stringAttribute(file, A::kScenarioName);
  out.run_name = stringAttribute(file, A::kRunName);
  if (out.run_name.empty()) out.run_name = out.scenario;
  const std::string robot_source = stringAttribute(file, A::kRobotSource);
  // The robot's own name (a variant such as {file: ..., name: ...} renames it); older files
  // have only the source.
  const std::string robot_name = stringAttribute(file, A::kRobotName);
  out.robot = !robot_name.empty()                                ? robot_name
              : robot_source == "inline" || robot_source.empty() ? robot_source
                                                                 : stem(robot_source);
  out.duration_s = doubleAttribute(file, A::kDuration);
  if (hasOutput(file, D::kOverrides))
    for (const std::string& o : readOutputStrings(file, D::kOverrides)) {
      const std::size_t eq = o.find('=');
      out.overrides.emplace_back(o.substr(0, eq), eq == std::string::npos ? "" : o.substr(eq + 1));
    }

  const Hdf5Array time = readOutput(file, D::kTime);
  if (time.rank() != 1)
    throw Hdf5Error(file.path() + ": " + outputPath(D::kTime) + " has rank " +
                    std::to_string(time.rank()) + ", expected a list of sample times");
  const std::vector<double>& t = time.data;
  out.samples = static_cast<std::int64_t>(t.size());
  if (t.empty()) return out;
  checkSampleTimes(file, t);
  out.end_time_s = t.back();
  if (t.size() == 1) {
    out.note = "one sample only: no metrics";
    return out;
  }
  computeTaskGroups(file, options, t, out);
  summariseGroups(out);
  // Kinematic-only runs record zero forces: there is nothing to measure.
  out.has_forces = out.controller != "kinematic_only" && hasOutput(file, D::kThrust);
  if (out.has_forces) computeActuatorMetrics(file, t, out);
  computeGstaGains(file, out.samples, out);
  return out;
}

}  // namespace aiauv
