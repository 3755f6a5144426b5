// `aiauv-sim summary RUN.h5...`: a metrics table of run files, one row per run.
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <memory>

#include "aiauv/analysis/run_metrics.hpp"
#include "aiauv/analysis/summary_table.hpp"
#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/input_error.hpp"
#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "cli/output_guard.hpp"
#include "cli/read_watchdog.hpp"

namespace aiauv::cli {
namespace {

struct SummaryCliOptions {
  std::vector<std::string> files;
  std::string format = "auto";
  std::vector<std::string> columns;
  std::string csv_path;
  bool segments = false;
  bool list_columns = false;
  MetricsOptions metrics;
  double read_timeout_s = kDefaultReadTimeoutS;
};

/// Hdf5Reader messages start with "HDF5: FILE: "; the file is printed once, in front.
std::string reasonWithoutFile(const std::string& what, const std::string& file) {
  for (const std::string& prefix : {"HDF5: " + file + ": ", file + ": "})
    if (what.rfind(prefix, 0) == 0) return what.substr(prefix.size());
  return what;
}

}  // namespace

void registerSummary(CLI::App& app, int& exit_status) {
  auto opts = std::make_shared<SummaryCliOptions>();
  CLI::App* cmd = app.add_subcommand("summary", "Tabulate performance metrics of run files");
  cmd->add_option("runs", opts->files, "Run files (HDF5, docs/output.md)");
  cmd->add_flag("--list-columns", opts->list_columns,
                "Print every column's name, unit and meaning, and exit");
  cmd->add_option("--format", opts->format,
                  "Table on stdout: markdown, csv or table (aligned text); default: table on a "
                  "terminal, markdown otherwise")
      ->check(CLI::IsMember({"auto", "markdown", "csv", "table"}));
  cmd->add_option("--columns", opts->columns,
                  "Columns on stdout, comma-separated CSV names (e.g. run,set:controller.gains.K,"
                  "status); --list-columns lists them")
      ->delimiter(',');
  cmd->add_option("--csv", opts->csv_path, "Also write every metric as CSV to this file");
  cmd->add_flag("--segments", opts->segments, "Markdown: add the per-segment tables of each run");
  cmd->add_option("--settle-band", opts->metrics.settle_band,
                  "Settling band relative to the set-point step (default 0.02)")
      ->check(finiteAtLeast(0.0));
  cmd->add_option("--settle-floor-m", opts->metrics.settle_floor_m,
                  "Smallest settling band of position groups, m (default 1e-3)")
      ->check(finiteAtLeast(0.0));
  cmd->add_option("--settle-floor-rad", opts->metrics.settle_floor_rad,
                  "Smallest settling band of angle groups, rad (default 1e-3)")
      ->check(finiteAtLeast(0.0));
  cmd->add_option("--ss-window", opts->metrics.steady_window_s,
                  "Steady-state window, s; at most 10 % of a segment (default 5)")
      ->check(finiteAtLeast(0.0, true));
  cmd->add_option("--min-segment-s", opts->metrics.min_segment_s,
                  "Segments shorter than this (s) are left out of max e_ss and settling "
                  "(default 1)")
      ->check(finiteAtLeast(0.0));
  cmd->add_option("--read-timeout-s", opts->read_timeout_s,
                  "Give up on a file whose reading takes longer than this, s (0 = never; "
                  "default 60)")
      ->check(readTimeoutSeconds());
  cmd->callback([opts, &exit_status]() {
    if (opts->list_columns) {
      if (!opts->files.empty()) {  // not silently ignored: the user meant something by them
        std::cerr << "error: summary: --list-columns takes no run files (it lists the columns "
                     "of every run)\n";
        exit_status = exit_code::kUsage;
        return;
      }
      std::cout << columnList();
      exit_status = exit_code::kOk;
      return;
    }
    if (opts->files.empty()) {
      std::cerr << "error: summary: give one or more run files (or --list-columns)\n";
      exit_status = exit_code::kUsage;
      return;
    }
    // Writing the CSV (or stdout) over a run file would destroy the input.
    if (const std::string clash = outputClash(opts->csv_path, opts->files); !clash.empty()) {
      std::cerr << "error: " << clash << "\n";
      exit_status = exit_code::kUsage;
      return;
    }
    // Read every file before printing, so a bad file gives no partial table to a script. An
    // unreadable run file is a usage error (2), as for `compare`.
    std::vector<RunMetrics> runs;
    bool failed = false;
    for (const std::string& f : opts->files) {
      // A FIFO would block the reader, a device feed it forever.
      if (const std::string why = inputFileProblem(f, kMaxRunFileBytes); !why.empty()) {
        std::cerr << "error: " << f << ": " << why << "\n";
        failed = true;
        continue;
      }
      try {
        const ReadWatchdog deadline(f, opts->read_timeout_s);
        runs.push_back(computeRunMetrics(Hdf5Reader(f), opts->metrics));
      } catch (const std::exception& e) {
        std::cerr << "error: " << f << ": " << reasonWithoutFile(e.what(), f) << "\n";
        failed = true;
      }
    }
    if (failed) {
      exit_status = exit_code::kUsage;
      return;
    }
    for (const RunMetrics& r : runs)
      if (!r.note.empty()) std::cerr << "warning: " << r.file << ": " << r.note << "\n";
    if (!opts->csv_path.empty()) {
      std::ofstream out(opts->csv_path);
      out << toCsv(runs);
      out.close();
      if (!out) {
        std::cerr << "error: " << opts->csv_path << ": cannot write the CSV file\n";
        exit_status = exit_code::kOutputError;
        return;
      }
    }
    std::string format = opts->format;
    if (format == "auto") format = ::isatty(STDOUT_FILENO) == 1 ? "table" : "markdown";
    if (opts->columns.empty() && format != "table") {
      std::cout << (format == "csv" ? toCsv(runs) : toMarkdown(runs, opts->segments));
      exit_status = exit_code::kOk;
      return;
    }
    const SummaryTable table = summaryTable(runs);
    std::vector<std::size_t> columns;
    try {
      columns = opts->columns.empty() ? defaultColumns(table, 120, format != "table")
                                    : selectColumns(table, opts->columns);
    } catch (const std::invalid_argument& e) {
      std::cerr << "error: --columns: " << e.what() << "\n";
      exit_status = exit_code::kUsage;
      return;
    }
    std::cout << (format == "csv"        ? toCsv(table, columns)
                  : format == "markdown" ? toMarkdown(table, columns)
                                         : toText(table, columns));
    exit_status = exit_code::kOk;
  });
}

}  // namespace aiauv::cli
