// Every shipped scenario (scenarios/, examples/) reads to the controller recorded in
// tests/data/controller_values.txt: its type, the law's gains member by member, the allocation,
// the restoring assumption, the zeta_r_dot method and a Python law's gains, written out here
// independently of the controller section's declarations (src/app/controller_schema.cpp,
// src/app/velocity_law_registry.cpp), so a change of a gain's reader, default or target member
// shows up as a difference.
//
// After an intended change of a shipped controller, regenerate the record with
//   AIAUV_WRITE_CONTROLLER_VALUES=1 build/tests/aiauv_tests --gtest_filter='AppControllerValues.*'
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
#include "aiauv/control/velocity_controllers.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {
namespace fs = std::filesystem;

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

/// The gains of a built-in law, one "name: values" line each.
std::string gains(const VelocityLaw& law) {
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
std::string describe(const Scenario& sc) {
  std::ostringstream o;
  o << "controller: " << sc.controller_name << " type " << static_cast<int>(sc.controller) << "\n";
  const DynamicControlConfig& dc = sc.dynamic_control;
  o << "law: " << (dc.law ? dc.law->name() : "none") << "\n";
  if (dc.law) o << gains(*dc.law);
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

bool isScenario(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("duration_s:", 0) == 0) return true;
  return false;
}

/// The record of every shipped scenario.
std::string record() {
  std::vector<fs::path> files;
  for (const char* dir : {"scenarios", "examples"})
    for (const auto& e : fs::recursive_directory_iterator(sourcePath(dir)))
      if (e.is_regular_file() && e.path().extension() == ".yaml" && isScenario(e.path()))
        files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::string out;
  for (const fs::path& file : files) {
    out += "== " + fs::relative(file, sourcePath("")).string() + "\n";
    try {
      out += describe(loadScenario(file.string()));
    } catch (const InputError& e) {
      std::string text = e.what();
      for (size_t at; (at = text.find(sourcePath(""))) != std::string::npos;)
        text.erase(at, sourcePath("").size());
      out += "error: " + text + "\n";
    }
  }
  return out;
}

TEST(AppControllerValues, ShippedScenariosReadToTheRecordedController) {
  const std::string path = sourcePath("tests/data/controller_values.txt");
  const std::string now = record();
  if (std::getenv("AIAUV_WRITE_CONTROLLER_VALUES")) {
    std::ofstream(path) << now;
    GTEST_SKIP() << "wrote " << path;
  }
  ASSERT_TRUE(fileExists(path)) << path;
  const std::string recorded = readTextFile(path);
  // The record holds every built-in law and the Python law's gains: worth comparing.
  for (const char* law :
       {"law: smc", "law: gsta", "law: pid", "law: feedback_linearisation", "python gain"})
    EXPECT_NE(recorded.find(law), std::string::npos) << law;
  if (recorded == now) return;
  std::istringstream a(recorded), b(now);
  std::string la, lb, file;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la));
    const bool more_b = static_cast<bool>(std::getline(b, lb));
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

}  // namespace
}  // namespace aiauv::test
