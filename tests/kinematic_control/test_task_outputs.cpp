// Self-describing task outputs (docs/output.md, "What a task is"): the task library's component
// names and units, the attributes of /tasks/<name> in real runs (the paper's task types, a joint
// and a position task), `summary` and `compare` reading them, and the summary's column tables.
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/analysis/summary_table.hpp"
#include "aiauv/analysis/hdf5_compare.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/io/hdf5_writer.hpp"
#include "aiauv/io/robot_loader.hpp"
#include "aiauv/analysis/run_metrics.hpp"
#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/kinematic_control/task.hpp"
#include "aiauv/kinematic_control/task_recording.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

using Strings = std::vector<std::string>;

const std::string kTable1 = std::string(AIAUV_SOURCE_DIR) + "/configs/robots/eelume_table1.yaml";

TaskSpec spec(TaskType type, std::vector<int> components, int link = 4) {
  TaskSpec s;
  s.name = "t";
  s.type = type;
  s.link = type == TaskType::kJointConfiguration ? -1 : link;
  s.position_frame = PositionErrorFrame::kInertial;
  s.components = std::move(components);
  s.gain = VecX::Ones(static_cast<Eigen::Index>(s.components.size()));
  return s;
}

Strings names(const Task& t) {
  Strings out;
  for (int i = 0; i < t.dimension(); ++i)
    out.push_back(t.componentName(i));
  return out;
}

Strings units(const Task& t, bool rates = false) {
  Strings out;
  for (int i = 0; i < t.dimension(); ++i)
    out.emplace_back(rates ? t.componentRateUnit(i) : t.componentUnit(i));
  return out;
}

TEST(TaskLibrary, NamesTheTypesAndComponentsOfEveryTaskType) {
  const RobotModel model = loadRobotModel(kTable1);
  EXPECT_EQ(taskTypeNames(),
            (Strings{"link_pose", "link_position", "link_orientation", "joint_configuration",
                     "plugin"}));
  EXPECT_TRUE(taskComponentNames(TaskType::kPlugin, model).empty());  // the plug-in names them
  EXPECT_EQ(toString(TaskType::kLinkOrientation), "link_orientation");
  EXPECT_EQ(taskComponentNames(TaskType::kLinkPose, model),
            (Strings{"x", "y", "z", "roll", "pitch", "yaw"}));
  EXPECT_EQ(taskComponentNames(TaskType::kLinkPosition, model), (Strings{"x", "y", "z"}));
  EXPECT_EQ(taskComponentNames(TaskType::kLinkOrientation, model),
            (Strings{"roll", "pitch", "yaw"}));
  const Strings joints = taskComponentNames(TaskType::kJointConfiguration, model);
  ASSERT_EQ(joints.size(), 8u);
  EXPECT_EQ(joints[2], model.joints()[2].name);

  const Task pose(model, spec(TaskType::kLinkPose, {0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(names(pose), (Strings{"x", "y", "z", "roll", "pitch", "yaw"}));
  EXPECT_EQ(units(pose), (Strings{"m", "m", "m", "rad", "rad", "rad"}));
  EXPECT_EQ(units(pose, true), (Strings{"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"}));
  EXPECT_EQ(taskUnitsText(pose), "m, m, m, rad, rad, rad");
  EXPECT_EQ(taskUnitsText(pose, true), "m/s, m/s, m/s, rad/s, rad/s, rad/s");

  // A selection keeps the given order: the columns of the datasets.
  const Task partial_pose(model, spec(TaskType::kLinkPose, {5, 0}));
  EXPECT_EQ(names(partial_pose), (Strings{"yaw", "x"}));
  EXPECT_EQ(units(partial_pose), (Strings{"rad", "m"}));

  const Task orientation(model, spec(TaskType::kLinkOrientation, {1, 2}));
  EXPECT_EQ(names(orientation), (Strings{"pitch", "yaw"}));
  EXPECT_EQ(taskUnitsText(orientation), "rad");
  EXPECT_EQ(taskUnitsText(orientation, true), "rad/s");

  const Task position(model, spec(TaskType::kLinkPosition, {2}));
  EXPECT_EQ(names(position), (Strings{"z"}));
  EXPECT_EQ(taskUnitsText(position), "m");

  const Task joint(model, spec(TaskType::kJointConfiguration, {6, 1}));
  EXPECT_EQ(names(joint), (Strings{model.joints()[6].name, model.joints()[1].name}));
  EXPECT_EQ(units(joint), (Strings{"rad", "rad"}));
}

/// summary's groups of the paper's stack, in the stack's order, with their units.
void expectPaperGroups(const RunMetrics& m) {
  ASSERT_EQ(m.groups.size(), 4u);
  const char* names[] = {"centre_pose.position", "centre_pose.orientation", "front_orientation",
                         "back_orientation"};
  const char* units[] = {"m", "rad", "rad", "rad"};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(m.groups[i].name, names[i]);
    EXPECT_EQ(m.groups[i].unit, units[i]);
  }
}

// The paper's stack (link_pose, two link_orientation tasks) on the Table 3 plant with the
// Table 1 controller model, so that value_plant is recorded too.
TEST(TaskOutputs, PaperTasksDescribeThemselves) {
  TempDir dir;
  RunOptions options;
  options.output_path = dir.file("t3.h5");
  const Scenario sc = loadScenario(sourcePath("scenarios/paper/fig7_smc_table3_fast.yaml"),
                                   {{"duration_s", "0.2"}, {"output.links", "false"}});
  ASSERT_EQ(runScenario(sc, options).run.status, RunStatus::kCompleted);
  const Hdf5Reader f(options.output_path);

  const std::string centre = "/tasks/centre_pose";
  EXPECT_EQ(f.attributeKind(centre, "type"), Hdf5ValueKind::kString);
  EXPECT_EQ(f.readStringAttribute(centre, "type"), "link_pose");
  EXPECT_EQ(f.readStringsAttribute(centre, "component_names"),
            (Strings{"x", "y", "z", "roll", "pitch", "yaw"}));
  EXPECT_EQ(f.readStringsAttribute(centre, "units"),
            (Strings{"m", "m", "m", "rad", "rad", "rad"}));
  EXPECT_EQ(f.readStringsAttribute(centre, "rate_units"),
            (Strings{"m/s", "m/s", "m/s", "rad/s", "rad/s", "rad/s"}));
  EXPECT_EQ(f.readStringAttribute(centre, "link"), "link5");
  EXPECT_EQ(f.readIntAttribute(centre, "priority"), 1);
  EXPECT_EQ(f.readIntAttribute(centre, "stack_index"), 0);
  for (const std::string series : {"value", "setpoint", "reference", "error", "value_plant"})
    EXPECT_EQ(f.readStringAttribute(centre + "/" + series, "units"), "m, m, m, rad, rad, rad")
        << series;
  EXPECT_EQ(f.readStringAttribute(centre + "/reference_rate", "units"),
            "m/s, m/s, m/s, rad/s, rad/s, rad/s");

  for (const auto& [task, link, index] :
       {std::tuple{"front_orientation", "link9", 1}, std::tuple{"back_orientation", "link1", 2}}) {
    const std::string base = std::string("/tasks/") + task;
    EXPECT_EQ(f.readStringAttribute(base, "type"), "link_orientation") << task;
    EXPECT_EQ(f.readStringsAttribute(base, "component_names"), (Strings{"pitch", "yaw"}));
    EXPECT_EQ(f.readStringsAttribute(base, "units"), (Strings{"rad", "rad"}));
    EXPECT_EQ(f.readStringsAttribute(base, "rate_units"), (Strings{"rad/s", "rad/s"}));
    EXPECT_EQ(f.readStringAttribute(base, "link"), link);
    EXPECT_EQ(f.readIntAttribute(base, "priority"), 2);
    EXPECT_EQ(f.readIntAttribute(base, "stack_index"), index);
    EXPECT_EQ(f.readStringAttribute(base + "/value_plant", "units"), "rad");
    EXPECT_EQ(f.readStringAttribute(base + "/reference_rate", "units"), "rad/s");
  }

  // summary reads them: the paper's groups, in the stack's order.
  const RunMetrics m = computeRunMetrics(f, MetricsOptions{});
  expectPaperGroups(m);
}

// A joint task and a position task, listed against the alphabet (HDF5 lists groups sorted).
const char* kJointScenario = R"(name: joint_and_position
robot: ROBOT
controller: {type: kinematic_only}
duration_s: 0.2
integrator: {method: rk4, step_s: 0.01}
output: {rate_hz: 20, links: false}
kinematic_control:
  coordinate_link: link5
  tasks:
    - name: z_height
      type: link_position
      link: link9
      position_frame: inertial
      components: [z, x]
      gain: [0.5, 0.5]
      priority: 1
      setpoints: [{time_s: 0, value: [0.1, 2.8]}]
    - name: a_joints
      type: joint_configuration
      components: [joint4, joint2]
      gain: [0.5, 0.5]
      priority: 2
      setpoints: [{time_s: 0, value: [0.2, -0.1]}]
)";

TEST(TaskOutputs, JointAndPositionTasksDescribeThemselves) {
  TempDir dir;
  std::string yaml = kJointScenario;
  yaml.replace(yaml.find("ROBOT"), 5, kTable1);
  const std::string scenario = dir.write("joints.yaml", yaml);
  RunOptions options;
  options.output_path = dir.file("joints.h5");
  ASSERT_EQ(runScenario(loadScenario(scenario, {}), options).run.status,
            RunStatus::kCompleted);
  const Hdf5Reader f(options.output_path);

  EXPECT_EQ(f.readStringAttribute("/tasks/a_joints", "type"), "joint_configuration");
  EXPECT_EQ(f.readStringsAttribute("/tasks/a_joints", "component_names"),
            (Strings{"joint4", "joint2"}));
  EXPECT_EQ(f.readStringsAttribute("/tasks/a_joints", "units"), (Strings{"rad", "rad"}));
  EXPECT_EQ(f.readStringsAttribute("/tasks/a_joints", "rate_units"),
            (Strings{"rad/s", "rad/s"}));
  EXPECT_FALSE(f.hasAttribute("/tasks/a_joints", "link"));  // a joint task has none
  EXPECT_EQ(f.readIntAttribute("/tasks/a_joints", "stack_index"), 1);
  EXPECT_EQ(f.readStringAttribute("/tasks/a_joints/value", "units"), "rad");

  EXPECT_EQ(f.readStringAttribute("/tasks/z_height", "type"), "link_position");
  EXPECT_EQ(f.readStringsAttribute("/tasks/z_height", "component_names"), (Strings{"z", "x"}));
  EXPECT_EQ(f.readStringsAttribute("/tasks/z_height", "units"), (Strings{"m", "m"}));
  EXPECT_EQ(f.readStringAttribute("/tasks/z_height", "link"), "link9");
  EXPECT_EQ(f.readIntAttribute("/tasks/z_height", "stack_index"), 0);
  EXPECT_EQ(f.readStringAttribute("/tasks/z_height/reference_rate", "units"), "m/s");

  const RunMetrics m = computeRunMetrics(f, MetricsOptions{});
  ASSERT_EQ(m.groups.size(), 2u);
  EXPECT_EQ(m.groups[0].name, "z_height");  // the stack's order, not the alphabet's
  EXPECT_EQ(m.groups[0].unit, "m");
  EXPECT_EQ(m.groups[1].name, "a_joints");
  EXPECT_EQ(m.groups[1].unit, "rad");
}

// ---- summary from the attributes alone, and on old files ---------------------------------

constexpr int kSamples = 101;  // 1 s at 100 Hz

/// A run file with one 6-component task "pose" (value 0, set-point 1 on every column) and the
/// given group attributes, without any provenance YAML.
void writeTaskFile(const std::string& path, const Strings& units, const std::string& type,
                   const Strings& component_names = {}) {
  Hdf5Writer w(path, 32, 1);
  const int time = w.addSeries("/time", {}, "s", "");
  const int m = static_cast<int>(units.size());
  std::vector<int> ch;
  for (const char* s : {"setpoint", "value", "reference", "error"})
    ch.push_back(w.addSeries(std::string("/tasks/pose/") + s, {m}, "", ""));
  if (!type.empty()) w.setAttribute("/tasks/pose", "type", type);
  if (!units.empty()) w.setAttributeStrings("/tasks/pose", "units", units);
  if (!component_names.empty())
    w.setAttributeStrings("/tasks/pose", "component_names", component_names);
  const std::vector<double> one(static_cast<size_t>(m), 1.0), zero(static_cast<size_t>(m), 0.0);
  for (int k = 0; k < kSamples; ++k) {
    const double t = 0.01 * k;
    w.append(time, &t);
    w.append(ch[0], one.data());
    w.append(ch[1], zero.data());
    w.append(ch[2], one.data());
    w.append(ch[3], one.data());
  }
  w.close();
}

TEST(TaskOutputs, SummaryGroupsComponentsByTheirUnits) {
  TempDir dir;
  // No provenance: only the attributes can tell positions from angles.
  writeTaskFile(dir.file("pose.h5"), {"m", "m", "m", "rad", "rad", "rad"}, "link_pose");
  const RunMetrics m = computeRunMetrics(Hdf5Reader(dir.file("pose.h5")), MetricsOptions{});
  ASSERT_EQ(m.groups.size(), 2u);
  EXPECT_EQ(m.groups[0].name, "pose.position");
  EXPECT_EQ(m.groups[0].unit, "m");
  EXPECT_EQ(m.groups[0].columns, (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(m.groups[1].name, "pose.orientation");
  EXPECT_EQ(m.groups[1].unit, "rad");
  EXPECT_NEAR(m.groups[1].final_error, std::sqrt(3.0), 1e-12);

  // Joint angles are rad too, but a group of their own kind.
  writeTaskFile(dir.file("joints.h5"), {"rad", "rad"}, "joint_configuration");
  const RunMetrics j = computeRunMetrics(Hdf5Reader(dir.file("joints.h5")), MetricsOptions{});
  ASSERT_EQ(j.groups.size(), 1u);
  EXPECT_EQ(j.groups[0].name, "pose");
  EXPECT_EQ(j.groups[0].unit, "rad");

}

TEST(TaskOutputs, SummaryOfAnOldFileReadsTheProvenance) {
  // tests/data holds files written before the task attributes existed.
  const Hdf5Reader old(sourcePath("tests/data/paper_short/fig2_smc.h5"));
  ASSERT_FALSE(old.hasAttribute("/tasks/centre_pose", "type"));
  const RunMetrics m = computeRunMetrics(old, MetricsOptions{});
  expectPaperGroups(m);
}

TEST(TaskOutputs, CompareNamesTheWorstComponent) {
  TempDir dir;
  const Strings names = {"x", "y", "z", "roll", "pitch", "yaw"};
  writeTaskFile(dir.file("a.h5"), {"m", "m", "m", "rad", "rad", "rad"}, "link_pose", names);
  // B: the same but the error's pitch column (4) is off at one sample.
  {
    Hdf5Writer w(dir.file("b.h5"), 32, 1);
    const int time = w.addSeries("/time", {}, "s", "");
    std::vector<int> ch;
    for (const char* s : {"setpoint", "value", "reference", "error"})
      ch.push_back(w.addSeries(std::string("/tasks/pose/") + s, {6}, "", ""));
    w.setAttributeStrings("/tasks/pose", "component_names", names);
    const std::vector<double> one(6, 1.0), zero(6, 0.0);
    for (int k = 0; k < kSamples; ++k) {
      const double t = 0.01 * k;
      std::vector<double> error = one;
      if (k == 7) error[4] = 1.5;
      w.append(time, &t);
      w.append(ch[0], one.data());
      w.append(ch[1], zero.data());
      w.append(ch[2], one.data());
      w.append(ch[3], error.data());
    }
    w.close();
  }
  const CompareResult r = compareFiles(dir.file("a.h5"), dir.file("b.h5"));
  ASSERT_EQ(r.differing(), 1);
  const DatasetComparison* error = nullptr;
  for (const DatasetComparison& c : r.datasets)
    if (c.path == "/tasks/pose/error") error = &c;
  ASSERT_NE(error, nullptr);
  EXPECT_EQ(error->worst_index, (std::vector<std::int64_t>{7, 4}));
  EXPECT_EQ(error->worst_component, "pitch");

  const CliResult cli = runCli({"compare", dir.file("a.h5"), dir.file("b.h5"), "-q"}, dir.path());
  EXPECT_EQ(cli.exit_code, 1);
  EXPECT_NE(cli.output.find("worst [7, 4] pitch (t = 0.07)"), std::string::npos) << cli.output;
}

// ---- the summary's column tables ---------------------------------------------------------

/// CSV fields of one line, quotes honoured.
size_t csvFields(const std::string& line) {
  size_t fields = 1;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted) ++fields;
  }
  return fields;
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    out.push_back(text.substr(start, end - start));
  return out;
}

RunMetrics sampleRun() {
  RunMetrics r;
  r.run = "a";
  r.file = "dir/a.h5";
  r.status = "failed";
  r.status_message = "CVODE failed, \"badly\"";  // quoted in the CSV
  r.samples = 12;
  r.peak_thrust_n = 3.0;
  TaskGroupMetrics g;
  g.name = "pose.position";
  g.unit = "m";
  g.iae = 1.0;
  g.segments.resize(2);
  r.groups.push_back(g);
  return r;
}

TEST(SummaryTable, EveryColumnGivesOneHeaderAndOneFieldPerRow) {
  std::set<std::string> seen;
  for (const RunColumn& c : runColumns()) {
    EXPECT_TRUE(seen.insert(c.name).second) << "duplicate column " << c.name;
    ASSERT_TRUE(c.value) << c.name;
    EXPECT_FALSE(c.meaning.empty()) << c.name;  // summary --list-columns explains every column
  }
  const RunMetrics run = sampleRun();
  RunMetrics other;  // no groups, every metric missing
  other.run = "b";
  const std::vector<std::string> csv = splitLines(toCsv({run, other}));
  ASSERT_EQ(csv.size(), 3u);
  const size_t expected =
      runColumns().size() + groupColumns().size() + 2 * segmentColumns().size();
  EXPECT_EQ(csvFields(csv[0]), expected);
  EXPECT_EQ(csvFields(csv[1]), expected) << csv[1];
  EXPECT_EQ(csvFields(csv[2]), expected) << csv[2];
  // One column at a time: its header and the cell of each row are one field each.
  for (const RunColumn& c : runColumns()) {
    EXPECT_EQ(csvFields(csvCell(SummaryValue(c.name))), 1u) << c.name;
    EXPECT_EQ(csvFields(csvCell(c.value(run))), 1u) << c.name;
    EXPECT_EQ(csvFields(csvCell(c.value(other))), 1u) << c.name;
  }
  for (const GroupColumn& c : groupColumns())
    EXPECT_EQ(csvFields(csvCell(c.value(run.groups[0]))), 1u) << c.name;
  for (const SegmentColumn& c : segmentColumns()) {
    EXPECT_EQ(csvFields(csvCell(c.value(run.groups[0].segments[0]))), 1u) << c.name;
    EXPECT_FALSE(c.markdown_header.empty()) << c.name;
  }
  EXPECT_EQ(csv[0].substr(0, 20), "run,file,robot,contr");
  EXPECT_NE(csv[0].find(",pose.position.iae,"), std::string::npos);
  EXPECT_NE(csv[0].find(",pose.position.seg2.steady_error"), std::string::npos);
  EXPECT_NE(csv[1].find(",\"CVODE failed, \"\"badly\"\"\","), std::string::npos) << csv[1];

  // The markdown table: as many cells in every row as in the header.
  const std::vector<std::string> md = splitLines(toMarkdown({run, other}, false));
  ASSERT_EQ(md.size(), 4u);
  const auto cells = [](const std::string& line) {
    size_t bars = 0;
    for (size_t i = 0; i < line.size(); ++i)
      bars += line[i] == '|' && (i == 0 || line[i - 1] != '\\') ? 1 : 0;
    return bars - 1;
  };
  for (const std::string& line : md)
    EXPECT_EQ(cells(line), cells(md[0])) << line;
}

}  // namespace
}  // namespace aiauv::test
