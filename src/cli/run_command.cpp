// `aiauv-sim run SCENARIO.yaml` and `aiauv-sim validate SCENARIO.yaml`.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>

#include "aiauv/app/exit_codes.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/io/input_error.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/io/state_loader.hpp"
#include "aiauv/model/robot_model.hpp"
#include "cli/authoring.hpp"
#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "cli/timestamp.hpp"
#include "io/input_file.hpp"

namespace aiauv::cli {
namespace {

// Lock-free atomics: the only things a signal handler may touch.
std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};

extern "C" void onStopSignal(int signo) {
  int none = 0;
  g_signal.compare_exchange_strong(none, signo);
  g_interrupted.store(true);
  // The run stops at its next step; a second signal (any of them) ends the process at once,
  // the default way, leaving the temporary file as of its last flush.
  for (int s : kStopSignals)
    std::signal(s, SIG_DFL);
}

void setStopHandlers(void (*handler)(int)) {
  for (int s : kStopSignals) {
    struct sigaction action {};
    action.sa_handler = handler;
    sigemptyset(&action.sa_mask);
    ::sigaction(s, &action, nullptr);
  }
}

/// 128 + the signal number, as a shell reports a process killed by it.
int interruptedExitCode() {
  const int signo = g_signal.load();
  return signo > 0 ? 128 + signo : exit_code::kInterrupted;
}

struct RunCliOptions {
  std::string scenario;
  std::vector<std::string> sets;
  std::string output;
  std::string label;            ///< run: the run's name (default: runName)
  std::string robot;            ///< validate: the robot a state file is checked against
  bool quiet = false;           ///< run: no progress output
  bool print_resolved = false;  ///< validate --print: the resolved scenario on stdout
  double progress_interval_s = 10.0;
};

/// Progress on stderr: a redrawn bar on a terminal, plain periodic lines otherwise (logs).
class ProgressPrinter {
 public:
  ProgressPrinter(bool tty, double interval_s, std::string label)
      : tty_(tty), interval_s_(interval_s), label_(std::move(label)) {}

  void operator()(double t, double t_end) {
    const auto now = std::chrono::steady_clock::now();
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double since = std::chrono::duration<double>(now - last_).count();
    const bool done = t >= t_end;
    if (!done && since < (tty_ ? 0.2 : interval_s_)) return;
    last_ = now;
    const double frac = t_end > 0.0 ? t / t_end : 1.0;
    const double rtf = wall > 0.0 ? t / wall : 0.0;
    const double eta = rtf > 0.0 ? (t_end - t) / rtf : 0.0;
    if (tty_) {
      const int width = 30, filled = static_cast<int>(frac * width);
      std::fprintf(stderr, "\r[%.*s%*s] %5.1f%%  t = %.2f / %.2f s  %.2fx real time  ETA %.0f s ",
                   filled, "##############################", width - filled, "", 100.0 * frac, t,
                   t_end, rtf, eta);
      if (done) std::fprintf(stderr, "\n");
    } else {
      // Logs of parallel runs are told apart by the label and ordered by the time stamp.
      std::fprintf(stderr,
                   "%s %s progress: t = %.3f / %.3f s (%.1f%%), %.2fx real time, ETA %.0f s\n",
                   label_.c_str(), utcTimestamp().c_str(), t, t_end, 100.0 * frac, rtf, eta);
    }
    std::fflush(stderr);
  }

 private:
  bool tty_;
  double interval_s_;
  std::string label_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
};

std::vector<ScenarioOverride> parseOverrides(const std::vector<std::string>& sets) {
  std::vector<ScenarioOverride> out;
  for (const std::string& s : sets)
    out.push_back(parseOverride(s));
  return out;
}

/// Files found only in the build's own configs/ are announced: a copy of the repository (or
/// a scenario elsewhere) would otherwise read them silently (docs/scenario.md, "Config files").
void announceFallbacks(const Scenario& sc) {
  for (const ConfigResolution& r : sc.resolved_files)
    if (r.fallback)
      std::fprintf(stderr, "note: %s: '%s' found in the build's configs/: %s\n", r.key.c_str(),
                   r.reference.c_str(), r.path.c_str());
}

/// The name a run is shown by: the label if given, else the scenario's name with the
/// controller an override chose (nameWithControllerOverride).
std::string runName(const Scenario& sc, const std::vector<ScenarioOverride>& overrides,
                    const std::string& label) {
  if (!label.empty()) return label;
  return nameWithControllerOverride(sc.name, overrides, sc.controller_name);
}

/// The rank of the plant's thrusters at the initial state, once per run or validate, when the
/// scenario drives the plant through them: information, not an error (the straight Eelume of
/// the paper cannot roll, and bends later).
void warnThrusterRank(const Scenario& sc) {
  if (!usesThrusters(sc)) return;
  const RobotModel plant(sc.robot);
  const std::string w =
      thrusterRankWarning(plant, sc.initial_state.config, robotOrigin(sc), "the initial state");
  if (!w.empty()) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

std::string joinCommandLine(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i)
    s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

}  // namespace

void registerRun(CLI::App& app, int& exit_status, int argc, char** argv) {
  auto opts = std::make_shared<RunCliOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Simulate a scenario and write one HDF5 file");
  cmd->add_option("scenario", opts->scenario, "Scenario file (YAML, docs/scenario.md)")->required();
  cmd->add_option("--set", opts->sets,
                  "Override a scenario value, e.g. --set integrator.rtol=1e-8 (repeatable)")
      ->type_name("KEY=VALUE");
  cmd->add_option("-o,--output", opts->output, "Output file (overrides output.path)");
  cmd->add_flag("-q,--quiet", opts->quiet, "No progress output");
  cmd->add_option("--label", opts->label,
                  "The run's name in progress lines, the output file (run_name) and summary "
                  "(default: the scenario's name, with an overridden controller)");
  cmd->add_option("--progress-interval", opts->progress_interval_s,
                  "Seconds between progress lines when stderr is not a terminal")
      ->check(finiteAtLeast(0.0, true));
  const std::string command_line = joinCommandLine(argc, argv);
  cmd->callback([opts, &exit_status, command_line]() {
    expectKind(opts->scenario, InputKind::kScenario,
               "`run` takes a scenario (docs/scenario.md); `validate` checks robot and state "
               "files, `inspect` shows a robot");
    const std::vector<ScenarioOverride> overrides = parseOverrides(opts->sets);
    const Scenario scenario = loadScenario(opts->scenario, overrides);
    if (!opts->quiet) {
      announceFallbacks(scenario);
      warnThrusterRank(scenario);
    }
    const std::string name = runName(scenario, overrides, opts->label);
    RunOptions ro;
    ro.run_name = name;
    ro.output_path = opts->output;
    ro.command_line = command_line;
    ro.overrides = opts->sets;
    ro.interrupt = &g_interrupted;
    ro.interrupt_signal = &g_signal;
    auto printer = std::make_shared<ProgressPrinter>(::isatty(STDERR_FILENO) == 1,
                                                     opts->progress_interval_s, name);
    if (!opts->quiet) ro.progress = [printer](double t, double t_end) { (*printer)(t, t_end); };
    setStopHandlers(onStopSignal);
    const ScenarioRunResult r = runScenario(scenario, ro);
    setStopHandlers(SIG_DFL);
    const RunResult& run = r.run;
    if (!opts->quiet || run.status != RunStatus::kCompleted) {
      std::fprintf(stderr,
                   "%s: %s at t = %.4f s, %ld samples, %.2f s wall (%.2fx real time), "
                   "%.2f s CPU, %s: %ld steps, %ld RHS evaluations -> %s\n",
                   name.c_str(), toString(run.status), run.end_time_s, run.samples, run.wall_time_s,
                   run.wall_time_s > 0 ? run.end_time_s / run.wall_time_s : 0.0, run.cpu_time_s,
                   r.integrator.c_str(), r.stats.steps, r.stats.rhs_evaluations,
                   r.output_path.c_str());
      if (!run.message.empty()) std::fprintf(stderr, "  %s\n", run.message.c_str());
    }
    switch (run.status) {
      case RunStatus::kCompleted:
        exit_status = exit_code::kOk;
        break;
      case RunStatus::kFailed:
        exit_status = run.internal_error ? exit_code::kInternalError : exit_code::kRunFailed;
        break;
      case RunStatus::kInterrupted:
        exit_status = interruptedExitCode();
        break;
    }
  });
}

void registerValidate(CLI::App& app, int& exit_status) {
  auto opts = std::make_shared<RunCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "validate", "Check a scenario, robot or state file without running anything");
  cmd->add_option("file", opts->scenario,
                  "Scenario, robot or state file (YAML; the kind is told by its keys)")
      ->required();
  cmd->add_option("--set", opts->sets, "Override a scenario value (repeatable)")
      ->type_name("KEY=VALUE");
  cmd->add_option("--robot", opts->robot, "State files: the robot to check the state against");
  cmd->add_flag("--print", opts->print_resolved, "Print the resolved scenario (after --set)");
  cmd->callback([opts, &exit_status]() {
    // A scenario is read from the path as given, as `run` reads it; robot and state files are
    // also found like a scenario's references, as `inspect` finds them.
    ResolvedInput input{opts->scenario, kAsGiven, false};
    if (!io::entryExists(opts->scenario)) {
      const ConfigSearch found = searchConfigPath(opts->scenario, "");
      if (!found.path.empty()) input = {found.path, found.origin, found.fallback};
    }
    const InputKind kind = inputKind(input.path);
    if (kind == InputKind::kScenario && input.origin != kAsGiven)
      throw InputError(opts->scenario, "", 0,
                       "file not found (a scenario is read from the path as given, as `run` "
                       "reads it; there is one at " + input.path + ")");
    if (kind != InputKind::kScenario && (!opts->sets.empty() || opts->print_resolved))
      throw InputError(
          opts->scenario, "", 0,
          std::string("a ") + toString(kind) + " file: --set and --print apply to scenarios");
    if (kind != InputKind::kState && !opts->robot.empty())
      throw InputError(
          opts->scenario, "", 0,
          std::string("a ") + toString(kind) + " file: --robot applies to state files");
    if (input.origin != kAsGiven)
      std::fprintf(stderr, "note: '%s' found in %s: %s\n", opts->scenario.c_str(),
                   input.origin.c_str(), input.path.c_str());
    if (kind == InputKind::kRobot) {
      const RobotModel model = loadRobotModel(input.path);
      std::fprintf(stdout, "%s: valid robot (%s: %d links, %d joints, %d thrusters)\n",
                   opts->scenario.c_str(), model.name().c_str(), model.numLinks(),
                   model.numJoints(), model.numThrusters());
      const std::string w =
          thrusterRankWarning(model, PlantState::zero(model).config, input.path, "the rest pose");
      if (!w.empty()) std::fprintf(stderr, "warning: %s\n", w.c_str());
      exit_status = exit_code::kOk;
      return;
    }
    if (kind == InputKind::kState) {
      if (opts->robot.empty())
        throw InputError(opts->scenario, "", 0,
                         "a state file: its sizes depend on the robot, give it with --robot "
                         "ROBOT.yaml");
      const ResolvedInput robot = resolveInput(opts->robot, "robot");
      const RobotModel model = loadRobotModel(robot.path);
      loadPlantState(input.path, model);
      std::fprintf(stdout, "%s: valid state (for robot %s: %d joints)\n", opts->scenario.c_str(),
                   model.name().c_str(), model.numJoints());
      exit_status = exit_code::kOk;
      return;
    }
    const Scenario sc = loadScenario(opts->scenario, parseOverrides(opts->sets));
    const RobotModel plant(sc.robot);
    std::fprintf(stdout,
                 "%s: valid scenario (robot %s: %d links, %d joints, %d thrusters; %.3f s)\n",
                 opts->scenario.c_str(), plant.name().c_str(), plant.numLinks(), plant.numJoints(),
                 plant.numThrusters(), sc.duration_s);
    for (const ConfigResolution& r : sc.resolved_files)
      std::fprintf(stdout, "  %s: %s -> %s (%s)\n", r.key.c_str(), r.reference.c_str(),
                   r.path.c_str(), r.origin.c_str());
    announceFallbacks(sc);
    warnThrusterRank(sc);
    if (opts->print_resolved) std::fputs(sc.resolved_yaml.c_str(), stdout);
    exit_status = exit_code::kOk;
  });
}

}  // namespace aiauv::cli
