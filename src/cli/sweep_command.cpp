// `aiauv-sim sweep STUDY.yaml [-o DIR] [--jobs N]`, `--plan DIR` and `--collect DIR`
// (docs/sweeps.md).
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "aiauv/app/exit_codes.hpp"
#include "aiauv/app/input_guard.hpp"
#include "aiauv/app/study.hpp"
#include "aiauv/app/study_runner.hpp"
#include "cli/authoring.hpp"
#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "cli/timestamp.hpp"

namespace aiauv::cli {
namespace {

std::atomic<int> g_stop_signal{0};
std::atomic<int> g_signal_count{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void onSweepSignal(int signo) {
  g_stop_signal.store(signo);
  g_signal_count.fetch_add(1);
}

/// No SA_RESTART: the wait for a worker returns, and the study forwards the signal at once.
void setSweepHandlers(void (*handler)(int)) {
  for (int s : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction action {};
    action.sa_handler = handler;
    sigemptyset(&action.sa_mask);
    ::sigaction(s, &action, nullptr);
  }
}

struct SweepCliOptions {
  std::string study;
  std::string output;
  std::string plan_dir;
  std::string collect_dir;
  int jobs = 0;
  int samples = 0;
  double progress_interval_s = 10.0;
  double read_timeout_s = kDefaultReadTimeoutS;
};

std::string selfExecutable() {
  std::error_code ec;
  const auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("/proc/self/exe") : p.string();
}


/// One line for the whole study: redrawn on a terminal, a line per finished case in logs.
void printProgress(const std::string& name, bool tty, const StudyProgress& p) {
  const double rate = p.elapsed_s > 0.0 ? static_cast<double>(p.done - p.resumed) / p.elapsed_s : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(p.total - p.done) / rate : 0.0;
  if (tty) {
    std::fprintf(stderr, "\r%s: %zu/%zu cases, %zu completed, %zu failed, %zu running, %.0f s, ETA %.0f s ",
                 name.c_str(), p.done, p.total, p.completed, p.failed, p.running, p.elapsed_s, eta);
    if (p.done == p.total) std::fprintf(stderr, "\n");
  } else if (p.last) {
    std::fprintf(stderr, "%s %s [%zu/%zu] %s %s (%.1f s), %zu failed, ETA %.0f s\n", name.c_str(),
                 utcTimestamp().c_str(), p.done, p.total, p.last->spec.name.c_str(),
                 p.last_status->status.c_str(), p.last_status->wall_time_s, p.failed, eta);
  } else if (p.resumed > 0) {
    std::fprintf(stderr, "%s %s resuming: %zu of %zu cases already done\n", name.c_str(),
                 utcTimestamp().c_str(), p.resumed, p.total);
  }
  std::fflush(stderr);
}

int collect(const std::string& dir, double read_timeout_s) {
  const std::string path = collectStudy(dir, read_timeout_s, &g_stop_signal);
  std::fprintf(stderr, "collected: %s\n", path.c_str());
  return exit_code::kOk;
}

/// Handlers on for the life of a command: planning and collecting stop at a signal too.
struct SweepSignals {
  SweepSignals() {
    g_stop_signal.store(0);
    g_signal_count.store(0);
    setSweepHandlers(onSweepSignal);
  }
  ~SweepSignals() { setSweepHandlers(SIG_DFL); }
};

/// The command: --collect, --plan or a local run. Returns the exit status.
int sweep(const SweepCliOptions& o) {
  if (!o.collect_dir.empty()) {
    if (!o.study.empty() || !o.plan_dir.empty()) {
      std::cerr << "error: --collect takes a study directory only, not a study file or --plan\n";
      return exit_code::kUsage;
    }
    return collect(o.collect_dir, o.read_timeout_s);
  }
  if (o.study.empty()) {
    std::cerr << "error: sweep needs a study file (or --collect DIR)\n";
    return exit_code::kUsage;
  }
  // A study has `axes`; a scenario, robot or state file given instead is named as what it is.
  if (const InputPeek peek = peekInput(o.study);
      peek.kind && std::find(peek.keys.begin(), peek.keys.end(), "axes") == peek.keys.end())
    throw InputError(o.study, "", 0,
                     std::string("a ") + toString(*peek.kind) +
                         " file: `sweep` takes a study (a base scenario and axes, "
                         "docs/sweeps.md); `run` runs a scenario");
  Study study = loadStudy(o.study);
  if (o.samples > 0) {
    const bool random = std::any_of(study.axes.begin(), study.axes.end(),
                                    [](const StudyAxis& a) { return a.random(); });
    if (!random && o.samples > 1) {
      std::cerr << "error: --samples: " << o.study << " has no random axis\n";
      return exit_code::kUsage;
    }
    study.samples = o.samples;
  }
  const std::string exe = selfExecutable();
  if (!o.plan_dir.empty()) {
    const StudyPlan plan = planStudy(study, o.plan_dir, exe, &g_stop_signal);
    writeManifest(plan, std::vector<CaseStatus>(plan.cases.size()));
    std::fprintf(stderr, "%s: %zu cases planned in %s (job list: %s/jobs.txt)\n",
                 study.name.c_str(), plan.cases.size(), plan.dir.c_str(), plan.dir.c_str());
    return exit_code::kOk;
  }
  const std::string dir = o.output.empty() ? "results/" + study.name : o.output;
  const StudyPlan plan = planStudy(study, dir, exe, &g_stop_signal);
  StudyRunOptions ro;
  ro.jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ro.executable = exe;
  ro.stop_signal = &g_stop_signal;
  ro.signal_count = &g_signal_count;
  ro.read_timeout_s = o.read_timeout_s;
  const bool tty = ::isatty(STDERR_FILENO) == 1;
  ro.progress = [name = study.name, tty](const StudyProgress& p) { printProgress(name, tty, p); };
  const StudyRunResult r = runStudy(plan, ro);
  // The summary is collected whatever stopped the study (a second signal ends collecting).
  g_stop_signal.store(0);
  const std::string summary = collectStudy(plan.dir, o.read_timeout_s, &g_stop_signal);
  std::fprintf(stderr, "%s: %zu completed, %zu failed, %zu not run (%zu from an earlier run) -> %s\n",
               study.name.c_str(), r.completed, r.failed, r.interrupted, r.resumed,
               summary.c_str());
  for (std::size_t i = 0; i < r.cases.size(); ++i)
    if (r.cases[i].status == "failed")
      std::fprintf(stderr, "  failed: %s: %s (log: %s)\n", plan.cases[i].spec.name.c_str(),
                   r.cases[i].message.c_str(), plan.cases[i].log_file.c_str());
  if (r.signal != 0) return 128 + r.signal;
  return r.failed > 0 ? exit_code::kRunFailed : exit_code::kOk;
}

}  // namespace

void registerSweep(CLI::App& app, int& exit_status) {
  auto opts = std::make_shared<SweepCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a study (a base scenario and axes of values) as numbered cases");
  cmd->add_option("study", opts->study, "Study file (YAML, docs/sweeps.md)");
  cmd->add_option("-o,--output", opts->output,
                  "Study directory: cases/, runs/, logs/, manifest.csv, summary.csv "
                  "(default results/<study name>)");
  cmd->add_option("-j,--jobs", opts->jobs, "Worker processes (default: the number of cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--samples", opts->samples,
                  "Random draws per grid point instead of the study's samples (a quicker look: "
                  "sample k is the same draw either way)")
      ->check(CLI::Range(1, 10000000));
  cmd->add_option("--plan", opts->plan_dir,
                  "Only write the cases and the job list (DIR/jobs.txt) into DIR, for GNU "
                  "parallel or a Slurm array");
  cmd->add_option("--collect", opts->collect_dir,
                  "Gather the cases' metrics and statuses of study directory DIR into "
                  "DIR/summary.csv");
  cmd->add_option("--read-timeout-s", opts->read_timeout_s,
                  "Give up on an output whose reading (resume, --collect) takes longer than "
                  "this, s (0 = never; default 60)")
      ->check(readTimeoutSeconds());
  cmd->callback([opts, &exit_status]() {
    const SweepSignals signals;
    try {
      exit_status = sweep(*opts);
    } catch (const StudyInterrupted& e) {
      std::fprintf(stderr, "%s: stopped by %s\n",
                   opts->study.empty() ? opts->collect_dir.c_str() : opts->study.c_str(),
                   signalName(e.signal).c_str());
      exit_status = 128 + e.signal;
    }
  });
}

}  // namespace aiauv::cli
