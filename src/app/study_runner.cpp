#include "aiauv/app/study_runner.hpp"
#include "app/text_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "aiauv/analysis/run_metrics.hpp"
#include "aiauv/analysis/summary_table.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/io/hdf5_reader.hpp"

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
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(log);
    throw OutputError("cannot start a worker process (fork failed)");
  }
  if (pid == 0) {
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

CaseStatus readCaseStatus(const std::string& output_file) {
  CaseStatus s;
  s.status = "";
  std::error_code ec;
  if (!fs::is_regular_file(output_file, ec)) return s;
  try {
    const Hdf5Reader r(output_file);
    if (r.hasAttribute("/", "status")) s.status = r.readStringAttribute("/", "status");
    if (r.hasAttribute("/", "status_message"))
      s.message = r.readStringAttribute("/", "status_message");
    if (r.hasAttribute("/", "wall_time_s")) s.wall_time_s = r.readDoubleAttribute("/", "wall_time_s");
  } catch (const std::exception& e) {
    s.status = "";
    s.message = e.what();
  }
  return s;
}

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
  os << ",output,status,wall_time_s,message\n";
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
       << wall << "," << csvField(cases[i].message) << "\n";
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

  // Resume: an output that says completed or failed is a result; anything else is rerun.
  std::vector<std::size_t> pending;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    CaseStatus s = readCaseStatus(plan.cases[i].output_file);
    if (s.status == "completed" || s.status == "failed") {
      s.resumed = true;
      result.cases[i] = s;
      ++progress.done;
      ++progress.resumed;
      ++(s.status == "completed" ? progress.completed : progress.failed);
    } else {
      result.cases[i] = CaseStatus{};
      pending.push_back(i);
    }
  }
  writeManifest(plan, result.cases);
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
    }
    if (running.empty()) break;
    int wstatus = 0;
    const pid_t pid = ::waitpid(-1, &wstatus, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;  // a signal: forwarded at the top of the loop
      break;
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;
    const std::size_t i = it->second;
    running.erase(it);
    progress.running = running.size();
    CaseStatus s = readCaseStatus(plan.cases[i].output_file);
    s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started[pid]).count();
    const int code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
    if (s.status.empty()) {
      // No output: the case did not start (bad input, unwritable output) or was killed.
      s.status = code >= 128 && forwarded ? "interrupted" : "failed";
      s.message = "exit code " + std::to_string(code) + ": " + lastLine(plan.cases[i].log_file);
    } else if (s.status != "completed" && s.status != "failed") {
      s.status = "interrupted";
    }
    result.cases[i] = s;
    if (s.status == "interrupted") {
      result.cases[i].status = "interrupted";
    } else {
      ++progress.done;
      ++(s.status == "completed" ? progress.completed : progress.failed);
    }
    writeManifest(plan, result.cases);
    report(&plan.cases[i], &result.cases[i]);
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

std::string collectStudy(const std::string& dir) {
  const std::string manifest = dir + "/manifest.csv";
  std::ifstream in(manifest, std::ios::binary);
  if (!in) throw InputError(manifest, "", 0, "no manifest: not a study directory (sweep --plan or sweep writes it)");
  std::ostringstream text;
  text << in.rdbuf();
  const auto rows = parseCsv(text.str());
  if (rows.empty() || rows[0].empty() || rows[0][0] != "case")
    throw InputError(manifest, "", 1, "not a study manifest (the first column must be 'case')");
  const std::vector<std::string>& header = rows[0];
  const auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw InputError(manifest, "", 1, "the manifest has no column '" + name + "'");
  };
  const std::size_t output_col = column("output");
  std::vector<std::size_t> value_cols;
  for (std::size_t i = 1; i < output_col; ++i)
    value_cols.push_back(i);

  std::vector<RunMetrics> runs;
  std::vector<std::string> statuses;
  std::vector<int> run_of_row;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].size() != header.size())
      throw InputError(manifest, "", static_cast<int>(r + 1),
                       "expected " + std::to_string(header.size()) + " fields, got " +
                           std::to_string(rows[r].size()));
    const std::string out = (fs::path(dir) / rows[r][output_col]).string();
    const CaseStatus s = readCaseStatus(out);
    statuses.push_back(s.status.empty() ? "missing" : s.status);
    run_of_row.push_back(-1);
    if (s.status.empty()) continue;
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
