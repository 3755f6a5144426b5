// Every shipped scenario (scenarios/, examples/) and the first cases of every shipped study read
// to the values recorded in tests/data/scenario_values.txt: the plain settings of a scenario
// (top level, integrator, control_timing, actuator_dynamics, measurement_noise, output,
// divergence_guard, the SRMTP settings), written out member by member here, independently of
// the loader's field declarations (src/app/scenario_schema.cpp), so a change of a declaration's
// default, range or target member shows up as a difference.
//
// The structures the loader reads with the task, filter, knot and open_loop declarations (every
// task's keys, its set-points and filter, the open-loop schedules) are recorded the same way in
// tests/data/scenario_task_values.txt, and the controller (its type, the law's gains member by
// member, the allocation, the restoring assumption, the zeta_r_dot method, a Python law's gains:
// src/app/controller_schema.cpp, src/app/velocity_law_registry.cpp) in
// tests/data/controller_values.txt.
//
// After an intended change of a shipped file's values, regenerate the records with
//   AIAUV_WRITE_SCENARIO_VALUES=1 build/tests/aiauv_tests --gtest_filter='AppScenarioValues.*'
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/study.hpp"
#include "aiauv/control/velocity_controllers.hpp"
#include "aiauv/kinematic_control/task_function.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {
namespace fs = std::filesystem;

/// Cases of each study whose scenarios are recorded (the first ones: every axis's first values).
constexpr std::size_t kStudyCases = 3;

std::string number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string numbers(const VecX& v) {
  std::string out = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i)
    out += (i ? ", " : "") + number(v[i]);
  return out + "]";
}

/// The settings of sc, one "key: value" line each.
std::string describe(const Scenario& sc) {
  std::ostringstream o;
  o << "name: " << sc.name << "\n"
    << "description: " << sc.description << "\n"
    << "duration_s: " << number(sc.duration_s) << "\n";
  const IntegratorConfig& i = sc.integrator;
  o << "integrator.method: " << i.method << "\n"
    << "integrator.step_s: " << number(i.step_s) << "\n"
    << "integrator.cvode.method: " << static_cast<int>(i.cvode.method) << "\n"
    << "integrator.rtol: " << number(i.cvode.rtol) << "\n"
    << "integrator.atol: " << number(i.cvode.atol) << "\n"
    << "integrator.max_step_s: " << number(i.cvode.max_step_s) << "\n"
    << "integrator.initial_step_s: " << number(i.cvode.initial_step_s) << "\n"
    << "integrator.min_mean_step_s: " << number(i.cvode.min_mean_step_s) << "\n"
    << "integrator.mean_step_window: " << i.cvode.mean_step_window << "\n"
    << "integrator.max_num_steps: " << i.cvode.max_num_steps << "\n"
    << "integrator.max_order: " << i.cvode.max_order << "\n"
    << "integrator.sliding_mode.step_s: " << number(i.sliding_mode.step_s) << "\n"
    << "integrator.gain_interval_s: " << number(i.sliding_mode.gain_interval_s) << "\n"
    << "integrator.reaching_ratio: " << number(i.sliding_mode.reaching_ratio) << "\n"
    << "integrator.reaching_substeps: " << i.sliding_mode.reaching_substeps << "\n"
    << "integrator.quaternion_tolerance: " << number(i.quaternion_tolerance) << "\n";
  o << "control_timing.sampled: " << sc.control_timing.sampled << "\n"
    << "control_timing.rate_hz: " << number(sc.control_timing.rate_hz) << "\n";
  const ClosedLoopOptions& p = sc.plant_options;
  const MeasurementNoiseConfig& n = p.noise;
  o << "actuator_dynamics.thruster_time_constant_s: " << numbers(p.thruster_time_constant_s) << "\n"
    << "measurement_noise: " << number(n.position_m) << " " << number(n.orientation_rad) << " "
    << number(n.joint_angle_rad) << " " << number(n.linear_velocity_m_s) << " "
    << number(n.angular_velocity_rad_s) << " " << number(n.joint_rate_rad_s) << " seed " << n.seed
    << "\n"
    << "plant_options.control_rate_hz: " << number(p.control_rate_hz) << "\n";
  const OutputConfig& out = sc.output;
  o << "output: " << out.path << " " << number(out.rate_hz) << " links " << out.links << " chunk "
    << out.chunk_samples << " compression " << out.compression << "\n";
  const DivergenceLimits& g = sc.divergence;
  o << "divergence_guard: " << g.enabled << " " << number(g.max_linear_speed_m_s) << " "
    << number(g.max_angular_speed_rad_s) << " " << number(g.max_joint_rate_rad_s) << " "
    << number(g.max_distance_m) << " " << number(g.max_generalized_force) << " "
    << number(g.max_thrust_command_n) << " " << number(g.max_sliding_variable) << "\n";
  if (sc.kinematic_control) {
    const SrmtpSettings& s = sc.kinematic_control->srmtp;
    o << "srmtp: coordinate_link " << s.coordinate_link << " null_space "
      << static_cast<int>(s.null_space) << " feedforward " << s.feedforward << " damping_max "
      << number(s.damping_max) << " singular_threshold " << number(s.singular_threshold)
      << " projector_tolerance " << number(s.projector_tolerance) << "\n";
  }
  return o.str();
}

/// A schedule: its knots, and its value halfway between consecutive knots (the interpolation).
std::string schedule(const std::vector<ScheduleKnot>& knots, const Schedule* built = nullptr) {
  std::string out;
  for (size_t k = 0; k < knots.size(); ++k) {
    out += " " + number(knots[k].time_s) + " " + numbers(knots[k].value);
    if (built && k + 1 < knots.size()) {
      VecX mid(built->dimension());
      built->evaluate(0.5 * (knots[k].time_s + knots[k + 1].time_s), mid);
      out += " mid " + numbers(mid);
    }
  }
  return out;
}

/// The tasks, set-points, filters and open-loop schedules of sc, one line per item.
std::string describeTasks(const Scenario& sc) {
  std::ostringstream o;
  const OpenLoopScheduleConfig& ol = sc.open_loop;
  o << "open_loop.interpolation: " << static_cast<int>(ol.interpolation) << "\n"
    << "open_loop.thrust_n:" << schedule(ol.thrust_n) << "\n"
    << "open_loop.joint_torque_nm:" << schedule(ol.joint_torque_nm) << "\n"
    << "open_loop.generalized_force:" << schedule(ol.generalized_force) << "\n";
  if (!sc.kinematic_control) return o.str();
  const KinematicControlConfig& kc = *sc.kinematic_control;
  for (size_t i = 0; i < kc.tasks.size(); ++i) {
    const TaskSpec& t = kc.tasks[i];
    o << "task " << t.name << ": type " << static_cast<int>(t.type) << " link " << t.link
      << " point_m " << numbers(t.point_m) << " position_frame "
      << static_cast<int>(t.position_frame) << " orientation_jacobian "
      << static_cast<int>(t.orientation_jacobian) << " components [";
    for (size_t c = 0; c < t.components.size(); ++c)
      o << (c ? ", " : "") << t.components[c];
    o << "] gain " << numbers(t.gain) << " priority " << t.priority << " plugin "
      << (t.plugin ? t.plugin->dimension() : -1) << "\n";
    const TaskSetpoints& sp = kc.setpoints[i];
    o << "task " << t.name << " setpoints (dimension " << sp.setpoint.dimension()
      << "):" << schedule(sp.setpoint.knots(), &sp.setpoint) << "\n";
    o << "task " << t.name << " filter:";
    for (const ReferenceFilterComponent& f : sp.filter)
      o << " (" << number(f.natural_frequency_rad_s) << " " << number(f.damping) << " "
        << number(f.max_velocity) << " " << f.angular << ")";
    o << "\n";
  }
  return o.str();
}

/// Scenario files: YAML files with a duration_s at the top level (robots, tasks, controllers
/// and studies have none).
bool isScenario(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("duration_s:", 0) == 0) return true;
  return false;
}

bool isStudy(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("axes:", 0) == 0) return true;
  return false;
}

std::vector<fs::path> yamlFiles(const std::string& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(sourcePath(dir)))
    if (e.is_regular_file() && e.path().extension() == ".yaml") out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string sourceRelative(const fs::path& p) {
  return fs::relative(p, sourcePath("")).string();
}

/// An error's text with the source and temporary directories taken out.
std::string located(std::string text, const std::string& tmp) {
  for (const std::string& dir : {sourcePath(""), tmp + "/"})
    for (size_t at; (at = text.find(dir)) != std::string::npos;)
      text.erase(at, dir.size());
  return text;
}

/// The gains of a built-in law, one "name: values" line each.
std::string lawGains(const VelocityLaw& law) {
  std::ostringstream o;
  if (const auto* smc = dynamic_cast<const FirstOrderSmc*>(&law)) {
    const SmcGains& g = smc->gains();
    o << "  k: " << numbers(g.k) << "\n  k_d: " << numbers(g.k_d) << "\n  phi: " << numbers(g.phi)
      << "\n  ideal_sign: " << g.ideal_sign << "\n";
  } else if (const auto* gsta = dynamic_cast<const AdaptiveGsta*>(&law)) {
    const GstaGains& g = gsta->gains();
    o << "  beta: " << numbers(g.beta) << "\n  epsilon: " << numbers(g.epsilon)
      << "\n  lambda: " << numbers(g.lambda) << "\n  gamma1: " << numbers(g.gamma1)
      << "\n  omega1: " << numbers(g.omega1) << "\n  alpha_m: " << numbers(g.alpha_m)
      << "\n  k1_0: " << numbers(g.k1_0) << "\n  sign: " << static_cast<int>(g.sign)
      << "\n  sign_band: " << numbers(g.sign_band) << "\n";
  } else if (const auto* pid = dynamic_cast<const Pid*>(&law)) {
    const PidGains& g = pid->gains();
    o << "  k_p: " << numbers(g.k_p) << "\n  k_i: " << numbers(g.k_i)
      << "\n  k_d: " << numbers(g.k_d) << "\n";
  } else if (const auto* fl = dynamic_cast<const FeedbackLinearisation*>(&law)) {
    o << "  k_p: " << numbers(fl->gains().k_p) << "\n";
  } else {
    o << "  (a law of no built-in type)\n";
  }
  return o.str();
}

/// The controller of sc, one "key: value" line each.
std::string describeController(const Scenario& sc) {
  std::ostringstream o;
  o << "controller: " << sc.controller_name << " type " << static_cast<int>(sc.controller) << "\n";
  const DynamicControlConfig& dc = sc.dynamic_control;
  o << "law: " << (dc.law ? dc.law->name() : "none") << "\n";
  if (dc.law) o << lawGains(*dc.law);
  o << "allocation: ideal " << dc.ideal_actuation << " mode "
    << static_cast<int>(dc.allocation.mode) << " damping_squared "
    << number(dc.allocation.damping_squared) << " singular_threshold "
    << number(dc.allocation.singular_threshold) << "\n"
    << "restoring_scale: " << (dc.restoring_scale ? number(*dc.restoring_scale) : "unset") << "\n"
    << "zeta_r_dot: " << static_cast<int>(dc.zeta_r_dot) << " step " << number(dc.zeta_r_dot_step_s)
    << "\n";
  if (sc.velocity_law_plugin) o << "plugin: " << sc.velocity_law_plugin->name << "\n";
  for (const PythonLawParameter& p : sc.python_law_gains) {
    o << "python gain " << p.name << (p.scalar ? " scalar" : " list");
    for (double v : p.values)
      o << " " << number(v);
    o << "\n";
  }
  return o.str();
}

/// The record of every shipped scenario and of the first cases of every study, each described
/// by describe.
std::string record(std::string (*describe)(const Scenario&)) {
  std::string out;
  TempDir tmp;
  for (const char* dir : {"scenarios", "examples"})
    for (const fs::path& file : yamlFiles(dir)) {
      if (isScenario(file)) {
        out += "== " + sourceRelative(file) + "\n";
        try {
          out += describe(loadScenario(file.string()));
        } catch (const InputError& e) {
          out += "error: " + located(e.what(), tmp.path()) + "\n";
        }
      } else if (isStudy(file)) {
        const std::string plan_dir = tmp.file(file.stem().string());
        const StudyPlan plan = planStudy(loadStudy(file.string()), plan_dir, "aiauv-sim");
        for (size_t c = 0; c < std::min(kStudyCases, plan.cases.size()); ++c) {
          out += "== " + sourceRelative(file) + " " +
                 fs::path(plan.cases[c].scenario_file).stem().string() + "\n";
          out += located(describe(loadScenario(plan.cases[c].scenario_file)), tmp.path());
        }
      }
    }
  return out;
}

/// Compares the record with the file at path (under the source tree), or rewrites the file.
void compareWithRecord(const std::string& relative_path, const std::string& now) {
  const std::string path = sourcePath(relative_path);
  if (std::getenv("AIAUV_WRITE_SCENARIO_VALUES")) {
    std::ofstream(path) << now;
    GTEST_SKIP() << "wrote " << path;
  }
  ASSERT_TRUE(fileExists(path)) << path;
  const std::string recorded = readTextFile(path);
  if (recorded == now) return;
  // The first differing line, with the file it belongs to.
  std::istringstream a(recorded), b(now);
  std::string la, lb, file;
  int line = 0;
  while (true) {
    const bool more_a = static_cast<bool>(std::getline(a, la));
    const bool more_b = static_cast<bool>(std::getline(b, lb));
    ++line;
    if (!more_a && !more_b) break;
    if (more_b && lb.rfind("== ", 0) == 0) file = lb;
    if (!more_a || !more_b || la != lb) {
      ADD_FAILURE() << "line " << line << " of " << path << " (" << file
                    << "):\n  recorded: " << (more_a ? la : "(end)")
                    << "\n  now:      " << (more_b ? lb : "(end)");
      break;
    }
  }
}

TEST(AppScenarioValues, ShippedFilesReadToTheRecordedValues) {
  compareWithRecord("tests/data/scenario_values.txt", record(&describe));
}

TEST(AppScenarioValues, ShippedTasksAndSchedulesReadToTheRecordedValues) {
  compareWithRecord("tests/data/scenario_task_values.txt", record(&describeTasks));
}

TEST(AppScenarioValues, ShippedControllersReadToTheRecordedValues) {
  const std::string now = record(&describeController);
  // The record holds every built-in law and the Python law's gains: worth comparing.
  for (const char* law :
       {"law: smc", "law: gsta", "law: pid", "law: feedback_linearisation", "python gain"})
    EXPECT_NE(now.find(law), std::string::npos) << law;
  compareWithRecord("tests/data/controller_values.txt", now);
}

}  // namespace
}  // namespace aiauv::test
