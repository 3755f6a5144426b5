#pragma once
// Runs the cases of a planned study (app/study.hpp) on N worker processes, each
// `aiauv-sim run CASE.yaml -o OUT.h5 -q --label case_NNNN` (fork and exec of the given
// executable, killed by the kernel if the sweep dies), writes the manifest (DIR/manifest.csv)
// when it starts and ends and appends one line per case start and end to DIR/journal.csv (cost
// linear in the study), keeps cases whose output is a valid completed or failed run (resume;
// read in a child process under a deadline, app/input_guard.hpp), and stops cleanly on a
// signal or a write error: the running children get SIGTERM, finish their files as
// interrupted, are reaped, and the manifest says so. collectStudy gathers the per-case metrics
// of a study directory into one CSV.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "aiauv/app/input_guard.hpp"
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
  /// Deadline of reading one output (resume), s; 0 = none.
  double read_timeout_s = kDefaultReadTimeoutS;
};

struct StudyRunResult {
  std::vector<CaseStatus> cases;  ///< in plan order
  std::size_t completed = 0, failed = 0, interrupted = 0, resumed = 0;
  int signal = 0;  ///< the signal that stopped the study (0 = it ran to the end)
};

/// The status a case's output file holds, after the checks of resume: a regular file, readable
/// as a run output (summary's metrics can be computed, /time finite and increasing), and with
/// `expected_samples` samples when completed (at most that many when failed; a negative
/// expectation skips the count). Status "" (and the reason in message) when there is no valid
/// output. Reads the file in this process: call it through runIsolated.
CaseStatus readCaseStatus(const std::string& output_file, long expected_samples = -1);

/// Writes DIR/manifest.csv (through a temporary file and a rename): case, one column per value
/// key (set:KEY), output (relative to DIR), status, wall_time_s, message.
void writeManifest(const StudyPlan& plan, const std::vector<CaseStatus>& cases);

StudyRunResult runStudy(const StudyPlan& plan, const StudyRunOptions& options);

/// DIR/summary.csv from DIR/manifest.csv and the outputs: case, the value columns, status (read
/// from each output; "missing" without one), then every summary metric (docs/cli.md) but the
/// run, file and status columns. Returns the path written. Throws InputError when DIR has no
/// manifest, OutputError when the CSV cannot be written.
std::string collectStudy(const std::string& dir, double read_timeout_s = kDefaultReadTimeoutS,
                         const std::atomic<int>* stop_signal = nullptr);

}  // namespace aiauv
