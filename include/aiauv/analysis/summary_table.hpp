#pragma once
// The tables of `aiauv-sim summary` (docs/cli.md), generated from one list of columns: each
// column has a name (the CSV header), a unit, a meaning and an accessor on the metrics. The
// CSV, the tables on stdout and `summary --list-columns` are all made from these lists, so
// that they cannot disagree.
//
//   for (const RunColumn& c : runColumns()) std::cout << c.name << " [" << c.unit << "]\n";
//   std::cout << toCsv(runs);
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include "aiauv/analysis/run_metrics.hpp"

namespace aiauv {

/// A cell: text, a number (NaN = no value: an empty CSV cell) or a count.
using SummaryValue = std::variant<std::string, double, std::int64_t>;

/// A column with one value per run.
struct RunColumn {
  std::string name;     ///< CSV header ("peak_thrust_n")
  std::string unit;     ///< of a number ("N", "s", "1"); "" for text, counts and the GSTA gains
  std::string meaning;  ///< one line for `summary --list-columns`
  std::function<SummaryValue(const RunMetrics&)> value;
};

/// A column with one value per task group (positions or angles of a task), named
/// "<group>.<name>" in the CSV; unit "group" stands for the group's unit ("m", "rad"), "group s"
/// for it times seconds (an IAE).
struct GroupColumn {
  std::string name;  ///< "final_error"
  std::string unit;  ///< "group" (the group's unit), "s", "" for counts
  std::string meaning;
  std::function<SummaryValue(const TaskGroupMetrics&)> value;
};

/// A column with one value per set-point segment of a task group, "<group>.seg<j>.<name>".
struct SegmentColumn {
  std::string name;  ///< "settling_s"
  std::string unit;
  std::string meaning;
  std::function<SummaryValue(const SegmentMetrics&)> value;
  std::string markdown_header;  ///< of the per-run segment tables ("settling [s]")
  std::function<std::string(const SegmentMetrics&)> markdown;
};

/// Every column, in table order.
const std::vector<RunColumn>& runColumns();
const std::vector<GroupColumn>& groupColumns();
const std::vector<SegmentColumn>& segmentColumns();

/// The CSV text of a value: text quoted where needed, numbers as %.10g, NaN empty.
std::string csvCell(const SummaryValue& value);

/// The name of the column of a `--set` override: "set:" + its key path ("set:duration_s"), so
/// that it never clashes with a metric of the same name.
std::string overrideColumnName(const std::string& key_path);

/// Every column of the CSV as one table of values: names (the CSV header) and one row per run.
/// The override columns ("set:<key path>", the union over the runs in order of first
/// appearance) come last, so the other columns keep their places.
struct SummaryTable {
  std::vector<std::string> names;
  std::vector<std::vector<SummaryValue>> rows;
};
SummaryTable summaryTable(const std::vector<RunMetrics>& runs);

/// Indices of the named columns, in the order given. Throws std::invalid_argument for a name
/// that is not a column, listing every name there is.
std::vector<std::size_t> selectColumns(const SummaryTable& table,
                                       const std::vector<std::string>& names);
/// The columns `summary` shows without --columns (table and markdown): how well the run
/// tracked and at what cost. Taken by priority while the markdown line of the widest cells
/// stays within `width` characters: run, status, the final errors, the peak thrust (or, for
/// ideal actuation, the required thrust), the IAEs, the longest settling time, run_name
/// where it differs from the scenario's name, the --set overrides, then controller, end time
/// and saturation time; columns without a value in any run are left out. Shown in the CSV's
/// order, with run_name and the overrides after run.
/// `markdown` false measures the aligned text table instead (two spaces between columns).
std::vector<std::size_t> defaultColumns(const SummaryTable& table, std::size_t width = 120,
                                        bool markdown = true);

/// Every column with its unit and meaning, one per line, aligned: the run columns, then the
/// task-group, segment and override columns as patterns ("<group>.iae"). `summary
/// --list-columns`.
std::string columnList();

/// The selected columns as CSV (header and rows), as a markdown table, or as plain text
/// aligned in columns (numbers with 4 significant digits, "–" for no value).
std::string toCsv(const SummaryTable& table, const std::vector<std::size_t>& columns);
std::string toMarkdown(const SummaryTable& table, const std::vector<std::size_t>& columns);
std::string toText(const SummaryTable& table, const std::vector<std::size_t>& columns);

/// The default columns as a markdown table, one row per run; with segments, a table of every
/// task group and set-point segment of each run follows.
std::string toMarkdown(const std::vector<RunMetrics>& runs, bool segments);
/// Header and one row per run: the run columns, then per task group (the union over the runs,
/// in order of first appearance) its group columns and its segment columns for as many
/// segments as the run with the most has, then the override columns (summaryTable).
std::string toCsv(const std::vector<RunMetrics>& runs);

}  // namespace aiauv
