#include "aiauv/analysis/summary_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <stdexcept>
#include <sstream>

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

std::string controllerLabel(const RunMetrics& r) {
  if (r.controller.empty()) return "–";
  return r.actuation == "ideal" ? r.controller + " (ideal)" : r.controller;
}

/// "a (b)", or "–" when a is missing: the markdown cells that pair two metrics.
std::string paired(double a, const std::string& rest) {
  return std::isnan(a) ? "–" : number(a) + rest;
}

// Column builders: a text, number or count column, optionally in the markdown table.
using Metrics = const RunMetrics&;

RunColumn column(std::string name, std::string unit,
                 std::function<SummaryValue(const RunMetrics&)> value) {
  RunColumn c;
  c.name = std::move(name);
  c.unit = std::move(unit);
  c.value = std::move(value);
  return c;
}

RunColumn text(std::string name, std::string (*get)(Metrics)) {
  return column(std::move(name), "", [get](Metrics r) { return SummaryValue(get(r)); });
}

RunColumn num(std::string name, std::string unit, double (*get)(Metrics)) {
  return column(std::move(name), std::move(unit),
                [get](Metrics r) { return SummaryValue(get(r)); });
}

RunColumn withMarkdown(RunColumn c, MarkdownPlace place, std::string header,
                       std::function<std::string(Metrics)> cell) {
  c.markdown_place = place;
  c.markdown_header = std::move(header);
  c.markdown = std::move(cell);
  return c;
}

constexpr MarkdownPlace kBefore = MarkdownPlace::kBeforeGroups;
constexpr MarkdownPlace kAfter = MarkdownPlace::kAfterGroups;

std::vector<RunColumn> makeRunColumns() {
  return {
      withMarkdown(text("run", [](Metrics r) { return r.run; }), kBefore, "run",
                   [](Metrics r) { return markdownText(r.run); }),
      text("file", [](Metrics r) { return r.file; }),
      withMarkdown(text("robot", [](Metrics r) { return r.robot; }), kBefore, "robot",
                   [](Metrics r) { return markdownText(r.robot); }),
      withMarkdown(text("controller", [](Metrics r) { return r.controller; }), kBefore,
                   "controller", [](Metrics r) { return markdownText(controllerLabel(r)); }),
      text("actuation", [](Metrics r) { return r.actuation; }),
      text("scenario", [](Metrics r) { return r.scenario; }),
      withMarkdown(text("status", [](Metrics r) { return r.status; }), kBefore, "status",
                   [](Metrics r) { return markdownText(r.status); }),
      text("status_message", [](Metrics r) { return r.status_message; }),
      withMarkdown(num("end_time_s", "s", [](Metrics r) { return r.end_time_s; }), kBefore,
                   "t_end [s]", [](Metrics r) { return number(r.end_time_s, 4); }),
      num("duration_s", "s", [](Metrics r) { return r.duration_s; }),
      column("samples", "", [](Metrics r) { return SummaryValue(r.samples); }),
      withMarkdown(num("peak_thrust_n", "N", [](Metrics r) { return r.peak_thrust_n; }), kAfter,
                   "peak \\|f\\| (limit) [N]",
                   [](Metrics r) {
                     return paired(r.peak_thrust_n, " (" + number(r.thrust_limit_n) + ")");
                   }),
      text("peak_thruster", [](Metrics r) { return r.peak_thruster; }),
      num("thrust_limit_n", "N", [](Metrics r) { return r.thrust_limit_n; }),
      num("peak_thrust_ratio", "1", [](Metrics r) { return r.peak_thrust_ratio; }),
      withMarkdown(
          num("thrust_saturation_s", "s", [](Metrics r) { return r.thrust_saturation_s; }),
          kAfter, "sat. [s]",
          [](Metrics r) {
            return paired(r.thrust_saturation_s,
                          " (" + number(100.0 * r.saturation_fraction, 2) + " %)");
          }),
      num("saturation_fraction", "1", [](Metrics r) { return r.saturation_fraction; }),
      num("thrust_effort_n2s", "N^2 s", [](Metrics r) { return r.thrust_effort; }),
      num("thrust_tv_n", "N", [](Metrics r) { return r.thrust_tv; }),
      withMarkdown(num("thrust_tv_rate_n_per_s", "N/s", [](Metrics r) { return r.thrust_tv_rate; }),
                   kAfter, "TV f [N/s]", [](Metrics r) { return number(r.thrust_tv_rate); }),
      num("peak_joint_torque_nm", "N m", [](Metrics r) { return r.peak_joint_torque_nm; }),
      num("joint_saturation_s", "s", [](Metrics r) { return r.joint_saturation_s; }),
      num("joint_effort_n2m2s", "N^2 m^2 s", [](Metrics r) { return r.joint_effort; }),
      num("joint_tv_nm", "N m", [](Metrics r) { return r.joint_tv; }),
      withMarkdown(
          num("joint_tv_rate_nm_per_s", "N m/s", [](Metrics r) { return r.joint_tv_rate; }),
          kAfter, "TV τ_q [N m/s]", [](Metrics r) { return number(r.joint_tv_rate); }),
      withMarkdown(num("alloc_gap_max", "N, N m", [](Metrics r) { return r.alloc_gap_max; }),
                   kAfter, "max ‖τ_err‖ (at) [N, N m]",
                   [](Metrics r) {
                     return paired(r.alloc_gap_max,
                                   " (" + number(r.alloc_gap_time_s, 4) + " s)");
                   }),
      num("alloc_gap_time_s", "s", [](Metrics r) { return r.alloc_gap_time_s; }),
      num("alloc_gap_rms", "N, N m", [](Metrics r) { return r.alloc_gap_rms; }),
      withMarkdown(num("gsta_k1_final_max", "", [](Metrics r) { return r.k1_final_max; }),
                   kAfter, "k1 final max / mean",
                   [](Metrics r) {
                     return paired(r.k1_final_max, " / " + number(r.k1_final_mean));
                   }),
      num("gsta_k1_final_mean", "", [](Metrics r) { return r.k1_final_mean; }),
      withMarkdown(
          num("peak_thrust_required_n", "N", [](Metrics r) { return r.peak_thrust_required_n; }),
          kAfter, "peak \\|f_req\\| (infeasible) [N (s)]",
          [](Metrics r) {
            return paired(r.peak_thrust_required_n, " (" + number(r.infeasible_s) + " s)");
          }),
      num("infeasible_s", "s", [](Metrics r) { return r.infeasible_s; }),
      withMarkdown(num("sigma_min_min", "N/N, N m/N", [](Metrics r) { return r.sigma_min_min; }),
                   kAfter, "min σ(T)", [](Metrics r) { return number(r.sigma_min_min); }),
  };
}

using Group = const TaskGroupMetrics&;
using Segment = const SegmentMetrics&;

std::vector<GroupColumn> makeGroupColumns() {
  return {
      {"iae", "group s", [](Group g) { return SummaryValue(g.iae); }, ""},
      {"peak_error", "group", [](Group g) { return SummaryValue(g.peak_error); }, ""},
      {"final_error", "group", [](Group g) { return SummaryValue(g.final_error); },
       "final ‖e‖"},
      {"max_steady_error", "group", [](Group g) { return SummaryValue(g.max_steady_error); },
       "max e_ss"},
      {"max_settling_s", "s", [](Group g) { return SummaryValue(g.max_settling_s); }, ""},
      {"segments", "",
       [](Group g) { return SummaryValue(static_cast<std::int64_t>(g.segments.size())); }, ""},
  };
}

SegmentColumn segmentNumber(std::string name, std::string unit, double SegmentMetrics::*field,
                            std::string header, int digits = 3) {
  return {std::move(name), std::move(unit),
          [field](Segment s) { return SummaryValue(s.*field); }, std::move(header),
          [field, digits](Segment s) { return number(s.*field, digits); }};
}

std::vector<SegmentColumn> makeSegmentColumns() {
  std::vector<SegmentColumn> c = {
      segmentNumber("start_s", "s", &SegmentMetrics::start_s, "start [s]", 4),
      segmentNumber("end_s", "s", &SegmentMetrics::end_s, "end [s]", 4),
      segmentNumber("step", "group", &SegmentMetrics::step, "step"),
      segmentNumber("band", "group", &SegmentMetrics::band, "band"),
      segmentNumber("iae", "group s", &SegmentMetrics::iae, "IAE"),
      segmentNumber("settling_s", "s", &SegmentMetrics::settling_s, "settling [s]"),
      segmentNumber("steady_error", "group", &SegmentMetrics::steady_error, "e_ss"),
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

std::string toMarkdown(const std::vector<RunMetrics>& runs, bool segments) {
  const auto groups = groupUnion(runs);
  std::vector<const RunColumn*> before, after;
  for (const RunColumn& c : runColumns()) {
    if (c.markdown_place == MarkdownPlace::kBeforeGroups) before.push_back(&c);
    if (c.markdown_place == MarkdownPlace::kAfterGroups) after.push_back(&c);
  }
  std::vector<const GroupColumn*> group_columns;
  for (const GroupColumn& c : groupColumns())
    if (!c.markdown_header.empty()) group_columns.push_back(&c);

  std::vector<std::string> override_keys;
  for (const RunMetrics& r : runs)
    for (const auto& o : r.overrides)
      if (std::find(override_keys.begin(), override_keys.end(), o.first) == override_keys.end())
        override_keys.push_back(o.first);

  std::vector<std::string> header;
  for (const RunColumn* c : before)
    header.push_back(c->markdown_header);
  for (const std::string& k : override_keys)
    header.push_back(markdownText(k));
  for (const GroupColumn* c : group_columns)
    for (const auto& [name, unit] : groups)
      header.push_back(c->markdown_header + " " + name + " [" + unit + "]");
  for (const RunColumn* c : after)
    header.push_back(c->markdown_header);
  std::ostringstream os;
  markdownRow(os, header);
  markdownRow(os, std::vector<std::string>(header.size(), "---"));
  for (const RunMetrics& r : runs) {
    std::vector<std::string> row;
    for (const RunColumn* c : before)
      row.push_back(c->markdown(r));
    for (const std::string& k : override_keys) {
      std::string v;
      for (const auto& o : r.overrides)
        if (o.first == k) v = o.second;
      row.push_back(markdownText(v));
    }
    for (const GroupColumn* c : group_columns)
      for (const auto& g : groups) {
        const TaskGroupMetrics* m = findGroup(r, g.first);
        row.push_back(m ? number(std::get<double>(c->value(*m))) : "–");
      }
    for (const RunColumn* c : after)
      row.push_back(c->markdown(r));
    markdownRow(os, row);
  }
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

std::string overrideColumnName(const std::string& key_path) { return "set:" + key_path; }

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
      throw std::invalid_argument("unknown column '" + n + "'; the columns are: " + all);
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

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

std::vector<std::size_t> defaultTextColumns(const SummaryTable& table, std::size_t width) {
  // Candidates in order of importance; each is taken if it still fits.
  std::vector<std::size_t> wanted;
  const auto add = [&](const std::string& name) {
    for (std::size_t c = 0; c < table.names.size(); ++c)
      if (table.names[c] == name) wanted.push_back(c);
  };
  add("run");
  for (std::size_t c = 0; c < table.names.size(); ++c)
    if (startsWith(table.names[c], "set:")) wanted.push_back(c);
  add("controller");
  add("status");
  add("end_time_s");
  for (std::size_t c = 0; c < table.names.size(); ++c)
    if (endsWith(table.names[c], ".final_error") && table.names[c].find(".seg") == std::string::npos)
      wanted.push_back(c);
  add("peak_thrust_n");
  add("thrust_saturation_s");
  add("thrust_tv_rate_n_per_s");
  for (std::size_t c = 0; c < table.names.size(); ++c)
    if (endsWith(table.names[c], ".max_steady_error")) wanted.push_back(c);

  std::vector<std::size_t> out;
  std::size_t used = 0;
  for (std::size_t c : wanted) {
    const std::size_t w = columnWidth(table, c) + (out.empty() ? 0 : 2);
    if (used + w > width) continue;
    used += w;
    out.push_back(c);
  }
  return out;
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
      const bool numeric = !table.rows.empty() && !std::holds_alternative<std::string>(
                                                      table.rows.front()[columns[i]]);
      l += numeric ? pad + cells[i] : cells[i] + pad;
    }
    while (!l.empty() && l.back() == ' ') l.pop_back();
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
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return toCsv(t, all);
}

}  // namespace aiauv
