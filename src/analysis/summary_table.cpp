#include "aiauv/analysis/summary_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace aiauv {
namespace {

std::string number(double v, int digits = 3) {
  if (std::isnan(v)) return "–";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string csvNumber(double v) {
  if (std::isnan(v)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string csvText(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s)
    q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string markdownText(const std::string& s) {
  std::string out;
  for (char c : s)
    out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out.empty() ? "–" : out;
}

// Column builders: a text, number or count column with its meaning.
using Metrics = const RunMetrics&;

RunColumn column(std::string name, std::string unit, std::string meaning,
                 std::function<SummaryValue(const RunMetrics&)> value) {
  return {std::move(name), std::move(unit), std::move(meaning), std::move(value)};
}

RunColumn text(std::string name, std::string meaning, std::string (*get)(Metrics)) {
  return column(std::move(name), "", std::move(meaning),
                [get](Metrics r) { return SummaryValue(get(r)); });
}

RunColumn num(std::string name, std::string unit, std::string meaning, double (*get)(Metrics)) {
  return column(std::move(name), std::move(unit), std::move(meaning),
                [get](Metrics r) { return SummaryValue(get(r)); });
}

std::string thresholdText() {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", kWellConditionedSigmaMin);
  return buf;
}

std::vector<RunColumn> makeRunColumns() {
  const std::string conditioned = "sigma_min(T) > " + thresholdText();
  return {
      text("run", "the run file's name without directory and extension",
           [](Metrics r) { return r.run; }),
      text("file", "the run file as given", [](Metrics r) { return r.file; }),
      text("robot", "the simulated robot's name", [](Metrics r) { return r.robot; }),
      text("controller", "smc, gsta, pid, feedback_linearisation, kinematic_only or open_loop",
           [](Metrics r) { return r.controller; }),
      text("actuation", "allocation (thrusters) or ideal (tau applied directly); dynamic only",
           [](Metrics r) { return r.actuation; }),
      text("scenario", "the scenario's name", [](Metrics r) { return r.scenario; }),
      text("run_name",
           "the displayed name: --label, or the scenario's name with an overridden controller",
           [](Metrics r) { return r.run_name; }),
      text("status", "completed, failed or interrupted", [](Metrics r) { return r.status; }),
      text("status_message", "why the run failed or stopped",
           [](Metrics r) { return r.status_message; }),
      num("end_time_s", "s", "time of the last sample", [](Metrics r) { return r.end_time_s; }),
      num("duration_s", "s", "the scenario's duration", [](Metrics r) { return r.duration_s; }),
      column("samples", "", "number of output samples",
             [](Metrics r) { return SummaryValue(r.samples); }),
      num("iae_m_s", "m s", "IAE of the position groups, added up",
          [](Metrics r) { return r.iae_m_s; }),
      num("iae_rad_s", "rad s", "IAE of the angle groups (orientations, joints), added up",
          [](Metrics r) { return r.iae_rad_s; }),
      num("max_settling_s", "s",
          "longest settling time over the groups' segments; empty if one did not settle",
          [](Metrics r) { return r.max_settling_s; }),
      num("final_error_m", "m", "largest final tracking error of the position groups",
          [](Metrics r) { return r.final_error_m; }),
      num("final_error_rad", "rad", "largest final tracking error of the angle groups",
          [](Metrics r) { return r.final_error_rad; }),
      num("peak_thrust_n", "N", "largest |thrust| of any thruster (allocation only)",
          [](Metrics r) { return r.peak_thrust_n; }),
      text("peak_thruster", "the thruster of peak_thrust_n",
           [](Metrics r) { return r.peak_thruster; }),
      num("thrust_limit_n", "N", "max_thrust_n of that thruster",
          [](Metrics r) { return r.thrust_limit_n; }),
      num("peak_thrust_ratio", "1", "largest peak |thrust| / limit of any thruster",
          [](Metrics r) { return r.peak_thrust_ratio; }),
      num("thrust_saturation_s", "s", "time any thruster is saturated",
          [](Metrics r) { return r.thrust_saturation_s; }),
      num("saturation_fraction", "1", "thrust_saturation_s / the recorded time span",
          [](Metrics r) { return r.saturation_fraction; }),
      num("thrust_effort_n2s", "N^2 s", "control effort: integral of the sum of thrusts squared",
          [](Metrics r) { return r.thrust_effort; }),
      num("thrust_tv_n", "N", "total variation of the thrusts (chattering)",
          [](Metrics r) { return r.thrust_tv; }),
      num("thrust_tv_rate_n_per_s", "N/s", "thrust_tv_n per second",
          [](Metrics r) { return r.thrust_tv_rate; }),
      num("peak_joint_torque_nm", "N m", "largest |joint torque|",
          [](Metrics r) { return r.peak_joint_torque_nm; }),
      num("joint_saturation_s", "s", "time any joint torque is saturated",
          [](Metrics r) { return r.joint_saturation_s; }),
      num("joint_effort_n2m2s", "N^2 m^2 s", "integral of the sum of joint torques squared",
          [](Metrics r) { return r.joint_effort; }),
      num("joint_tv_nm", "N m", "total variation of the joint torques",
          [](Metrics r) { return r.joint_tv; }),
      num("joint_tv_rate_nm_per_s", "N m/s", "joint_tv_nm per second",
          [](Metrics r) { return r.joint_tv_rate; }),
      num("alloc_gap_max", "N, N m", "largest |tau_applied - tau_command| (allocation gap)",
          [](Metrics r) { return r.alloc_gap_max; }),
      num("alloc_gap_time_s", "s", "time of alloc_gap_max",
          [](Metrics r) { return r.alloc_gap_time_s; }),
      num("alloc_gap_rms", "N, N m", "RMS of the allocation gap over the run",
          [](Metrics r) { return r.alloc_gap_rms; }),
      num("gsta_k1_final_max", "", "GSTA: largest adaptive gain k1 at the last sample",
          [](Metrics r) { return r.k1_final_max; }),
      num("gsta_k1_final_mean", "", "GSTA: mean adaptive gain k1 at the last sample",
          [](Metrics r) { return r.k1_final_mean; }),
      num("peak_thrust_required_n", "N",
          "ideal actuation only: largest thrust the commanded body wrench needs through the "
          "exact T+, over the samples with " +
              conditioned + "; empty otherwise",
          [](Metrics r) { return r.peak_thrust_required_n; }),
      num("infeasible_s", "s",
          "ideal actuation only: time a required thrust exceeds its limit, over the samples "
          "with " +
              conditioned,
          [](Metrics r) { return r.infeasible_s; }),
      num("well_conditioned_s", "s", "time with " + conditioned,
          [](Metrics r) { return r.well_conditioned_s; }),
      num("sigma_min_min", "N/N, N m/N",
          "smallest sigma_min(T) of the thruster block T: 0 where some base direction cannot "
          "be actuated (a straight Eelume cannot roll)",
          [](Metrics r) { return r.sigma_min_min; }),
  };
}

using Group = const TaskGroupMetrics&;
using Segment = const SegmentMetrics&;

std::vector<GroupColumn> makeGroupColumns() {
  return {
      {"iae", "group s", "IAE: integral of the tracking error's norm over the run",
       [](Group g) { return SummaryValue(g.iae); }},
      {"peak_error", "group", "largest tracking error",
       [](Group g) { return SummaryValue(g.peak_error); }},
      {"final_error", "group", "tracking error at the last sample",
       [](Group g) { return SummaryValue(g.final_error); }},
      {"max_steady_error", "group", "largest steady-state set-point error over the segments",
       [](Group g) { return SummaryValue(g.max_steady_error); }},
      {"max_settling_s", "s",
       "longest settling time over the segments; empty if one did not settle",
       [](Group g) { return SummaryValue(g.max_settling_s); }},
      {"segments", "", "number of set-point segments",
       [](Group g) { return SummaryValue(static_cast<std::int64_t>(g.segments.size())); }},
  };
}

SegmentColumn segmentNumber(std::string name, std::string unit, std::string meaning,
                            double SegmentMetrics::*field, std::string header, int digits = 3) {
  return {std::move(name),    std::move(unit),
          std::move(meaning), [field](Segment s) { return SummaryValue(s.*field); },
          std::move(header),  [field, digits](Segment s) { return number(s.*field, digits); }};
}

std::vector<SegmentColumn> makeSegmentColumns() {
  std::vector<SegmentColumn> c = {
      segmentNumber("start_s", "s", "time of the segment's first sample", &SegmentMetrics::start_s,
                    "start [s]", 4),
      segmentNumber("end_s", "s", "time of the next segment's first sample (or the last)",
                    &SegmentMetrics::end_s, "end [s]", 4),
      segmentNumber("step", "group", "size of the set-point step (first: from the value)",
                    &SegmentMetrics::step, "step"),
      segmentNumber("band", "group", "settling band: max(--settle-band x step, floor)",
                    &SegmentMetrics::band, "band"),
      segmentNumber("iae", "group s", "IAE over the segment", &SegmentMetrics::iae, "IAE"),
      segmentNumber("settling_s", "s",
                    "time from the segment's start after which the set-point error stays in the "
                    "band; empty if it does not",
                    &SegmentMetrics::settling_s, "settling [s]"),
      segmentNumber("steady_error", "group", "mean set-point error over the end window",
                    &SegmentMetrics::steady_error, "e_ss"),
  };
  c.back().markdown = [](Segment s) {
    return number(s.steady_error) + (s.short_segment ? " (short)" : "");
  };
  return c;
}

/// Group names (with units) over all runs, in order of first appearance.
std::vector<std::pair<std::string, std::string>> groupUnion(const std::vector<RunMetrics>& runs) {
  std::vector<std::pair<std::string, std::string>> names;
  for (const RunMetrics& r : runs)
    for (const TaskGroupMetrics& g : r.groups)
      if (std::none_of(names.begin(), names.end(),
                       [&](const auto& p) { return p.first == g.name; }))
        names.push_back({g.name, g.unit});
  return names;
}

const TaskGroupMetrics* findGroup(const RunMetrics& r, const std::string& name) {
  for (const TaskGroupMetrics& g : r.groups)
    if (g.name == name) return &g;
  return nullptr;
}

void markdownRow(std::ostringstream& os, const std::vector<std::string>& cells) {
  os << "|";
  for (const std::string& c : cells)
    os << " " << c << " |";
  os << "\n";
}

void csvRow(std::ostringstream& os, const std::vector<std::string>& cells) {
  for (std::size_t i = 0; i < cells.size(); ++i)
    os << (i ? "," : "") << cells[i];
  os << "\n";
}

}  // namespace

const std::vector<RunColumn>& runColumns() {
  static const std::vector<RunColumn> columns = makeRunColumns();
  return columns;
}

const std::vector<GroupColumn>& groupColumns() {
  static const std::vector<GroupColumn> columns = makeGroupColumns();
  return columns;
}

const std::vector<SegmentColumn>& segmentColumns() {
  static const std::vector<SegmentColumn> columns = makeSegmentColumns();
  return columns;
}

std::string csvCell(const SummaryValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) return csvText(*s);
  if (const auto* d = std::get_if<double>(&value)) return csvNumber(*d);
  return std::to_string(std::get<std::int64_t>(value));
}

std::string overrideColumnName(const std::string& key_path) {
  return "set:" + key_path;
}

SummaryTable summaryTable(const std::vector<RunMetrics>& runs) {
  const auto groups = groupUnion(runs);
  std::map<std::string, std::size_t> max_segments;
  for (const RunMetrics& r : runs)
    for (const TaskGroupMetrics& g : r.groups)
      max_segments[g.name] = std::max(max_segments[g.name], g.segments.size());
  std::vector<std::string> override_keys;
  for (const RunMetrics& r : runs)
    for (const auto& o : r.overrides)
      if (std::find(override_keys.begin(), override_keys.end(), o.first) == override_keys.end())
        override_keys.push_back(o.first);

  SummaryTable t;
  for (const RunColumn& c : runColumns())
    t.names.push_back(c.name);
  for (const auto& g : groups) {
    for (const GroupColumn& c : groupColumns())
      t.names.push_back(g.first + "." + c.name);
    for (std::size_t j = 1; j <= max_segments[g.first]; ++j)
      for (const SegmentColumn& c : segmentColumns())
        t.names.push_back(g.first + ".seg" + std::to_string(j) + "." + c.name);
  }
  for (const std::string& k : override_keys)
    t.names.push_back(overrideColumnName(k));

  const double none = std::numeric_limits<double>::quiet_NaN();
  for (const RunMetrics& r : runs) {
    std::vector<SummaryValue> row;
    for (const RunColumn& c : runColumns())
      row.push_back(c.value(r));
    for (const auto& g : groups) {
      const TaskGroupMetrics* m = findGroup(r, g.first);
      for (const GroupColumn& c : groupColumns())
        row.push_back(m ? c.value(*m) : SummaryValue(none));
      for (std::size_t j = 0; j < max_segments[g.first]; ++j)
        for (const SegmentColumn& c : segmentColumns())
          row.push_back(m && j < m->segments.size() ? c.value(m->segments[j]) : SummaryValue(none));
    }
    for (const std::string& k : override_keys) {
      // A later override of the same key wins, as in the scenario.
      SummaryValue v = std::string();
      for (const auto& o : r.overrides)
        if (o.first == k) v = o.second;
      row.push_back(v);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::vector<std::size_t> selectColumns(const SummaryTable& table,
                                       const std::vector<std::string>& names) {
  std::vector<std::size_t> out;
  for (const std::string& n : names) {
    const auto it = std::find(table.names.begin(), table.names.end(), n);
    if (it == table.names.end()) {
      std::string all;
      for (const std::string& a : table.names)
        all += (all.empty() ? "" : ", ") + a;
      throw std::invalid_argument("unknown column '" + n + "'; the columns are: " + all +
                                  " (summary --list-columns says what each is)");
    }
    out.push_back(static_cast<std::size_t>(it - table.names.begin()));
  }
  return out;
}

namespace {

/// A cell for a terminal or markdown: 4 significant digits, "–" for no value.
std::string textCell(const SummaryValue& value) {
  if (const auto* s = std::get_if<std::string>(&value)) return s->empty() ? "–" : *s;
  if (const auto* d = std::get_if<double>(&value)) return number(*d, 4);
  return std::to_string(std::get<std::int64_t>(value));
}

/// Characters on a terminal: UTF-8 continuation bytes take no column.
std::size_t displayWidth(const std::string& s) {
  return static_cast<std::size_t>(
      std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

std::size_t columnWidth(const SummaryTable& t, std::size_t c) {
  std::size_t w = displayWidth(t.names[c]);
  for (const auto& row : t.rows)
    w = std::max(w, displayWidth(textCell(row[c])));
  return w;
}

bool startsWith(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

}  // namespace

std::vector<std::size_t> defaultColumns(const SummaryTable& table, std::size_t width,
                                        bool markdown) {
  const auto find = [&](const std::string& name) {
    const auto it = std::find(table.names.begin(), table.names.end(), name);
    return it == table.names.end() ? std::string::npos
                                   : static_cast<std::size_t>(it - table.names.begin());
  };
  // A column empty in every run says nothing: no task of that kind, no thrusters (kinematic-
  // only runs), required thrust outside ideal actuation.
  const auto hasValue = [&](std::size_t c) {
    return std::any_of(table.rows.begin(), table.rows.end(), [&](const auto& row) {
      const auto* d = std::get_if<double>(&row[c]);
      return !d || !std::isnan(*d);
    });
  };
  // Candidates in order of importance; each is taken if it still fits.
  std::vector<std::size_t> wanted;
  const auto add = [&](const std::string& name, bool only_with_values) {
    const std::size_t c = find(name);
    if (c != std::string::npos && (!only_with_values || hasValue(c))) wanted.push_back(c);
  };
  add("run", false);
  add("status", false);
  const std::size_t wanted_before = wanted.size();
  // How well it tracked and at what cost: the final errors and the peak thrust before the
  // IAEs and the settling time, so that the cost is shown for a study's long run names too.
  for (const char* name : {"final_error_m", "final_error_rad"})
    add(name, true);
  add("peak_thrust_n", true);
  add("peak_thrust_required_n", true);
  for (const char* name : {"iae_m_s", "iae_rad_s"})
    add(name, true);
  // Empty settling is "not settled" (or no task at all: then no final error either).
  if (wanted.size() > wanted_before) add("max_settling_s", false);
  // The displayed name where it says more than the scenario's: a label, an overridden
  // controller ("fig2_smc_fast [controller=gsta]").
  const std::size_t scenario_col = find("scenario"), name_col = find("run_name");
  if (scenario_col != std::string::npos && name_col != std::string::npos &&
      std::any_of(table.rows.begin(), table.rows.end(), [&](const auto& row) {
        return textCell(row[scenario_col]) != textCell(row[name_col]);
      }))
    wanted.push_back(name_col);
  for (std::size_t c = 0; c < table.names.size(); ++c)
    if (startsWith(table.names[c], "set:")) wanted.push_back(c);
  add("controller", false);
  add("end_time_s", false);
  add("thrust_saturation_s", true);

  // The widest markdown line: "| " + cell + " " per column and a closing "|"; the aligned
  // text table: cells two spaces apart.
  std::vector<std::size_t> out;
  std::size_t used = markdown ? 1 : 0;
  for (std::size_t c : wanted) {
    const std::size_t w = columnWidth(table, c) + (markdown ? 3 : 2);
    if (used + w > width) continue;
    used += w;
    out.push_back(c);
  }
  // The CSV's order, but the run's names first and the overrides (last in the CSV) after them.
  std::sort(out.begin(), out.end());
  std::stable_partition(out.begin(), out.end(), [&](std::size_t c) {
    return table.names[c] == "run" || table.names[c] == "run_name" ||
           startsWith(table.names[c], "set:");
  });
  return out;
}

std::string columnList() {
  std::vector<std::array<std::string, 3>> rows;
  const auto unitText = [](const std::string& unit) {
    if (unit.empty()) return std::string("-");
    if (unit == "group") return std::string("m|rad");
    if (unit == "group s") return std::string("m s|rad s");
    return unit;
  };
  for (const RunColumn& c : runColumns())
    rows.push_back({c.name, unitText(c.unit), c.meaning});
  for (const GroupColumn& c : groupColumns())
    rows.push_back({"<group>." + c.name, unitText(c.unit), c.meaning});
  for (const SegmentColumn& c : segmentColumns())
    rows.push_back({"<group>.seg<j>." + c.name, unitText(c.unit), c.meaning});
  rows.push_back({overrideColumnName("<key>"), "-", "the value of --set <key>=VALUE as given"});
  std::size_t w0 = 0, w1 = 0;
  for (const auto& r : rows) {
    w0 = std::max(w0, displayWidth(r[0]));
    w1 = std::max(w1, displayWidth(r[1]));
  }
  std::ostringstream os;
  os << "Columns of `summary` (--columns NAME,...; the CSV has all). <group> is a task group: "
        "<task>, or <task>.position (m) and <task>.orientation (rad) of a link_pose task; "
        "m|rad is the group's unit; <j> numbers a group's set-point segments from 1.\n";
  for (const auto& r : rows)
    os << r[0] << std::string(w0 - displayWidth(r[0]) + 2, ' ') << r[1]
       << std::string(w1 - displayWidth(r[1]) + 2, ' ') << r[2] << "\n";
  return os.str();
}

std::string toCsv(const SummaryTable& table, const std::vector<std::size_t>& columns) {
  std::ostringstream os;
  std::vector<std::string> cells;
  for (std::size_t c : columns)
    cells.push_back(csvText(table.names[c]));
  csvRow(os, cells);
  for (const auto& row : table.rows) {
    cells.clear();
    for (std::size_t c : columns)
      cells.push_back(csvCell(row[c]));
    csvRow(os, cells);
  }
  return os.str();
}

std::string toMarkdown(const SummaryTable& table, const std::vector<std::size_t>& columns) {
  std::ostringstream os;
  std::vector<std::string> cells;
  for (std::size_t c : columns)
    cells.push_back(markdownText(table.names[c]));
  markdownRow(os, cells);
  markdownRow(os, std::vector<std::string>(cells.size(), "---"));
  for (const auto& row : table.rows) {
    cells.clear();
    for (std::size_t c : columns)
      cells.push_back(markdownText(textCell(row[c])));
    markdownRow(os, cells);
  }
  return os.str();
}

std::string toText(const SummaryTable& table, const std::vector<std::size_t>& columns) {
  std::vector<std::size_t> widths;
  for (std::size_t c : columns)
    widths.push_back(columnWidth(table, c));
  std::ostringstream os;
  const auto line = [&](const std::vector<std::string>& cells) {
    std::string l;
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i) l += "  ";
      const std::string pad(widths[i] - displayWidth(cells[i]), ' ');
      // Text left, numbers right, as a reader scans them.
      const bool numeric = !table.rows.empty() &&
                           !std::holds_alternative<std::string>(table.rows.front()[columns[i]]);
      l += numeric ? pad + cells[i] : cells[i] + pad;
    }
    while (!l.empty() && l.back() == ' ')
      l.pop_back();
    os << l << "\n";
  };
  std::vector<std::string> cells;
  for (std::size_t c : columns)
    cells.push_back(table.names[c]);
  line(cells);
  for (const auto& row : table.rows) {
    cells.clear();
    for (std::size_t c : columns)
      cells.push_back(textCell(row[c]));
    line(cells);
  }
  return os.str();
}

std::string toCsv(const std::vector<RunMetrics>& runs) {
  const SummaryTable t = summaryTable(runs);
  std::vector<std::size_t> all(t.names.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    all[i] = i;
  return toCsv(t, all);
}

std::string toMarkdown(const std::vector<RunMetrics>& runs, bool segments) {
  const SummaryTable table = summaryTable(runs);
  std::ostringstream os;
  os << toMarkdown(table, defaultColumns(table));
  if (!segments) return os.str();
  std::vector<std::string> segment_header = {"task", "segment"};
  for (const SegmentColumn& c : segmentColumns())
    segment_header.push_back(c.markdown_header);
  for (const RunMetrics& r : runs) {
    os << "\n### " << markdownText(r.run) << ": set-point segments\n\n";
    markdownRow(os, segment_header);
    markdownRow(os, std::vector<std::string>(segment_header.size(), "---"));
    for (const TaskGroupMetrics& g : r.groups)
      for (std::size_t j = 0; j < g.segments.size(); ++j) {
        std::vector<std::string> row = {markdownText(g.name) + " [" + g.unit + "]",
                                        std::to_string(j + 1)};
        for (const SegmentColumn& c : segmentColumns())
          row.push_back(c.markdown(g.segments[j]));
        markdownRow(os, row);
      }
  }
  return os.str();
}

}  // namespace aiauv
