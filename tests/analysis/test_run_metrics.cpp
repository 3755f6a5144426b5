// Run metrics (include/aiauv/analysis/run_metrics.hpp) on synthetic run files with closed-form signals,
// and `aiauv-sim summary` end to end on real runs and unreadable files.
#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/analysis/summary_table.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/io/hdf5_writer.hpp"
#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/analysis/run_metrics.hpp"
#include "support/sim_support.hpp"
#include "support/text_support.hpp"

namespace aiauv::test {
namespace {

constexpr double kDt = 0.01;
constexpr double kT = 10.0;
constexpr int kSamples = 1001;  // t = 0, 0.01, ..., 10
constexpr int kThrusters = 3, kJoints = 2, kNv = 6 + kJoints;

double timeAt(int k) {
  return k * kDt;
}

/// Task signals at sample k: set-point, value and tracking error (reference = set-point).
struct TaskSignal {
  std::string name;
  int dim = 1;
  std::vector<double> components;
  std::function<void(double t, double* sp, double* value, double* error)> at;
};

/// Actuator signals at sample k.
struct Actuators {
  std::function<void(int k, double* f)> thrust = [](int, double* f) {
    for (int i = 0; i < kThrusters; ++i)
      f[i] = 0.0;
  };
  std::function<void(int k, double* s)> saturated = [](int, double* s) {
    for (int i = 0; i < kThrusters + kJoints; ++i)
      s[i] = 0.0;
  };
  std::function<void(int k, double* e)> tau_error = [](int, double* e) {
    for (int i = 0; i < kNv; ++i)
      e[i] = 0.0;
  };
  /// Thrusts the commanded wrench needs through the exact T+ (limits 100, 150, 200 N).
  std::function<void(int k, double* f)> thrust_required = [](int, double* f) {
    for (int i = 0; i < kThrusters; ++i)
      f[i] = 1.0;
  };
  std::function<double(int k)> sigma_min = [](int) { return 0.5; };
  std::string actuation = "allocation";  ///< the file's `actuation` attribute
};

/// Writes a run file like the recorder's, with the given tasks and actuator signals, a GSTA
/// state whose final k1 is 1..kNv, and task types in /provenance/kinematic_control_file.
void writeRun(const std::string& path, const std::vector<TaskSignal>& tasks,
              const Actuators& act = {}, const std::string& status = "completed",
              const std::string& task_yaml = "") {
  Hdf5Writer w(path, 64, 1);
  const int time = w.addSeries("/time", {}, "s", "");
  struct Channels {
    int sp, value, reference, error;
  };
  std::vector<Channels> ch;
  for (const TaskSignal& task : tasks) {
    const std::string base = "/tasks/" + task.name;
    ch.push_back({w.addSeries(base + "/setpoint", {task.dim}, "m, rad", ""),
                  w.addSeries(base + "/value", {task.dim}, "m, rad", ""),
                  w.addSeries(base + "/reference", {task.dim}, "m, rad", ""),
                  w.addSeries(base + "/error", {task.dim}, "m, rad", "")});
    w.writeArray(base + "/components", task.components, {task.dim}, "");
  }
  const int thrust = w.addSeries("/actuators/thrust", {kThrusters}, "N", "");
  const int torque = w.addSeries("/actuators/joint_torque", {kJoints}, "N m", "");
  const int saturated = w.addSeries("/actuators/saturated", {kThrusters + kJoints}, "1", "");
  const int tau_error = w.addSeries("/control/tau_error", {kNv}, "N, N m", "");
  const int gsta = w.addSeries("/control/gsta_state", {2 * kNv}, "N, N m / 1", "");
  const int required = w.addSeries("/actuators/thrust_required", {kThrusters}, "N", "");
  const int sigma = w.addSeries("/actuators/allocation_sigma_min", {}, "1", "");
  for (int k = 0; k < kSamples; ++k) {
    const double t = timeAt(k);
    w.append(time, &t);
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      std::vector<double> sp(6), value(6), error(6);
      tasks[i].at(t, sp.data(), value.data(), error.data());
      w.append(ch[i].sp, sp.data());
      w.append(ch[i].value, value.data());
      w.append(ch[i].reference, sp.data());
      w.append(ch[i].error, error.data());
    }
    double f[kThrusters], s[kThrusters + kJoints], e[kNv], x[2 * kNv];
    act.thrust(k, f);
    act.saturated(k, s);
    act.tau_error(k, e);
    const double q[kJoints] = {0.5 * std::sin(t), -0.5};  // peak 0.5 N m
    for (int i = 0; i < kNv; ++i) {
      x[i] = 0.0;
      x[kNv + i] = 1.0 + (k + 1 == kSamples ? i : 0.5 * i);  // final k1 = 1..kNv
    }
    w.append(thrust, f);
    w.append(torque, q);
    w.append(saturated, s);
    w.append(tau_error, e);
    w.append(gsta, x);
    double fr[kThrusters];
    act.thrust_required(k, fr);
    w.append(required, fr);
    const double sm = act.sigma_min(k);
    w.append(sigma, &sm);
  }
  w.writeArray("/model/thrust_limits", {100.0, 150.0, 200.0}, {kThrusters}, "N");
  w.writeStrings("/model/thruster_names", {"t0", "t1", "t2"});
  if (!task_yaml.empty()) w.writeStrings("/provenance/kinematic_control_file", {task_yaml});
  w.setAttribute("/", "status", status);
  w.setAttribute("/", "status_message", std::string(status == "completed" ? "" : "boom, at t"));
  w.setAttribute("/", "controller", std::string("gsta"));
  w.setAttribute("/", "actuation", act.actuation);
  w.setAttribute("/", "robot_source", std::string("/somewhere/robots/test_robot.yaml"));
  w.setAttribute("/", "scenario_name", std::string("synthetic"));
  w.setAttribute("/", "duration_s", kT);
  w.close();
}

// e(t) = e0 exp(-t / tau) on one position component, the set-point 0 from t = 0.
constexpr double kE0 = 2.0, kTau = 1.0;
TaskSignal exponentialTask() {
  TaskSignal task{"reach", 1, {0.0}, nullptr};
  task.at = [](double t, double* sp, double* value, double* error) {
    sp[0] = 0.0;
    error[0] = kE0 * std::exp(-t / kTau);
    value[0] = -error[0];
  };
  return task;
}
const char* const kReachYaml = "tasks:\n  - {name: reach, type: link_position, link: a}\n";

// A pose task: position steps at t = 2, orientation (yaw) at t = 5; first-order responses.
TaskSignal twoStepPoseTask() {
  TaskSignal task{"pose", 6, {0, 1, 2, 3, 4, 5}, nullptr};
  task.at = [](double t, double* sp, double* value, double* error) {
    for (int i = 0; i < 6; ++i)
      sp[i] = value[i] = error[i] = 0.0;
    if (t >= 2.0) {
      sp[0] = 3.0;
      sp[1] = 4.0;  // step of norm 5 m
      const double decay = std::exp(-(t - 2.0) / 0.5);
      value[0] = 3.0 * (1.0 - decay);
      value[1] = 4.0 * (1.0 - decay);
    }
    if (t >= 5.0) {
      sp[5] = 0.5;
      value[5] = 0.5 * (1.0 - std::exp(-(t - 5.0) / 0.25));
    }
    for (int i = 0; i < 6; ++i)
      error[i] = sp[i] - value[i];
  };
  return task;
}
const char* const kPoseYaml = "tasks:\n  - name: pose\n    type: link_pose\n    link: a\n";

const TaskGroupMetrics& group(const RunMetrics& m, const std::string& name) {
  for (const TaskGroupMetrics& g : m.groups)
    if (g.name == name) return g;
  throw std::runtime_error("no group " + name);
}

/// Splits one CSV line (quoted fields with "" escapes).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

TEST(RunMetrics, ExponentialErrorIaeSettlingAndSteadyState) {
  TempDir dir;
  const std::string path = dir.file("exp.h5");
  writeRun(path, {exponentialTask()}, {}, "completed", kReachYaml);
  const RunMetrics m = computeRunMetrics(Hdf5Reader(path), MetricsOptions{});
  ASSERT_EQ(m.groups.size(), 1u);
  const TaskGroupMetrics& g = m.groups[0];
  EXPECT_EQ(g.name, "reach");  // one kind: the task's own name
  EXPECT_EQ(g.unit, "m");
  const double iae = kE0 * kTau * (1.0 - std::exp(-kT / kTau));
  // Trapezoid error: h^2 / 12 * (f'(T) - f'(0)) ~ 1.7e-5 here.
  EXPECT_NEAR(g.iae, iae, 2e-5);
  EXPECT_GT(g.iae, iae);  // the trapezoid rule overestimates a convex function
  ASSERT_EQ(g.segments.size(), 1u);
  const SegmentMetrics& s = g.segments[0];
  EXPECT_DOUBLE_EQ(s.start_s, 0.0);
  EXPECT_DOUBLE_EQ(s.end_s, kT);
  EXPECT_DOUBLE_EQ(s.step, kE0);  // the first segment's step: from the initial value
  EXPECT_DOUBLE_EQ(s.band, 0.02 * kE0);
  EXPECT_NEAR(s.settling_s, kTau * std::log(kE0 / s.band), 1e-4);
  // Mean over the last 10 % (1 s < 5 s) of the segment.
  const double ss = kE0 * kTau * (std::exp(-9.0 / kTau) - std::exp(-kT / kTau)) / 1.0;
  EXPECT_NEAR(s.steady_error, ss, 1e-8);
  EXPECT_NEAR(g.final_error, kE0 * std::exp(-kT / kTau), 1e-12);
  EXPECT_DOUBLE_EQ(g.peak_error, kE0);
  EXPECT_DOUBLE_EQ(g.max_steady_error, s.steady_error);

  // A band the signal never enters: not settled.
  MetricsOptions tight;
  tight.settle_band = 0.0;
  tight.settle_floor_m = 1e-6;
  const RunMetrics never = computeRunMetrics(Hdf5Reader(path), tight);
  EXPECT_TRUE(std::isnan(never.groups[0].segments[0].settling_s));
  EXPECT_TRUE(std::isnan(never.groups[0].max_settling_s));
  // The absolute floor takes over from a relative band below it.
  MetricsOptions floor;
  floor.settle_floor_m = 0.5;
  EXPECT_NEAR(computeRunMetrics(Hdf5Reader(path), floor).groups[0].segments[0].settling_s,
              kTau * std::log(kE0 / 0.5), 1e-4);
}

TEST(RunMetrics, SettlingTimeInterpolatesTheLastCrossing) {
  std::vector<double> t, y;
  for (int k = 0; k <= 100; ++k) {
    t.push_back(0.1 * k);
    y.push_back(k == 30 ? 5.0 : 1.0 - 0.01 * k);  // a late spike at t = 3 resets settling
  }
  EXPECT_NEAR(settlingTime(t, y, 0, 100, 0.5), 5.0, 1e-12);   // 1 - 0.1 t = 0.5 at t = 5
  EXPECT_NEAR(settlingTime(t, y, 40, 100, 0.5), 1.0, 1e-12);  // from t = 4
  EXPECT_NEAR(settlingTime(t, y, 0, 100, 6.0), 0.0, 1e-12);   // inside from the start
  // The spike is the last exit from a band of 0.8: the crossing on its way down.
  EXPECT_NEAR(settlingTime(t, y, 0, 100, 0.8), 3.0 + 0.1 * (5.0 - 0.8) / (5.0 - 0.69), 1e-12);
  EXPECT_TRUE(std::isnan(settlingTime(t, y, 0, 100, -1.0)));  // outside at the end
}

TEST(RunMetrics, SegmentsOfATwoStepScheduleAndPoseGroups) {
  // constantSegments on its own: any component change starts a segment.
  EXPECT_EQ(constantSegments({1, 2, 1, 2, 1, 3, 1, 3, 1, 3, 0, 0}, 2),
            (std::vector<std::int64_t>{0, 2, 5}));
  EXPECT_EQ(constantSegments({}, 2), (std::vector<std::int64_t>{}));

  TempDir dir;
  const std::string path = dir.file("pose.h5");
  writeRun(path, {twoStepPoseTask()}, {}, "completed", kPoseYaml);
  const RunMetrics m = computeRunMetrics(Hdf5Reader(path), MetricsOptions{});
  ASSERT_EQ(m.groups.size(), 2u);
  const TaskGroupMetrics& pos = group(m, "pose.position");
  const TaskGroupMetrics& ori = group(m, "pose.orientation");
  EXPECT_EQ(pos.unit, "m");
  EXPECT_EQ(ori.unit, "rad");
  EXPECT_EQ(pos.columns, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(ori.columns, (std::vector<int>{3, 4, 5}));
  for (const TaskGroupMetrics* g : {&pos, &ori}) {
    ASSERT_EQ(g->segments.size(), 3u) << g->name;  // segments are per task, shared by groups
    EXPECT_NEAR(g->segments[0].start_s, 0.0, 1e-12);
    EXPECT_NEAR(g->segments[1].start_s, 2.0, 1e-12);
    EXPECT_NEAR(g->segments[2].start_s, 5.0, 1e-12);
    EXPECT_NEAR(g->segments[0].end_s, 2.0, 1e-12);
    EXPECT_NEAR(g->segments[1].end_s, 5.0, 1e-12);
    EXPECT_NEAR(g->segments[2].end_s, kT, 1e-12);
  }
  // Position: a 5 m step at t = 2, band 0.1 m, e = 5 exp(-(t-2)/0.5).
  EXPECT_NEAR(pos.segments[1].step, 5.0, 1e-12);
  EXPECT_NEAR(pos.segments[1].band, 0.1, 1e-12);
  EXPECT_NEAR(pos.segments[1].settling_s, 0.5 * std::log(50.0), 1e-3);
  EXPECT_NEAR(pos.segments[1].iae, 2.5 * (1.0 - std::exp(-6.0)), 2e-4);
  // The orientation did not step there: the floor is its band and it is settled throughout.
  EXPECT_NEAR(ori.segments[1].step, 0.0, 1e-12);
  EXPECT_NEAR(ori.segments[1].band, 1e-3, 1e-15);
  EXPECT_NEAR(ori.segments[1].settling_s, 0.0, 1e-12);
  EXPECT_NEAR(ori.segments[2].step, 0.5, 1e-12);
  EXPECT_NEAR(ori.segments[2].settling_s, 0.25 * std::log(0.5 / 0.01), 1e-3);
  // Segment IAEs add up to the run's.
  EXPECT_NEAR(pos.segments[0].iae + pos.segments[1].iae + pos.segments[2].iae, pos.iae, 1e-12);

  // Without the task's type the components form one group named like the task.
  const std::string untyped = dir.file("untyped.h5");
  writeRun(untyped, {twoStepPoseTask()});
  const RunMetrics u = computeRunMetrics(Hdf5Reader(untyped), MetricsOptions{});
  ASSERT_EQ(u.groups.size(), 1u);
  EXPECT_EQ(u.groups[0].name, "pose");
  EXPECT_EQ(u.groups[0].unit, "m, rad");
}

TEST(RunMetrics, SquareWaveTotalVariationEffortSaturationAndAllocationGap) {
  constexpr double kA = 40.0;
  constexpr int kHalf = 50;  // samples per half period (0.5 s)
  Actuators act;
  // thruster 1: a square wave +-A switching every kHalf samples; the others zero.
  act.thrust = [](int k, double* f) {
    f[0] = f[2] = 0.0;
    f[1] = (k / kHalf) % 2 == 0 ? kA : -kA;
  };
  // thruster 2 saturated for t in [1, 3), joint 1 for t in [4, 4.5).
  act.saturated = [](int k, double* s) {
    for (int i = 0; i < kThrusters + kJoints; ++i)
      s[i] = 0.0;
    if (k >= 100 && k < 300) s[2] = 1.0;
    if (k >= 400 && k < 450) s[kThrusters + 1] = 1.0;
  };
  // Allocation gap: a triangle peaking at t = 4.2 with ||tau_err|| = 5 (3-4-5 in two entries).
  act.tau_error = [](int k, double* e) {
    for (int i = 0; i < kNv; ++i)
      e[i] = 0.0;
    const double w = std::max(0.0, 1.0 - std::abs(timeAt(k) - 4.2));
    e[0] = 3.0 * w;
    e[7] = 4.0 * w;
  };
  TempDir dir;
  const std::string path = dir.file("act.h5");
  writeRun(path, {exponentialTask()}, act, "completed", kReachYaml);
  const RunMetrics m = computeRunMetrics(Hdf5Reader(path), MetricsOptions{});
  ASSERT_TRUE(m.has_forces);
  // Sign changes at k = 50, 100, ..., 1000: 20 jumps of 2A.
  EXPECT_NEAR(m.thrust_tv, 20 * 2.0 * kA, 1e-9);
  EXPECT_NEAR(m.thrust_tv_rate, 20 * 2.0 * kA / kT, 1e-9);
  EXPECT_DOUBLE_EQ(m.peak_thrust_n, kA);
  EXPECT_EQ(m.peak_thruster, "t1");
  EXPECT_DOUBLE_EQ(m.thrust_limit_n, 150.0);
  EXPECT_DOUBLE_EQ(m.peak_thrust_ratio, kA / 150.0);
  // f^2 = A^2 except the trapezoids across a jump, which are A^2 as well: exactly A^2 T.
  EXPECT_NEAR(m.thrust_effort, kA * kA * kT, 1e-6);
  EXPECT_NEAR(m.thrust_saturation_s, 2.0, 1e-9);
  EXPECT_NEAR(m.saturation_fraction, 0.2, 1e-12);
  EXPECT_NEAR(m.joint_saturation_s, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(m.peak_joint_torque_nm, 0.5);
  EXPECT_NEAR(m.alloc_gap_max, 5.0, 1e-12);
  EXPECT_NEAR(m.alloc_gap_time_s, 4.2, 1e-12);
  // rms: sqrt(int 25 w^2 dt / T) with int w^2 dt = 2/3.
  EXPECT_NEAR(m.alloc_gap_rms, std::sqrt(25.0 * 2.0 / 3.0 / kT), 1e-4);
  EXPECT_DOUBLE_EQ(m.k1_final_max, kNv);
  EXPECT_DOUBLE_EQ(m.k1_final_mean, (1.0 + kNv) / 2.0);
  EXPECT_EQ(m.controller, "gsta");
  EXPECT_EQ(m.robot, "test_robot");
  EXPECT_EQ(m.run, "act");

  // The building blocks on their own.
  EXPECT_DOUBLE_EQ(totalVariation({0, 0, 1, -1, 0, 0}, 2), 1 + 1 + 1 + 1);
  EXPECT_DOUBLE_EQ(heldTime({0, 1, 3, 6}, {0, 1, 1, 0, 0, 0, 1, 1}, 2, 0, 1), 2.0);
  EXPECT_DOUBLE_EQ(heldTime({0, 1, 3, 6}, {0, 1, 1, 0, 0, 0, 1, 1}, 2, 1, 2), 1.0);
}

// Feasibility: thruster 1 (limit 150 N) needs 180 N for 2 <= t < 5 s, the others stay within
// their limits; sigma_min(T) dips to 0.2 at t = 7 s. With ideal actuation and a T that is well
// conditioned throughout, every sample counts.
TEST(RunMetrics, RequiredThrustPeakInfeasibleTimeAndSmallestSigma) {
  TempDir dir;
  const std::string path = dir.file("run.h5");
  Actuators act;
  act.actuation = "ideal";
  act.thrust_required = [](int k, double* f) {
    const double t = timeAt(k);
    f[0] = -90.0;  // within its 100 N
    f[1] = t >= 2.0 - 1e-9 && t < 5.0 - 1e-9 ? 180.0 : 20.0;
    f[2] = 150.0;  // within its 200 N
  };
  act.sigma_min = [](int k) { return 0.2 + std::abs(timeAt(k) - 7.0); };
  writeRun(path, {exponentialTask()}, act);
  const RunMetrics m = computeRunMetrics(Hdf5Reader(path), MetricsOptions{});
  EXPECT_DOUBLE_EQ(m.peak_thrust_required_n, 180.0);
  EXPECT_NEAR(m.infeasible_s, 3.0, 1e-9);
  EXPECT_NEAR(m.sigma_min_min, 0.2, 1e-12);
  EXPECT_NEAR(m.well_conditioned_s, kT, 1e-9);
}

// The same file with allocation: the applied thrusts are the measure, the exact T+ is not
// asked (the GSTA run of the straight Eelume "needed" 4.5e8 N while its thrusts stayed < 3.3 N).
TEST(RunMetrics, RequiredThrustIsHiddenInAllocationMode) {
  TempDir dir;
  const std::string path = dir.file("run.h5");
  Actuators act;
  act.thrust_required = [](int, double* f) {
    f[0] = 4.5e8;
    f[1] = f[2] = 0.0;
  };
  writeRun(path, {exponentialTask()}, act);
  const RunMetrics m = computeRunMetrics(Hdf5Reader(path), MetricsOptions{});
  EXPECT_TRUE(std::isnan(m.peak_thrust_required_n)) << m.peak_thrust_required_n;
  EXPECT_TRUE(std::isnan(m.infeasible_s)) << m.infeasible_s;
  EXPECT_NEAR(m.sigma_min_min, 0.5, 1e-12);  // sigma_min(T) is shown in every mode
  EXPECT_NEAR(m.well_conditioned_s, kT, 1e-9);
  // The table cells are empty, not huge numbers.
  const SummaryTable t = summaryTable({m});
  const std::vector<std::size_t> c = selectColumns(t, {"peak_thrust_required_n", "infeasible_s"});
  EXPECT_EQ(csvCell(t.rows[0][c[0]]), "");
  EXPECT_EQ(csvCell(t.rows[0][c[1]]), "");
}

// Ideal actuation where T is singular for t < 4 s (sigma_min = 0, the straight robot cannot
// roll: 1e9 N "needed") and at the threshold itself for 4 <= t < 6 s: only the samples with
// sigma_min above kWellConditionedSigmaMin count; never above it, nothing is shown.
TEST(RunMetrics, RequiredThrustCountsOnlyWhereTIsWellConditioned) {
  TempDir dir;
  Actuators act;
  act.actuation = "ideal";
  act.thrust_required = [](int k, double* f) {
    const double t = timeAt(k);
    f[0] = t < 4.0 - 1e-9 ? 1e9 : t < 6.0 - 1e-9 ? 5e3 : 120.0;  // limit 100 N
    f[1] = f[2] = 1.0;
  };
  act.sigma_min = [](int k) {
    const double t = timeAt(k);
    return t < 4.0 - 1e-9 ? 0.0 : t < 6.0 - 1e-9 ? kWellConditionedSigmaMin : 0.3;
  };
  writeRun(dir.file("a.h5"), {exponentialTask()}, act);
  const RunMetrics m = computeRunMetrics(Hdf5Reader(dir.file("a.h5")), MetricsOptions{});
  EXPECT_DOUBLE_EQ(m.peak_thrust_required_n, 120.0);
  EXPECT_NEAR(m.infeasible_s, 4.0, 1e-9);  // 6 <= t <= 10, every sample over its limit
  EXPECT_NEAR(m.well_conditioned_s, 4.0, 1e-9);
  EXPECT_EQ(m.sigma_min_min, 0.0);

  act.sigma_min = [](int) { return 0.0; };
  writeRun(dir.file("b.h5"), {exponentialTask()}, act);
  const RunMetrics never = computeRunMetrics(Hdf5Reader(dir.file("b.h5")), MetricsOptions{});
  EXPECT_TRUE(std::isnan(never.peak_thrust_required_n)) << never.peak_thrust_required_n;
  EXPECT_TRUE(std::isnan(never.infeasible_s)) << never.infeasible_s;
  EXPECT_EQ(never.well_conditioned_s, 0.0);
}

TEST(RunMetrics, CsvHasAStableHeaderAndOneRowPerRun) {
  TempDir dir;
  const std::string a = dir.file("a.h5"), b = dir.file("b.h5");
  writeRun(a, {exponentialTask(), twoStepPoseTask()}, {}, "completed",
           std::string(kReachYaml) + "  - {name: pose, type: link_pose, link: a}\n");
  writeRun(b, {twoStepPoseTask()}, {}, "failed", kPoseYaml);
  const std::vector<RunMetrics> runs = {computeRunMetrics(Hdf5Reader(a), MetricsOptions{}),
                                        computeRunMetrics(Hdf5Reader(b), MetricsOptions{})};
  const std::vector<std::string> rows = splitLines(toCsv(runs));
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string> header = csvFields(rows[0]);
  const std::vector<std::string> fixed = {
      "run", "file", "robot", "controller", "actuation", "scenario", "run_name", "status",
      "status_message", "end_time_s", "duration_s", "samples", "iae_m_s", "iae_rad_s",
      "max_settling_s", "final_error_m", "final_error_rad", "peak_thrust_n", "peak_thruster",
      "thrust_limit_n", "peak_thrust_ratio", "thrust_saturation_s", "saturation_fraction",
      "thrust_effort_n2s", "thrust_tv_n", "thrust_tv_rate_n_per_s", "peak_joint_torque_nm",
      "joint_saturation_s", "joint_effort_n2m2s", "joint_tv_nm", "joint_tv_rate_nm_per_s",
      "alloc_gap_max", "alloc_gap_time_s", "alloc_gap_rms", "gsta_k1_final_max",
      "gsta_k1_final_mean", "peak_thrust_required_n", "infeasible_s", "well_conditioned_s",
      "sigma_min_min",
      // groups in the order of the task YAML (reach before pose), each then its segments
      "reach.iae", "reach.peak_error", "reach.final_error", "reach.max_steady_error",
      "reach.max_settling_s", "reach.segments", "reach.seg1.start_s", "reach.seg1.end_s",
      "reach.seg1.step", "reach.seg1.band", "reach.seg1.iae", "reach.seg1.settling_s",
      "reach.seg1.steady_error", "pose.position.iae"};
  ASSERT_GE(header.size(), fixed.size());
  EXPECT_EQ(std::vector<std::string>(header.begin(), header.begin() + fixed.size()), fixed);
  // 40 run columns + 3 groups x (6 + 7 per segment) columns; reach has one segment, pose three.
  EXPECT_EQ(header.size(), 40u + 2 * (6 + 3 * 7) + (6 + 7));
  EXPECT_EQ(header.back(), "pose.orientation.seg3.steady_error");
  for (std::size_t r = 1; r < rows.size(); ++r)
    EXPECT_EQ(csvFields(rows[r]).size(), header.size()) << rows[r];
  const std::vector<std::string> second = csvFields(rows[2]);
  EXPECT_EQ(second[0], "b");
  EXPECT_EQ(second[6], "synthetic");  // run_name: the scenario's name in a file without one
  EXPECT_EQ(second[7], "failed");
  EXPECT_EQ(second[8], "boom, at t");  // quoted in the file
  EXPECT_EQ(second[40], "");           // b has no reach task: empty cells
  EXPECT_NE(second.back(), "");

  const std::vector<std::string> md = splitLines(toMarkdown(runs, false));
  ASSERT_EQ(md.size(), 4u);  // header, separator, two rows
  EXPECT_NE(md[3].find("| b |"), std::string::npos);
  EXPECT_NE(md[3].find("| failed |"), std::string::npos);
  // The default columns: the run-level tracking and cost metrics, by their CSV names.
  EXPECT_EQ(md[0].rfind("| run | status |", 0), 0u) << md[0];
  EXPECT_NE(md[0].find("| final_error_m | final_error_rad |"), std::string::npos) << md[0];
  const std::string detail = toMarkdown(runs, true);
  EXPECT_NE(detail.find("### a: set-point segments"), std::string::npos);
  EXPECT_NE(detail.find("| pose.position [m] | 2 | 2 | 5 | 5 | 0.1 |"), std::string::npos)
      << detail;
}

TEST(SummaryCli, RealRunsGiveOneRowEach) {
  TempDir dir;
  const CliResult kin =
      runCli({"run", sourcePath("scenarios/kinematic/paper_tasks_kinematic_only.yaml"), "--set",
              "duration_s=2", "-q", "-o", "kin.h5"},
             dir.path());
  ASSERT_EQ(kin.exit_code, exit_code::kOk) << kin.output;
  const CliResult smc =
      runCli({"run", sourcePath("scenarios/control/smc_table1.yaml"), "--set", "duration_s=0.5",
              "--set", "output.links=false", "-q", "-o", "smc.h5"},
             dir.path());
  ASSERT_EQ(smc.exit_code, exit_code::kOk) << smc.output;

  const CliResult md = runCli({"summary", "kin.h5", "smc.h5", "--csv", "all.csv"}, dir.path());
  ASSERT_EQ(md.exit_code, exit_code::kOk) << md.output;
  const std::vector<std::string> rows = splitLines(md.output);
  ASSERT_EQ(rows.size(), 4u) << md.output;
  EXPECT_EQ(rows[2].rfind("| kin |", 0), 0u) << rows[2];
  EXPECT_NE(rows[2].find("| completed |"), std::string::npos) << rows[2];
  EXPECT_EQ(rows[3].rfind("| smc |", 0), 0u) << rows[3];
  for (const char* c : {"final_error_m", "final_error_rad", "iae_m_s", "iae_rad_s"})
    EXPECT_NE(rows[0].find(std::string("| ") + c + " |"), std::string::npos) << c << rows[0];
  EXPECT_EQ(splitLines(readTextFile(dir.file("all.csv"))).size(), 3u);

  const CliResult csv = runCli({"summary", "smc.h5", "--format", "csv"}, dir.path());
  ASSERT_EQ(csv.exit_code, exit_code::kOk) << csv.output;
  const std::vector<std::string> csv_rows = splitLines(csv.output);
  ASSERT_EQ(csv_rows.size(), 2u);
  EXPECT_EQ(csvFields(csv_rows[0]).size(), csvFields(csv_rows[1]).size());

  const CliResult seg = runCli({"summary", "kin.h5", "--segments"}, dir.path());
  ASSERT_EQ(seg.exit_code, exit_code::kOk) << seg.output;
  EXPECT_NE(seg.output.find("### kin: set-point segments"), std::string::npos) << seg.output;
}

TEST(SummaryCli, UnreadableFilesAreUsageErrors) {
  TempDir dir;
  dir.write("text.h5", "not hdf5\n");
  writeRun(dir.file("ok.h5"), {exponentialTask()});
  for (const char* bad : {"missing.h5", "text.h5"}) {
    const CliResult r = runCli({"summary", "ok.h5", bad}, dir.path());
    EXPECT_EQ(r.exit_code, exit_code::kUsage) << r.output;
    EXPECT_EQ(r.output.rfind(std::string("error: ") + bad + ": ", 0), 0u) << r.output;
    EXPECT_EQ(r.output.find("| ok |"), std::string::npos) << "no partial table";
  }
  // An HDF5 file that is not a run.
  {
    Hdf5Writer w(dir.file("other.h5"));
    w.writeArray("/x", {1.0}, {1}, "");
  }
  const CliResult other = runCli({"summary", "other.h5"}, dir.path());
  EXPECT_EQ(other.exit_code, exit_code::kUsage) << other.output;
  EXPECT_NE(other.output.find("error: other.h5: not a run output"), std::string::npos)
      << other.output;
  EXPECT_EQ(runCli({"summary"}, dir.path()).exit_code, exit_code::kUsage);
}

}  // namespace
}  // namespace aiauv::test
