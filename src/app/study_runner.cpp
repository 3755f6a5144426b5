#include "aiauv/app/study_runner.hpp"
#include "app/text_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "aiauv/analysis/run_metrics.hpp"
#include "aiauv/analysis/summary_table.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/system/output_layout.hpp"

namespace aiauv {
namespace fs = std::filesystem;

namespace {

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

/// RFC 4180 rows (quoted fields may hold commas, quotes and line breaks).
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
      continue;
    }
    any = true;
    if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
    } else if (c == '\n') {
      row.push_back(field);
      rows.push_back(row);
      row.clear();
      field.clear();
      any = false;
    } else if (c != '\r') {
      field += c;
    }
  }
  if (any) {
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

std::string lastLine(const std::string& path) {
  std::ifstream in(path);
  std::string line, last;
  while (std::getline(in, line))
    if (!line.empty()) last = line;
  return last;
}

std::string relativeTo(const std::string& path, const std::string& dir) {
  return fs::path(path).lexically_relative(dir).string();
}


/// Starts one case: its own process group (a Ctrl-C on the terminal reaches the study, which
/// forwards it once), stdout and stderr to the case's log.
pid_t startCase(const PlannedCase& c, const std::string& executable) {
  const std::vector<std::string> args = caseCommand(c, executable);
  std::vector<char*> argv;
  for (const std::string& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int log = ::open(c.log_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log < 0) throw OutputError(c.log_file + ": cannot create the log file");
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log);
    throw OutputError("cannot start a worker process (fork failed)");
  }
  if (pid == 0) {
    // No worker outlives the sweep, even one killed by SIGKILL: the kernel kills it then (the
    // check after the call closes the window in which the sweep died before it).
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    ::setpgid(0, 0);
    ::dup2(log, STDOUT_FILENO);
    ::dup2(log, STDERR_FILENO);
    ::execv(argv[0], argv.data());
    const char msg[] = "error: cannot execute the aiauv-sim binary\n";
    (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
    ::_exit(127);
  }
  ::close(log);
  return pid;
}

}  // namespace

CaseStatus readCaseStatus(const std::string& output_file, long expected_samples) {
  CaseStatus s;
  s.status = "";
  std::error_code ec;
  if (!fs::exists(output_file, ec)) return s;
  try {
    if (const std::string why = inputFileProblem(output_file, kMaxRunFileBytes); !why.empty())
      throw std::runtime_error(why);
    const Hdf5Reader r(output_file);
    std::string status;
    const char* status_name = outputAttributeName(OutputAttribute::kStatus);
    const char* message_name = outputAttributeName(OutputAttribute::kStatusMessage);
    const char* wall_name = outputAttributeName(OutputAttribute::kWallTime);
    if (r.hasAttribute("/", status_name)) status = r.readStringAttribute("/", status_name);
    if (r.hasAttribute("/", message_name)) s.message = r.readStringAttribute("/", message_name);
    if (r.hasAttribute("/", wall_name)) s.wall_time_s = r.readDoubleAttribute("/", wall_name);
    if (!status.empty()) {
      // Kept only as a run `summary` can read: the datasets there, /time finite and increasing.
      static_cast<void>(computeRunMetrics(r, MetricsOptions{}));
      const long samples = static_cast<long>(r.shape(outputPath(OutputDataset::kTime)).front());
      // A readable run of another length is not this case's result (a file copied over it, a
      // changed duration): "invalid", with the reason, so that resume runs it again and
      // --collect does not tabulate it.
      if (expected_samples >= 0 && status == "completed" && samples != expected_samples) {
        s.status = "invalid";
        s.message = "a completed run with " + std::to_string(samples) + " samples, expected " +
                    std::to_string(expected_samples);
        return s;
      }
      if (expected_samples >= 0 && status == "failed" && samples > expected_samples) {
        s.status = "invalid";
        s.message = std::to_string(samples) + " samples, more than the " +
                    std::to_string(expected_samples) + " of the case";
        return s;
      }
    }
    s.status = status;
  } catch (const std::exception& e) {
    s.status = "";
    s.message = e.what();
  }
  return s;
}

namespace {

/// One line of a CaseStatus through a pipe: status, wall time, message.
std::string encodeStatus(const CaseStatus& s) {
  char wall[40];
  std::snprintf(wall, sizeof wall, "%.17g", s.wall_time_s);
  return s.status + "\n" + wall + "\n" + s.message;
}
CaseStatus decodeStatus(const IsolatedItem& item) {
  CaseStatus s;
  s.status = "";
  if (!item.ok) {
    s.message = item.error;
    return s;
  }
  const std::size_t a = item.text.find('\n'), b = item.text.find('\n', a + 1);
  if (a == std::string::npos || b == std::string::npos) return s;
  s.status = item.text.substr(0, a);
  s.wall_time_s = std::strtod(item.text.substr(a + 1, b - a - 1).c_str(), nullptr);
  s.message = item.text.substr(b + 1);
  return s;
}

/// The statuses of outputs, each read in a child process under the deadline (a corrupt file
/// can make libhdf5 loop or crash).
std::vector<CaseStatus> readStatusesIsolated(const std::vector<std::string>& files,
                                             const std::vector<long>& expected, double timeout_s,
                                             const std::atomic<int>* stop) {
  const std::vector<IsolatedItem> items = runIsolated(
      files.size(),
      [&](std::size_t i) { return encodeStatus(readCaseStatus(files[i], expected[i])); },
      timeout_s, stop);
  std::vector<CaseStatus> out;
  out.reserve(items.size());
  for (const IsolatedItem& item : items)
    out.push_back(decodeStatus(item));
  return out;
}

/// A worker's end in words: "exit code 3" or "killed by SIGKILL (signal 9)".
std::string endOf(int wstatus) {
  if (WIFSIGNALED(wstatus))
    return "killed by " + signalName(WTERMSIG(wstatus)) + " (signal " +
           std::to_string(WTERMSIG(wstatus)) + ")";
  return "exit code " + std::to_string(WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : -1);
}

/// DIR/journal.csv: one line per case start and end, appended (one write each), so that the
/// state of a study is on disk at any moment for a cost linear in the study.
class Journal {
 public:
  explicit Journal(const std::string& dir) : path_(dir + "/journal.csv") {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd_ < 0) throw OutputError(path_ + ": cannot write: " + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd_, &st) == 0 && st.st_size == 0) append("utc,case,status,wall_time_s,message\n");
  }
  ~Journal() {
    if (fd_ >= 0) ::close(fd_);
  }
  void record(const std::string& name, const CaseStatus& s) {
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.3f", s.wall_time_s);
    const std::time_t now = std::time(nullptr);
    char utc[32];
    std::strftime(utc, sizeof utc, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    append(std::string(utc) + "," + name + "," + s.status + "," + wall + "," +
           csvField(s.message) + "\n");
  }

 private:
  void append(const std::string& line) {
    if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()))
      throw OutputError(path_ + ": cannot write: " + std::strerror(errno));
  }
  std::string path_;
  int fd_ = -1;
};

/// Output files a killed run left under its temporary name (OUT.h5.tmp-PID): the study holds
/// its directory's lock, so no run of it is writing them.
void removeStaleTemporaries(const StudyPlan& plan) {
  std::error_code ec;
  for (fs::directory_iterator it(plan.dir + "/runs", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t tmp = name.find(".h5.tmp-");
    if (name.rfind("case_", 0) == 0 && tmp != std::string::npos &&
        name.find_first_not_of("0123456789", tmp + 8) == std::string::npos &&
        it->symlink_status(ec).type() == fs::file_type::regular) {
      std::error_code ignored;
      fs::remove(it->path(), ignored);
    }
  }
}

}  // namespace

void writeManifest(const StudyPlan& plan, const std::vector<CaseStatus>& cases) {
  std::ostringstream os;
  os << "case";
  // A relative value's factor (1 + x) stands beside its absolute value.
  const auto hasFactor = [&](const std::string& k) {
    return std::find(plan.factor_columns.begin(), plan.factor_columns.end(), k) !=
           plan.factor_columns.end();
  };
  for (const std::string& k : plan.value_columns) {
    os << "," << csvField(overrideColumnName(k));
    if (hasFactor(k)) os << "," << csvField(factorColumnName(k));
  }
  os << ",output,status,wall_time_s,message,expected_samples\n";
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const PlannedCase& c = plan.cases[i];
    os << c.spec.name;
    for (const std::string& k : plan.value_columns) {
      std::string v, factor;
      for (const StudyValue& sv : c.spec.values)
        if (sv.key == k) {
          v = sv.shown;
          factor = sv.factor;
        }
      os << "," << csvField(v);
      if (hasFactor(k)) os << "," << csvField(factor);
    }
    char wall[32];
    std::snprintf(wall, sizeof wall, "%.3f", cases[i].wall_time_s);
    os << "," << csvField(relativeTo(c.output_file, plan.dir)) << "," << cases[i].status << ","
       << wall << "," << csvField(cases[i].message) << "," << c.expected_samples << "\n";
  }
  writeFileAtomically(plan.dir + "/manifest.csv", os.str());
}

StudyRunResult runStudy(const StudyPlan& plan, const StudyRunOptions& options) {
  StudyRunResult result;
  result.cases.resize(plan.cases.size());
  StudyProgress progress;
  progress.total = plan.cases.size();
  const auto start = std::chrono::steady_clock::now();
  const auto report = [&](const PlannedCase* last, const CaseStatus* status) {
    progress.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    progress.last = last;
    progress.last_status = status;
    if (options.progress) options.progress(progress);
  };

  // Resume: an output that is a valid completed or failed run is a result; anything else
  // (missing, unreadable, interrupted, cut short, time reversed) is run again.
  removeStaleTemporaries(plan);
  std::vector<std::size_t> on_disk;
  std::vector<std::string> files;
  std::vector<long> expected;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    std::error_code ec;
    if (fs::symlink_status(plan.cases[i].output_file, ec).type() == fs::file_type::not_found)
      continue;
    on_disk.push_back(i);
    files.push_back(plan.cases[i].output_file);
    expected.push_back(plan.cases[i].expected_samples);
  }
  const std::vector<CaseStatus> found =
      readStatusesIsolated(files, expected, options.read_timeout_s, options.stop_signal);
  std::vector<bool> done(plan.cases.size(), false);
  for (std::size_t k = 0; k < on_disk.size(); ++k) {
    CaseStatus s = found[k];
    if (s.status != "completed" && s.status != "failed") continue;
    s.resumed = true;
    result.cases[on_disk[k]] = s;
    done[on_disk[k]] = true;
    ++progress.done;
    ++progress.resumed;
    ++(s.status == "completed" ? progress.completed : progress.failed);
  }
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < plan.cases.size(); ++i)
    if (!done[i]) pending.push_back(i);
  writeManifest(plan, result.cases);
  Journal journal(plan.dir);
  report(nullptr, nullptr);

  const auto stopSignal = [&] { return options.stop_signal ? options.stop_signal->load() : 0; };
  std::map<pid_t, std::size_t> running;
  std::map<pid_t, std::chrono::steady_clock::time_point> started;
  std::size_t next = 0;
  int forwarded = 0;  // signals forwarded so far
  const auto signalCount = [&] {
    return options.signal_count ? options.signal_count->load() : (stopSignal() != 0 ? 1 : 0);
  };
  const std::size_t jobs = static_cast<std::size_t>(std::max(1, options.jobs));
  // The end of one worker: its status from its output (or its exit), the journal.
  const auto finishCase = [&](pid_t pid, int wstatus) {
    const auto it = running.find(pid);
    if (it == running.end()) return;
    const std::size_t i = it->second;
    running.erase(it);
    progress.running = running.size();
    CaseStatus s = readStatusesIsolated({plan.cases[i].output_file},
                                        {plan.cases[i].expected_samples}, options.read_timeout_s,
                                        nullptr)
                       .front();
    s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started[pid]).count();
    started.erase(pid);
    const bool signalled =
        WIFSIGNALED(wstatus) || (WIFEXITED(wstatus) && WEXITSTATUS(wstatus) >= 128);
    if (s.status.empty()) {
      // No output: the case did not start (bad input, unwritable output) or was killed.
      s.status = signalled && forwarded ? "interrupted" : "failed";
      s.message = endOf(wstatus) + ": " +
                  (s.message.empty() ? lastLine(plan.cases[i].log_file) : s.message);
    } else if (s.status == "invalid") {
      s.status = "failed";  // the case's own output is not its result (message says why)
    } else if (s.status != "completed" && s.status != "failed") {
      s.status = "interrupted";
    }
    result.cases[i] = s;
    if (s.status != "interrupted") {
      ++progress.done;
      ++(s.status == "completed" ? progress.completed : progress.failed);
    }
    journal.record(plan.cases[i].spec.name, s);
    report(&plan.cases[i], &result.cases[i]);
  };
  try {
    while (next < pending.size() || !running.empty()) {
      const int sig = stopSignal();
      if (sig != 0 && signalCount() != forwarded) {
        // Every running case stops at its next step and writes its file as interrupted.
        for (const auto& [pid, index] : running)
          ::kill(pid, sig);
        forwarded = signalCount();
        result.signal = sig;
      }
      while (sig == 0 && next < pending.size() && running.size() < jobs) {
        const std::size_t i = pending[next++];
        const pid_t pid = startCase(plan.cases[i], options.executable);
        running[pid] = i;
        started[pid] = std::chrono::steady_clock::now();
        result.cases[i].status = "running";
        progress.running = running.size();
        journal.record(plan.cases[i].spec.name, result.cases[i]);
      }
      if (running.empty()) break;
      int wstatus = 0;
      const pid_t pid = ::waitpid(-1, &wstatus, 0);
      if (pid < 0) {
        if (errno == EINTR) continue;  // a signal: forwarded at the top of the loop
        break;
      }
      finishCase(pid, wstatus);
    }
  } catch (...) {
    // A write error (a log, the journal) or a failed fork: no worker is left behind. Each gets
    // SIGTERM (it writes its file as interrupted), then SIGKILL after a grace period; all are
    // reaped, and the manifest records what is known.
    for (const auto& [pid, index] : running)
      ::kill(pid, SIGTERM);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!running.empty()) {
      int wstatus = 0;
      const pid_t pid = ::waitpid(-1, &wstatus, WNOHANG);
      if (pid > 0) {
        const auto it = running.find(pid);
        if (it != running.end()) {
          result.cases[it->second].status = "interrupted";
          running.erase(it);
        }
        continue;
      }
      if (pid < 0 && errno != EINTR) break;
      if (std::chrono::steady_clock::now() > deadline)
        for (const auto& [p, index] : running)
          ::kill(p, SIGKILL);
      ::usleep(20000);
    }
    for (CaseStatus& s : result.cases)
      if (s.status == "running") s.status = "interrupted";
    try {
      writeManifest(plan, result.cases);
    } catch (const std::exception&) {
      // The first error is the one reported; the journal holds what ran.
    }
    throw;
  }
  // Cases never started keep "planned".
  for (CaseStatus& s : result.cases)
    if (s.status == "running") s.status = "interrupted";
  writeManifest(plan, result.cases);
  for (const CaseStatus& s : result.cases) {
    if (s.status == "completed") ++result.completed;
    if (s.status == "failed") ++result.failed;
    if (s.status == "interrupted" || s.status == "planned") ++result.interrupted;
    if (s.resumed) ++result.resumed;
  }
  return result;
}

std::string collectStudy(const std::string& dir, double read_timeout_s,
                         const std::atomic<int>* stop_signal) {
  const std::string manifest = dir + "/manifest.csv";
  std::error_code ec;
  if (fs::symlink_status(manifest, ec).type() == fs::file_type::not_found)
    throw InputError(manifest, "", 0, "no manifest: not a study directory (sweep --plan or sweep writes it)");
  // A manifest that is a FIFO or a device (a link to /dev/zero) is refused, not read forever.
  const auto rows = parseCsv(readGuardedTextFile(manifest, kMaxManifestBytes));
  if (rows.empty() || rows[0].empty() || rows[0][0] != "case")
    throw InputError(manifest, "", 1, "not a study manifest (the first column must be 'case')");
  const std::vector<std::string>& header = rows[0];
  const auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw InputError(manifest, "", 1, "the manifest has no column '" + name + "'");
  };
  const std::size_t output_col = column("output");
  // Manifests written before the column existed have no expected count: only the status and
  // the readability of their outputs are checked.
  const auto samples_col = std::find(header.begin(), header.end(), "expected_samples");
  std::vector<std::size_t> value_cols;
  for (std::size_t i = 1; i < output_col; ++i)
    value_cols.push_back(i);

  std::vector<RunMetrics> runs;
  std::vector<std::string> statuses;
  std::vector<int> run_of_row;
  std::vector<std::string> outputs;
  std::vector<long> expected;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].size() != header.size())
      throw InputError(manifest, "", static_cast<int>(r + 1),
                       "expected " + std::to_string(header.size()) + " fields, got " +
                           std::to_string(rows[r].size()));
    outputs.push_back((fs::path(dir) / rows[r][output_col]).string());
    expected.push_back(-1);
    if (samples_col != header.end()) {
      const std::string& text = rows[r][static_cast<std::size_t>(samples_col - header.begin())];
      long n = -1;
      const auto [end, err] = std::from_chars(text.data(), text.data() + text.size(), n);
      if (text.empty() || err != std::errc() || end != text.data() + text.size() || n < 0)
        throw InputError(manifest, "", static_cast<int>(r + 1),
                         "expected_samples '" + text + "' is not a sample count");
      expected.back() = n;
    }
  }
  // Each output is first read in a child process under the deadline (a corrupt file can make
  // libhdf5 loop or crash); only the ones that read cleanly there are read here.
  const std::vector<CaseStatus> checked =
      readStatusesIsolated(outputs, expected, read_timeout_s, stop_signal);
  if (stop_signal && stop_signal->load() != 0) throw StudyInterrupted(stop_signal->load());
  for (std::size_t r = 1; r < rows.size(); ++r) {
    const std::string& out = outputs[r - 1];
    const CaseStatus& s = checked[r - 1];
    const bool present = fs::symlink_status(out, ec).type() != fs::file_type::not_found;
    statuses.push_back(s.status.empty() ? (present ? "unreadable" : "missing") : s.status);
    run_of_row.push_back(-1);
    if (s.status.empty() || s.status == "invalid") continue;
    try {
      runs.push_back(computeRunMetrics(Hdf5Reader(out), MetricsOptions{}));
      run_of_row.back() = static_cast<int>(runs.size() - 1);
    } catch (const std::exception& e) {
      statuses.back() = "unreadable";
    }
  }
  const SummaryTable table = summaryTable(runs);
  std::vector<std::size_t> metric_cols;
  for (std::size_t c = 0; c < table.names.size(); ++c)
    if (table.names[c] != "run" && table.names[c] != "file" && table.names[c] != "status")
      metric_cols.push_back(c);

  std::ostringstream os;
  os << "case";
  for (std::size_t c : value_cols)
    os << "," << csvField(header[c]);
  os << ",status";
  for (std::size_t c : metric_cols)
    os << "," << csvField(table.names[c]);
  os << "\n";
  for (std::size_t r = 1; r < rows.size(); ++r) {
    os << csvField(rows[r][0]);
    for (std::size_t c : value_cols)
      os << "," << csvField(rows[r][c]);
    os << "," << statuses[r - 1];
    const int run = run_of_row[r - 1];
    for (std::size_t c : metric_cols)
      os << "," << (run >= 0 ? csvCell(table.rows[static_cast<std::size_t>(run)][c]) : "");
    os << "\n";
  }
  const std::string path = dir + "/summary.csv";
  writeFileAtomically(path, os.str());
  return path;
}

}  // namespace aiauv
