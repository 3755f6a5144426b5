// `aiauv-sim compare A.h5 B.h5`: the regression check of CI and users (docs/cli.md). The
// comparison itself is io/hdf5_compare; this file parses options, prints the report and maps
// the verdict to exit codes 0 (within tolerance), 1 (differences) and 2 (unreadable input).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "aiauv/analysis/hdf5_compare.hpp"
#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/input_error.hpp"
#include "cli/commands.hpp"
#include "cli/number_checks.hpp"
#include "cli/json_writer.hpp"
#include "cli/output_guard.hpp"
#include "cli/read_watchdog.hpp"

namespace aiauv::cli {
namespace {

/// Exit code 1, shared with `run`'s failed simulation: the files differ (docs/cli.md).
constexpr int kFilesDiffer = exit_code::kRunFailed;

struct CompareCliOptions {
  std::string file_a, file_b;
  CompareOptions compare;
  std::vector<std::string> extra_excludes;
  bool quiet = false;
  bool json = false;
  double read_timeout_s = kDefaultReadTimeoutS;
};

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

/// "[12, 2]"; "[]" for a scalar.
std::string indexText(const std::vector<std::int64_t>& index) {
  std::string out = "[";
  for (size_t i = 0; i < index.size(); ++i)
    out += (i ? ", " : "") + std::to_string(index[i]);
  return out + "]";
}

/// The details after status and path: distances and the worst element, or why not compared.
std::string details(const DatasetComparison& c) {
  if (c.status != CompareStatus::kOk && c.status != CompareStatus::kDiff) return c.message;
  const std::string count = std::to_string(c.failing) + " of " + std::to_string(c.elements);
  if (c.is_string) {
    if (c.failing == 0) return std::to_string(c.elements) + " strings equal";
    return count + " strings differ, first " + indexText(c.worst_index) + ": A \"" +
           c.worst_string_a + "\", B \"" + c.worst_string_b + "\"";
  }
  // Padded so that the worst-element columns of DIFF lines align; ok lines end unpadded.
  std::string out = "max abs " + format("%-9.3g", c.max_abs_diff) + "  max rel ";
  if (c.status == CompareStatus::kOk) return out + format("%.3g", c.max_rel_diff);
  out += format("%-9.3g", c.max_rel_diff) + "  " + count + " outside, worst " +
         indexText(c.worst_index);
  if (!c.worst_component.empty()) out += " " + c.worst_component;
  if (c.has_worst_time) out += " (t = " + format("%.9g", c.worst_time) + ")";
  return out + ": A " + format("%.17g", c.worst_a) + ", B " + format("%.17g", c.worst_b);
}

void printText(const CompareResult& r, const CompareCliOptions& opts) {
  if (!opts.quiet)
    std::printf("compare: %s against the reference %s (rtol %g, atol %g)\n", r.path_a.c_str(),
                r.path_b.c_str(), opts.compare.rtol, opts.compare.atol);
  size_t width = 0;
  for (const DatasetComparison& c : r.datasets)
    width = std::max(width, c.path.size());
  width = std::min<size_t>(width, 40);  // long paths push their own line only
  for (const DatasetComparison& c : r.datasets) {
    if (opts.quiet && c.passed()) continue;
    std::printf("%-7s  %-*s  %s\n", toString(c.status), static_cast<int>(width), c.path.c_str(),
                details(c).c_str());
  }
  std::printf("compare: %zu datasets, %d differ\n", r.datasets.size(), r.differing());
}

void writeShape(JsonWriter& w, const std::vector<std::int64_t>& shape) {
  w.beginArray();
  for (std::int64_t d : shape)
    w.value(static_cast<double>(d));
  w.endArray();
}

/// One object; infinite distances (a NaN/Inf mismatch, a difference to 0) are null.
void printJson(const CompareResult& r, const CompareCliOptions& opts) {
  JsonWriter w(std::cout);
  w.beginObject();
  w.key("file_a").value(r.path_a);
  w.key("file_b").value(r.path_b);
  w.key("rtol").value(opts.compare.rtol);
  w.key("atol").value(opts.compare.atol);
  w.key("compared").value(static_cast<int>(r.datasets.size()));
  w.key("differing").value(r.differing());
  w.key("datasets").beginArray();
  for (const DatasetComparison& c : r.datasets) {
    if (opts.quiet && c.passed()) continue;
    w.beginObject();
    w.key("path").value(c.path);
    w.key("status").value(toString(c.status));
    w.key("message").value(c.message);
    w.key("shape_a");
    writeShape(w, c.shape_a);
    w.key("shape_b");
    writeShape(w, c.shape_b);
    w.key("elements").value(static_cast<double>(c.elements));
    w.key("failing").value(static_cast<double>(c.failing));
    w.key("max_abs_diff").value(c.max_abs_diff);
    w.key("max_rel_diff").value(c.max_rel_diff);
    if (c.has_worst) {
      w.key("worst").beginObject();
      w.key("index");
      writeShape(w, c.worst_index);
      if (c.is_string) {
        w.key("a").value(c.worst_string_a);
        w.key("b").value(c.worst_string_b);
      } else {
        w.key("a").value(c.worst_a);
        w.key("b").value(c.worst_b);
      }
      if (!c.worst_component.empty()) w.key("component").value(c.worst_component);
      if (c.has_worst_time) w.key("time").value(c.worst_time);
      w.endObject();
    }
    w.endObject();
  }
  w.endArray();
  w.endObject();
  std::cout << "\n";
}

}  // namespace

void registerCompare(CLI::App& app, int& exit_status) {
  auto opts = std::make_shared<CompareCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Compare the datasets of A against the reference B within tolerances");
  cmd->add_option("a", opts->file_a, "HDF5 file to check")->required();
  cmd->add_option("b", opts->file_b, "Reference HDF5 file")->required();
  cmd->add_option("--rtol", opts->compare.rtol,
                  "Relative tolerance: |a - b| <= atol + rtol |b| passes")
      ->capture_default_str();
  cmd->add_option("--atol", opts->compare.atol, "Absolute tolerance")->capture_default_str();
  cmd->add_option("--datasets", opts->compare.datasets,
                  "Compare only these dataset paths or group prefixes (e.g. /tasks)")
      ->delimiter(',')
      ->type_name("PATH");
  cmd->add_option("--exclude", opts->extra_excludes,
                  "Leave out these dataset paths or group prefixes (/provenance always)")
      ->delimiter(',')
      ->type_name("PATH");
  cmd->add_flag("-q,--quiet", opts->quiet, "Print only the failures and the summary");
  cmd->add_flag("--json", opts->json, "Print the report as one JSON object");
  cmd->add_option("--read-timeout-s", opts->read_timeout_s,
                  "Give up when reading the two files takes longer than this, s (0 = never; "
                  "default 60 per file)")
      ->check(readTimeoutSeconds());
  cmd->callback([opts, &exit_status]() {
    // Checked here rather than with a CLI11 validator so that NaN is rejected as well.
    for (const auto& [name, value] :
         {std::pair<const char*, double>{"--rtol", opts->compare.rtol},
          std::pair<const char*, double>{"--atol", opts->compare.atol}}) {
      if (value >= 0.0 && std::isfinite(value)) continue;
      std::cerr << "error: " << name << ": must be a finite non-negative number\n";
      exit_status = exit_code::kUsage;
      return;
    }
    if (const std::string clash = outputClash("", {opts->file_a, opts->file_b}); !clash.empty()) {
      std::cerr << "error: " << clash << "\n";
      exit_status = exit_code::kUsage;
      return;
    }
    for (const std::string& f : {opts->file_a, opts->file_b})
      if (const std::string why = inputFileProblem(f, kMaxRunFileBytes); !why.empty()) {
        std::cerr << "error: " << f << ": " << why << "\n";
        exit_status = exit_code::kUsage;
        return;
      }
    // "/" is a prefix of every dataset: nothing would be compared, and "0 differ" would pass.
    for (const std::string& e : opts->extra_excludes)
      if (e.find_first_not_of('/') == std::string::npos) {
        std::cerr << "error: --exclude '" << e
                  << "': leaves out every dataset, so nothing would be compared\n";
        exit_status = exit_code::kUsage;
        return;
      }
    CompareOptions options = opts->compare;
    options.exclude.insert(options.exclude.end(), opts->extra_excludes.begin(),
                           opts->extra_excludes.end());
    CompareResult result;
    try {
      const ReadWatchdog deadline(opts->file_a + " or " + opts->file_b,
                                  2.0 * opts->read_timeout_s);
      result = compareFiles(opts->file_a, opts->file_b, options);
    } catch (const CompareInputError& e) {
      std::cerr << "error: " << e.file() << ": " << e.reason() << "\n";
      exit_status = exit_code::kUsage;
      return;
    }
    if (opts->json)
      printJson(result, *opts);
    else
      printText(result, *opts);
    std::fflush(stdout);
    exit_status = result.ok() ? exit_code::kOk : kFilesDiffer;
  });
}

}  // namespace aiauv::cli
