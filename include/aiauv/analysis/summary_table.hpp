#pragma once
// The tables of `aiauv-sim summary` (docs/cli.md), generated from one list of columns: each
// column has a name (the CSV header), a unit, an accessor on the metrics and, when it is in
// the markdown table, a markdown header and cell. The CSV header and rows, and the markdown
// table, are all made from these lists, so that they cannot disagree.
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

/// Where a column stands in the markdown table: not there, before the task-group columns (the
/// run's identity) or after them (the actuator metrics).
enum class MarkdownPlace { kNone, kBeforeGroups, kAfterGroups };

/// A column with one value per run.
struct RunColumn {
  std::string name;  ///< CSV header ("peak_thrust_n")
  std::string unit;  ///< of a number ("N", "s", "1"); "" for text, counts and the GSTA gains
  std::function<SummaryValue(const RunMetrics&)> value;
  MarkdownPlace markdown_place = MarkdownPlace::kNone;
  std::string markdown_header;  ///< with its unit: "sat. [s]"
  /// The markdown cell; some combine several metrics ("2.43 (100)" for peak (limit)).
  std::function<std::string(const RunMetrics&)> markdown;
};

/// A column with one value per task group (positions or angles of a task), named
/// "<group>.<name>" in the CSV; unit "group" stands for the group's unit ("m", "rad"), "group s"
/// for it times seconds (an IAE).
struct GroupColumn {
  std::string name;  ///< "final_error"
  std::string unit;  ///< "group" (the group's unit), "s", "" for counts
  std::function<SummaryValue(const TaskGroupMetrics&)> value;
  /// Markdown: one column per group, "<header> <group> [<unit>]"; "" = CSV only.
  std::string markdown_header;
};

/// A column with one value per set-point segment of a task group, "<group>.seg<j>.<name>".
struct SegmentColumn {
  std::string name;  ///< "settling_s"
  std::string unit;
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
/// The columns a terminal shows by default: the run, its overrides, controller, status, then
/// the final task errors and actuator peaks, as many as fit in `width` characters.
std::vector<std::size_t> defaultTextColumns(const SummaryTable& table, std::size_t width = 120);

/// The selected columns as CSV (header and rows), as a markdown table, or as plain text
/// aligned in columns (numbers with 4 significant digits, "–" for no value).
std::string toCsv(const SummaryTable& table, const std::vector<std::size_t>& columns);
std::string toMarkdown(const SummaryTable& table, const std::vector<std::size_t>& columns);
std::string toText(const SummaryTable& table, const std::vector<std::size_t>& columns);

/// One markdown table, one row per run; with segments, a detail table per run follows.
std::string toMarkdown(const std::vector<RunMetrics>& runs, bool segments);
/// Header and one row per run: the run columns, then per task group (the union over the runs,
/// in order of first appearance) its group columns and its segment columns for as many
/// segments as the run with the most has, then the override columns (summaryTable).
std::string toCsv(const std::vector<RunMetrics>& runs);

}  // namespace aiauv
