#include "aiauv/app/scenario_runner.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aiauv/io/hdf5_writer.hpp"
#include "aiauv/model/robot_model.hpp"
#include "aiauv/sim/closed_loop.hpp"
#include "aiauv/system/output_layout.hpp"
#include "aiauv/version.hpp"
#include "app/controller_registry.hpp"
#include "app/integrator_registry.hpp"
#include "app/task_plugin.hpp"

#ifndef AIAUV_YAML_CPP_VERSION
#define AIAUV_YAML_CPP_VERSION "unknown"
#endif

namespace aiauv {
namespace fs = std::filesystem;

namespace {

using A = OutputAttribute;

const char* attr(OutputAttribute a) {
  return outputAttributeName(a);
}

std::unique_ptr<Integrator> makeIntegrator(const IntegratorConfig& c, ClosedLoop& loop) {
  OdeRhs rhs = [&loop](double t, const Eigen::Ref<const VecX>& x, Eigen::Ref<VecX> x_dot) {
    loop.rhs(t, x, x_dot);
  };
  return app::integratorRegistry().at(c.method).make(c, std::move(rhs), loop.stateSize(), &loop);
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string utcNow() {
  const std::time_t now = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buf;
}

void writeProvenance(Hdf5Writer& w, const Scenario& sc, const RunOptions& opt) {
  w.setAttribute("/", attr(A::kVersion), versionString());
  w.setAttribute("/", attr(A::kGitRevision), gitRevision());
  w.setAttribute("/", attr(A::kBuildType), buildType());
  w.setAttribute("/", attr(A::kScenario), sc.resolved_yaml);
  w.setAttribute("/", attr(A::kScenarioName), sc.name);
  w.setAttribute("/", attr(A::kRunName), opt.run_name.empty() ? sc.name : opt.run_name);
  w.setAttribute("/", attr(A::kScenarioFile), sc.source_file);
  w.setAttribute("/", attr(A::kCommandLine), opt.command_line);
  // Only when there are any: a run without --set keeps exactly the datasets it had.
  if (!opt.overrides.empty()) writeOutputStrings(w, OutputDataset::kOverrides, opt.overrides);
  w.setAttribute("/", attr(A::kCreatedUtc), utcNow());
  w.setAttribute("/", attr(A::kLibraries),
                 "Eigen " + std::to_string(EIGEN_WORLD_VERSION) + "." +
                     std::to_string(EIGEN_MAJOR_VERSION) + "." +
                     std::to_string(EIGEN_MINOR_VERSION) + ", SUNDIALS " + sundialsVersion() +
                     ", HDF5 " + hdf5Version() + ", yaml-cpp " + AIAUV_YAML_CPP_VERSION);
  w.setAttribute("/", attr(A::kRobotSource), sc.robot_source);
  w.setAttribute("/", attr(A::kRobotName), sc.robot.name);
  w.setAttribute("/", attr(A::kControllerRobotName), sc.controller_robot.name);
  w.setAttribute("/", attr(A::kControllerRobotSource), sc.controller_robot_source);
  if (sc.robot_source != "inline")
    writeOutputStrings(w, OutputDataset::kRobotFile, {readText(sc.robot_source)});
  if (sc.controller_robot_source != "inline" && sc.controller_robot_source != sc.robot_source)
    writeOutputStrings(w, OutputDataset::kControllerRobotFile,
                       {readText(sc.controller_robot_source)});
  w.setAttribute("/", attr(A::kController), sc.controller_name);
  if (sc.controller == ControllerType::kDynamic) {
    w.setAttribute("/", attr(A::kActuation),
                   sc.dynamic_control.ideal_actuation ? "ideal" : "allocation");
    w.setAttribute("/", attr(A::kControllerSource), sc.controller_source);
    if (sc.controller_source != "inline")
      writeOutputStrings(w, OutputDataset::kControllerFile, {readText(sc.controller_source)});
  }
  if (const auto& p = sc.velocity_law_plugin) {
    w.setAttribute("/", attr(A::kPluginKind), p->kind);
    w.setAttribute("/", attr(A::kPluginName), p->name);
    w.setAttribute("/", attr(A::kPluginLibrary), p->library);
    w.setAttribute("/", attr(A::kPluginLibraryFnv1a64), p->fnv1a64);
    w.setAttribute("/", attr(A::kPluginInterfaceVersion),
                   static_cast<std::int64_t>(p->interface_version));
    w.setAttribute("/", attr(A::kPluginCompiler), p->compiler);
  }
  if (sc.kinematic_control) {
    w.setAttribute("/", attr(A::kKinematicControlSource), sc.kinematic_control_source);
    if (sc.kinematic_control_source != "inline")
      writeOutputStrings(w, OutputDataset::kKinematicControlFile,
                         {readText(sc.kinematic_control_source)});
  }
  const IntegratorConfig& ic = sc.integrator;
  w.setAttribute("/", attr(A::kIntegrator), ic.method);
  for (const auto& [name, value] : app::integratorRegistry().at(ic.method).attributes(ic))
    w.setAttribute("/", name, value);
  w.setAttribute("/", attr(A::kControlTiming),
                 sc.control_timing.sampled ? "sampled" : "continuous");
  if (sc.control_timing.sampled)
    w.setAttribute("/", attr(A::kControlRate), sc.control_timing.rate_hz);
  w.setAttribute("/", attr(A::kOutputRate), sc.output.rate_hz);
}

/// Each plug-in task's library, on its group next to its type and components (the groups exist
/// once the recorder has declared its datasets).
void writeTaskPluginProvenance(Hdf5Writer& w, const Scenario& sc) {
  if (sc.kinematic_control)
    for (const TaskSpec& t : sc.kinematic_control->tasks)
      if (const VelocityLawPluginRecord* p = app::taskPluginRecord(t)) {
        const std::string group = outputPath(OutputGroup::kTask, t.name);
        w.setAttribute(group, attr(A::kTaskPluginName), p->name);
        w.setAttribute(group, attr(A::kTaskPluginLibrary), p->library);
        w.setAttribute(group, attr(A::kTaskPluginLibraryFnv1a64), p->fnv1a64);
        w.setAttribute(group, attr(A::kTaskPluginInterfaceVersion),
                       static_cast<std::int64_t>(p->interface_version));
        w.setAttribute(group, attr(A::kTaskPluginCompiler), p->compiler);
      }
}

std::string signalName(int signo) {
  switch (signo) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    case SIGHUP:
      return "SIGHUP";
  }
  return "signal " + std::to_string(signo);
}

void writeOutcome(Hdf5Writer& w, const RunResult& r, const IntegratorStats& st, double duration_s,
                  const RunOptions& opt) {
  w.setAttribute("/", attr(A::kStatus), toString(r.status));
  if (r.status == RunStatus::kInterrupted && opt.interrupt_signal && opt.interrupt_signal->load())
    w.setAttribute("/", attr(A::kInterruptSignal), signalName(opt.interrupt_signal->load()));
  w.setAttribute("/", attr(A::kStatusMessage), r.message);
  w.setAttribute("/", attr(A::kEndTime), r.end_time_s);
  w.setAttribute("/", attr(A::kSamples), static_cast<std::int64_t>(r.samples));
  w.setAttribute("/", attr(A::kWallTime), r.wall_time_s);
  w.setAttribute("/", attr(A::kCpuTime), r.cpu_time_s);
  w.setAttribute("/", attr(A::kRealTimeFactor),
                 r.wall_time_s > 0.0 ? (r.end_time_s) / r.wall_time_s : 0.0);
  w.setAttribute("/", attr(A::kDuration), duration_s);
  w.setAttribute("/", attr(A::kIntegratorSteps), static_cast<std::int64_t>(st.steps));
  w.setAttribute("/", attr(A::kRhsEvaluations), static_cast<std::int64_t>(st.rhs_evaluations));
  w.setAttribute("/", attr(A::kErrorTestFailures),
                 static_cast<std::int64_t>(st.error_test_failures));
  w.setAttribute("/", attr(A::kNonlinearIterations),
                 static_cast<std::int64_t>(st.nonlinear_iterations));
  w.setAttribute("/", attr(A::kNonlinearConvergenceFailures),
                 static_cast<std::int64_t>(st.nonlinear_convergence_failures));
  w.setAttribute("/", attr(A::kJacobianEvaluations),
                 static_cast<std::int64_t>(st.jacobian_evaluations));
  w.setAttribute("/", attr(A::kIntegratorResets), static_cast<std::int64_t>(st.reinitialisations));
  w.setAttribute("/", attr(A::kReachingSubsteps), static_cast<std::int64_t>(st.reaching_substeps));
}

std::string errnoText(int error) {
  return std::strerror(error);
}

/// Every file the run reads, with what it is, for the same-file check.
std::vector<std::pair<std::string, std::string>> inputFiles(const Scenario& sc) {
  std::vector<std::pair<std::string, std::string>> files{{sc.source_file, "the scenario"}};
  const auto add = [&](const std::string& source, const char* what) {
    if (!source.empty() && source != "inline") files.emplace_back(source, what);
  };
  add(sc.robot_source, "the robot file");
  add(sc.controller_robot_source, "the controller's robot file");
  add(sc.controller_source, "the controller file");
  add(sc.kinematic_control_source, "the kinematic-control file");
  return files;
}

}  // namespace

std::string nameWithControllerOverride(const std::string& name,
                                       const std::vector<ScenarioOverride>& overrides,
                                       const std::string& type_name) {
  std::string controller;
  for (const ScenarioOverride& o : overrides) {
    if (o.key_path == "controller") {
      const std::string& v = o.value;
      const bool file = !v.empty() && v.find_first_of("{}:\n") == std::string::npos;
      controller = file ? fs::path(v).stem().string() : type_name;
    } else if (o.key_path == "controller.type") {
      controller = type_name;
    }
  }
  return controller.empty() ? name : name + " [controller=" + controller + "]";
}


void prepareOutputPath(const Scenario& sc, const std::string& path) {
  if (path.empty()) throw OutputError("the output path is empty");
  struct stat out {};
  if (::stat(path.c_str(), &out) == 0) {
    if (S_ISDIR(out.st_mode)) throw OutputError("the output " + path + " is a directory");
    if (!S_ISREG(out.st_mode))
      throw OutputError("the output " + path +
                        " exists and is not a regular file (a device, FIFO or socket); "
                        "refusing to replace it");
    for (const auto& [file, what] : inputFiles(sc)) {
      struct stat in {};
      if (::stat(file.c_str(), &in) == 0 && in.st_dev == out.st_dev && in.st_ino == out.st_ino)
        throw OutputError("the output " + path + " is " + what + " (" + file +
                          "); refusing to overwrite an input of the run");
    }
  } else if (const int error = errno; error != ENOENT) {
    throw OutputError("cannot use the output path " + path + ": " + errnoText(error));
  }
  // The directory is created if needed (before the run, so a failure costs nothing).
  const fs::path parent = fs::path(path).parent_path();
  const std::string dir = parent.empty() ? "." : parent.string();
  std::error_code ec;
  if (!parent.empty() && !fs::exists(parent, ec)) {
    fs::create_directories(parent, ec);
    if (ec) throw OutputError("cannot create the output directory " + dir + ": " + ec.message());
  }
  struct stat d {};
  if (::stat(dir.c_str(), &d) != 0) {
    const int error = errno;  // the message's allocations may change errno
    throw OutputError("cannot use the output directory " + dir + ": " + errnoText(error));
  }
  if (!S_ISDIR(d.st_mode)) throw OutputError("the output's parent " + dir + " is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    const int error = errno;
    throw OutputError("cannot write to the output directory " + dir + ": " + errnoText(error));
  }
}

ScenarioRunResult runScenario(const Scenario& sc, const RunOptions& opt) {
  ScenarioRunResult out;
  if (sc.controller == ControllerType::kDynamic && !sc.dynamic_control.law)
    throw InputError(sc.source_file, "controller.type", 0,
                     "controller type python: the law is written in Python and runs in-process "
                     "from the Python package, aiauv.run(scenario, velocity_law=...) "
                     "(docs/python.md); aiauv-sim cannot run it");
  out.output_path = opt.output_path.empty() ? sc.output.path : opt.output_path;
  prepareOutputPath(sc, out.output_path);  // before any work: refused outputs cost nothing

  const RobotModel plant(sc.robot);
  const RobotModel controller_model(sc.controller_robot);
  std::unique_ptr<ControlSystem> control =
      app::controllerRegistry().at(sc.controller_name).make(sc, plant, controller_model);
  ClosedLoop loop(plant, *control, sc.plant_options);
  std::unique_ptr<Integrator> integrator = makeIntegrator(sc.integrator, loop);
  out.integrator = integrator->name();
  const fs::path final_path(out.output_path);
  // Same directory as the final file, so the closing rename is atomic; a file with this name
  // is never mistaken for a finished run, and the PID keeps concurrent runs apart.
  const std::string tmp_path =
      out.output_path + ".tmp-" + std::to_string(static_cast<long>(::getpid()));

  try {
    Hdf5Writer writer(tmp_path, sc.output.chunk_samples, sc.output.compression);
    writeProvenance(writer, sc, opt);
    writer.setAttribute("/", attr(A::kStatus), "running");
    RecorderOptions recorder_options;
    recorder_options.links = sc.output.links;
    // A different controller model (by content, not by file name): record the tasks' true
    // values too (what the plant does, not what the controller believes).
    if (sc.kinematic_control && !sameModelContent(sc.controller_robot, sc.robot))
      recorder_options.plant_tasks = sc.kinematic_control->tasks;
    Recorder recorder(plant, *control, writer, recorder_options);
    recorder.declare();
    writeTaskPluginProvenance(writer, sc);
    writer.flush();  // a readable temporary file from the start (a killed run leaves one)

    RunSettings rs;
    rs.duration_s = sc.duration_s;
    rs.output_rate_hz = sc.output.rate_hz;
    rs.sampled_control = sc.control_timing.sampled;
    rs.control_rate_hz = sc.control_timing.rate_hz;
    rs.quaternion_tolerance = sc.integrator.quaternion_tolerance;
    rs.divergence = sc.divergence;
    rs.divergence.check_commands = sc.controller != ControllerType::kOpenLoop;
    out.run = runClosedLoop(loop, *integrator, recorder, sc.initial_state, rs, opt.interrupt,
                            opt.progress);
    out.stats = integrator->stats();
    writeOutcome(writer, out.run, out.stats, sc.duration_s, opt);
    writer.close();
  } catch (const std::runtime_error& e) {
    // A sink's write error or the writer's own (create, close): nothing under the final name, a
    // file that could not be written completely is no result. Anything else goes on unchanged.
    std::error_code ignored;
    fs::remove(tmp_path, ignored);
    if (dynamic_cast<const RecordSinkError*>(&e) || dynamic_cast<const Hdf5Error*>(&e))
      throw OutputError(std::string(e.what()) + " (output " + out.output_path + ")");
    throw;
  } catch (...) {
    std::error_code ignored;
    fs::remove(tmp_path, ignored);
    throw;
  }
  std::error_code ec;
  fs::rename(tmp_path, final_path, ec);  // rename(2): atomic, replaces an existing file
  if (ec) {
    const std::string reason = ec.message();  // before remove() reuses ec
    std::error_code ignored;
    fs::remove(tmp_path, ignored);
    throw OutputError("cannot move the output to " + out.output_path + ": " + reason);
  }
  return out;
}

}  // namespace aiauv
