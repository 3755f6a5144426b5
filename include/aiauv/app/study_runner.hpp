#pragma once
// Runs the cases of a planned study (app/study.hpp) on N worker processes, each
// `aiauv-sim run CASE.yaml -o OUT.h5 -q --label case_NNNN` (fork and exec of the given
// executable), keeps the manifest (DIR/manifest.csv) consistent after every case, skips cases
// whose output already says completed or failed (resume), and stops cleanly on a signal: the
// running children get it, finish their files as interrupted, and the manifest says so.
// collectStudy gathers the per-case metrics of a study directory into one CSV.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "aiauv/app/study.hpp"

namespace aiauv {

/// A case as the manifest knows it.
struct CaseStatus {
  std::string status = "planned";  ///< planned, completed, failed, interrupted, skipped-*
  double wall_time_s = 0.0;
  std::string message;  ///< why it failed (the run's status_message or its last log line)
  bool resumed = false;  ///< found done on disk, not run now
};

struct StudyProgress {
  std::size_t total = 0, done = 0, completed = 0, failed = 0, running = 0, resumed = 0;
  double elapsed_s = 0.0;
  const PlannedCase* last = nullptr;  ///< the case that just ended (nullptr: a periodic update)
  const CaseStatus* last_status = nullptr;
};

struct StudyRunOptions {
  int jobs = 1;
  std::string executable;  ///< the aiauv-sim binary run for each case
  /// Set (to the signal number) by the caller's signal handler: stop, forward it to children.
  const std::atomic<int>* stop_signal = nullptr;
  /// Incremented by the handler on every signal: each one is forwarded (a second kills the
  /// cases at once, as for `run`).
  const std::atomic<int>* signal_count = nullptr;
  std::function<void(const StudyProgress&)> progress;
};

struct StudyRunResult {
  std::vector<CaseStatus> cases;  ///< in plan order
  std::size_t completed = 0, failed = 0, interrupted = 0, resumed = 0;
  int signal = 0;  ///< the signal that stopped the study (0 = it ran to the end)
};

/// The status a case's output file holds, or "" when there is none (or it is unreadable).
CaseStatus readCaseStatus(const std::string& output_file);

/// Writes DIR/manifest.csv (through a temporary file and a rename): case, one column per value
/// key (set:KEY), output (relative to DIR), status, wall_time_s, message.
void writeManifest(const StudyPlan& plan, const std::vector<CaseStatus>& cases);

StudyRunResult runStudy(const StudyPlan& plan, const StudyRunOptions& options);

/// DIR/summary.csv from DIR/manifest.csv and the outputs: case, the value columns, status (read
/// from each output; "missing" without one), then every summary metric (docs/cli.md) but the
/// run, file and status columns. Returns the path written. Throws InputError when DIR has no
/// manifest, OutputError when the CSV cannot be written.
std::string collectStudy(const std::string& dir);

}  // namespace aiauv
