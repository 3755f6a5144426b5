// The run file's layout (include/aiauv/system/output_layout.hpp) against the files runs write:
// every dataset and attribute of a run is in the table with the table's shape, kind, units and
// description, every dataset the table says a run always has is there, and the exported JSON
// says the same as the table.
#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aiauv/app/scenario_loader.hpp"
#include "aiauv/app/scenario_runner.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "aiauv/system/output_layout.hpp"
#include "support/mini_json.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

using D = OutputDataset;

/// A sink that keeps what is declared and written, by path.
class MemorySink : public RecordSink {
 public:
  struct Series {
    std::vector<int> shape;
    std::string units, description;
  };
  std::map<std::string, Series> series;
  std::map<std::string, std::vector<int>> arrays;
  std::map<std::string, std::vector<std::string>> strings;

  int declare(const std::string& path, const std::vector<int>& shape, const std::string& units,
              const std::string& description) override {
    series[path] = {shape, units, description};
    return static_cast<int>(series.size()) - 1;
  }
  void put(int, const double*) override {}
  void setAttribute(const std::string&, const std::string&, const std::string&) override {}
  void setAttribute(const std::string&, const std::string&, double) override {}
  void setAttribute(const std::string&, const std::string&, std::int64_t) override {}
  void setAttributeStrings(const std::string&, const std::string&,
                           const std::vector<std::string>&) override {}
  void writeStrings(const std::string& path, const std::vector<std::string>& values) override {
    strings[path] = values;
  }
  void writeArray(const std::string& path, const std::vector<double>&, const std::vector<int>& dims,
                  const std::string&) override {
    arrays[path] = dims;
  }
  void flush() override {}
};

TEST(OutputLayout, PathsSubstituteTheTaskAndAreFoundBack) {
  EXPECT_EQ(outputPath(D::kTime), "/time");
  EXPECT_EQ(outputPath(D::kTaskError, "centre_pose"), "/tasks/centre_pose/error");
  EXPECT_EQ(outputPath(OutputGroup::kTask, "a"), "/tasks/a");
  EXPECT_THROW(outputPath(D::kTaskError), std::logic_error);
  EXPECT_THROW(outputPath(D::kTime, "a"), std::logic_error);

  OutputDataset id = D::kCount;
  std::string task;
  ASSERT_TRUE(findOutputDataset("/tasks/front_orientation/reference_rate", &id, &task));
  EXPECT_EQ(id, D::kTaskReferenceRate);
  EXPECT_EQ(task, "front_orientation");
  ASSERT_TRUE(findOutputDataset("/actuators/thrust", &id, &task));
  EXPECT_EQ(id, D::kThrust);
  EXPECT_EQ(task, "");
  EXPECT_FALSE(findOutputDataset("/tasks/a/b/error", &id));
  EXPECT_FALSE(findOutputDataset("/tasks//error", &id));
  EXPECT_FALSE(findOutputDataset("/actuators/thrust_x", &id));
  // Every row's path finds its own row (no pattern shadows another).
  for (const OutputDatasetSpec& spec : output_table::kDatasets) {
    const std::string path = spec.path;
    const bool per_task = path.find("<task>") != std::string::npos;
    ASSERT_TRUE(findOutputDataset(per_task ? outputPath(spec.id, "t") : path, &id)) << path;
    EXPECT_EQ(id, spec.id) << path;
  }
}

TEST(OutputLayout, DeclarationsTakeShapeUnitsAndDescriptionFromTheTable) {
  MemorySink sink;
  OutputSizes sizes;
  sizes.joints = 2;
  sizes.links = 3;
  sizes.thrusters = 4;
  sizes.task_dimension = 5;
  declareOutput(sink, D::kLinkPosition, sizes);
  EXPECT_EQ(sink.series["/links/position"].shape, (std::vector<int>{3, 3}));
  EXPECT_EQ(sink.series["/links/position"].units, "m");
  declareOutput(sink, D::kSaturated, sizes);
  EXPECT_EQ(sink.series["/actuators/saturated"].shape, (std::vector<int>{6}));
  declareOutput(sink, D::kGstaState, sizes);
  EXPECT_EQ(sink.series["/control/gsta_state"].shape, (std::vector<int>{16}));
  declareOutput(sink, D::kStackedSigmaMin, sizes);
  EXPECT_TRUE(sink.series["/kinematics/stacked_sigma_min"].shape.empty());

  OutputDeclaration d;
  d.task = "a";
  d.units = "m, rad";
  declareOutput(sink, D::kTaskValue, sizes, d);
  EXPECT_EQ(sink.series["/tasks/a/value"].shape, (std::vector<int>{5}));
  EXPECT_EQ(sink.series["/tasks/a/value"].units, "m, rad");
  OutputDeclaration detail;
  detail.detail = "exact";
  declareOutput(sink, D::kZetaRefRate, sizes, detail);
  EXPECT_EQ(sink.series["/control/zeta_ref_rate"].description,
            "d/dt zeta_r along the motion (exact)");

  // Units the table fixes cannot be overridden; units it leaves to the writer must be given.
  OutputDeclaration units;
  units.units = "N";
  EXPECT_THROW(declareOutput(sink, D::kTime, sizes, units), std::logic_error);
  EXPECT_THROW(declareOutput(sink, D::kThrust, sizes), std::logic_error);
  EXPECT_THROW(declareOutput(sink, D::kLinkNames, sizes), std::logic_error);  // not a series
  EXPECT_THROW(writeOutputArray(sink, D::kThrustLimits, sizes, {1.0, 2.0}, units),
               std::logic_error);  // 2 values for k = 4
  writeOutputArray(sink, D::kThrustLimits, sizes, {1, 2, 3, 4}, units);
  EXPECT_EQ(sink.arrays["/model/thrust_limits"], (std::vector<int>{4}));
}

/// Runs a shipped scenario for a few samples.
std::string runShort(TempDir& dir, const std::string& scenario, const std::string& name,
                     std::vector<ScenarioOverride> extra = {}) {
  std::vector<ScenarioOverride> o{{"duration_s", "0.1"}, {"output.rate_hz", "50"}};
  o.insert(o.end(), extra.begin(), extra.end());
  RunOptions options;
  options.output_path = dir.file(name + ".h5");
  options.overrides = {"duration_s=0.1"};
  runScenario(loadScenario(sourcePath(scenario), o), options);
  return options.output_path;
}

OutputSizes sizesOf(const Hdf5Reader& f, const std::string& task) {
  OutputSizes s;
  s.joints = static_cast<int>(f.readStrings("/model/joint_names").size());
  s.links = static_cast<int>(f.readStrings("/model/link_names").size());
  s.thrusters = static_cast<int>(f.readStrings("/model/thruster_names").size());
  if (f.isGroup("/tasks")) s.tasks = static_cast<int>(f.groupMembers("/tasks").size());
  if (!task.empty())
    s.task_dimension =
        static_cast<int>(f.readStringsAttribute("/tasks/" + task, "component_names").size());
  if (f.isDataset("/provenance/overrides"))
    s.overrides = static_cast<int>(f.readStrings("/provenance/overrides").size());
  return s;
}

const OutputAttributeSpec* attributeSpec(OutputObject object, const std::string& name) {
  for (const OutputAttributeSpec& a : output_table::kAttributes)
    if (a.object == object && a.name == name) return &a;
  return nullptr;
}

void expectAttributesDeclared(const Hdf5Reader& f, const std::string& object_path,
                              const std::vector<OutputObject>& objects) {
  for (const std::string& name : f.attributeNames(object_path)) {
    const OutputAttributeSpec* spec = nullptr;
    for (const OutputObject o : objects)
      if (!spec) spec = attributeSpec(o, name);
    ASSERT_NE(spec, nullptr) << f.path() << ": " << object_path << " attribute " << name
                             << " is not in the layout";
    const Hdf5ValueKind kind = f.attributeKind(object_path, name);
    switch (spec->type) {
      case OutputValueType::kString:
        EXPECT_EQ(kind, Hdf5ValueKind::kString) << name;
        EXPECT_TRUE(f.attributeShape(object_path, name).empty()) << name;
        break;
      case OutputValueType::kStrings:
        EXPECT_EQ(kind, Hdf5ValueKind::kString) << name;
        break;
      case OutputValueType::kFloat:
        EXPECT_EQ(kind, Hdf5ValueKind::kFloat) << name;
        break;
      case OutputValueType::kInteger:
        EXPECT_EQ(kind, Hdf5ValueKind::kInteger) << name;
        break;
    }
  }
}

/// Every dataset and attribute of the file is in the layout, as the layout says.
void expectFileFollowsLayout(const std::string& path, bool links) {
  const Hdf5Reader f(path);
  const auto samples = f.shape("/time").at(0);
  std::set<OutputDataset> seen;
  for (const std::string& ds : f.datasetPaths()) {
    OutputDataset id = D::kCount;
    std::string task;
    ASSERT_TRUE(findOutputDataset(ds, &id, &task)) << path << ": " << ds << " not in the layout";
    seen.insert(id);
    const OutputDatasetSpec& spec = outputDataset(id);
    std::vector<std::int64_t> want;
    if (spec.kind == OutputKind::kSeries) want.push_back(samples);
    for (const int e : outputShape(id, sizesOf(f, task)))
      want.push_back(e);
    EXPECT_EQ(f.shape(ds), want) << ds;
    EXPECT_EQ(f.valueKind(ds),
              spec.kind == OutputKind::kStrings ? Hdf5ValueKind::kString : Hdf5ValueKind::kFloat)
        << ds;
    if (spec.kind == OutputKind::kSeries) {
      const std::string description = f.readStringAttribute(ds, "description");
      EXPECT_EQ(description.rfind(spec.description, 0), 0u) << ds << ": " << description;
      if (spec.units_rule == OutputUnits::kFixed) {
        EXPECT_EQ(f.readStringAttribute(ds, "units"), spec.units) << ds;
      }
    }
    expectAttributesDeclared(f, ds, {OutputObject::kSeries, OutputObject::kThrust});
  }
  for (const OutputDatasetSpec& spec : output_table::kDatasets)
    if (spec.writer == OutputWriter::kRecorder && std::string(spec.present) == "always") {
      EXPECT_TRUE(seen.count(spec.id)) << path << ": no " << spec.path;
    }
  for (const D link : {D::kLinkPosition, D::kLinkEuler, D::kLinkQuaternion})
    EXPECT_EQ(seen.count(link) > 0, links) << outputDataset(link).path;
  expectAttributesDeclared(f, "/", {OutputObject::kRoot});
  if (f.isGroup("/tasks"))
    for (const std::string& task : f.groupMembers("/tasks"))
      expectAttributesDeclared(f, "/tasks/" + task, {OutputObject::kTask});
}

TEST(OutputLayout, RunFilesHoldWhatTheLayoutDeclares) {
  TempDir dir;
  expectFileFollowsLayout(runShort(dir, "scenarios/examples/open_loop_surge.yaml", "open_loop"),
                          true);
  expectFileFollowsLayout(runShort(dir, "scenarios/paper/fig3_gsta_fast.yaml", "gsta"), true);
  expectFileFollowsLayout(
      runShort(dir, "scenarios/paper/fig4_pid_fast.yaml", "pid", {{"output.links", "false"}}),
      false);
  const std::string table3 = runShort(dir, "scenarios/paper/fig7_smc_table3_fast.yaml", "table3");
  expectFileFollowsLayout(table3, true);
  EXPECT_TRUE(hasOutput(Hdf5Reader(table3), D::kTaskValuePlant, "centre_pose"));
  expectFileFollowsLayout(
      runShort(dir, "scenarios/kinematic/paper_tasks_kinematic_only.yaml", "kinematic"), true);
}

TEST(OutputLayout, JsonExportListsTheTable) {
  const JsonValue json = parseJson(outputLayoutJson());
  EXPECT_EQ(json["kind"].string, "output");
  const JsonValue& datasets = json["datasets"];
  ASSERT_EQ(datasets.array.size(), static_cast<size_t>(D::kCount));
  for (size_t i = 0; i < datasets.array.size(); ++i) {
    const OutputDatasetSpec& spec = output_table::kDatasets[i];
    EXPECT_EQ(datasets[i]["key"].string, spec.key);
    EXPECT_EQ(datasets[i]["path"].string, spec.path);
    EXPECT_EQ(datasets[i]["units"].string, spec.units);
    EXPECT_EQ(datasets[i]["fixed"].boolean, spec.fixed);
  }
  const JsonValue& links = datasets[static_cast<size_t>(D::kLinkPosition)];
  ASSERT_EQ(links["shape"].array.size(), 3u);
  EXPECT_EQ(links["shape"][0].string, "N");
  EXPECT_EQ(links["shape"][1].string, "L");
  EXPECT_EQ(links["shape"][2].string, "3");
  const JsonValue& velocity = datasets[static_cast<size_t>(D::kVelocity)]["components"];
  ASSERT_EQ(velocity["names"].array.size(), 6u);
  EXPECT_EQ(velocity["names"][0].string, "u");
  EXPECT_EQ(velocity["then"][0].string, "/model/joint_names");
  EXPECT_EQ(velocity["unit_split"].number, 3.0);
  EXPECT_EQ(datasets[static_cast<size_t>(D::kTime)]["components"].kind, JsonValue::Kind::kNull);
  const JsonValue& error = datasets[static_cast<size_t>(D::kTaskError)]["components"];
  EXPECT_EQ(error["group_names_attribute"].string, "component_names");
  EXPECT_EQ(error["group_units_attribute"].string, "units");
  EXPECT_EQ(json["attributes"].array.size(), static_cast<size_t>(OutputAttribute::kCount));
  EXPECT_EQ(json["groups"].array.size(), static_cast<size_t>(OutputGroup::kCount));
}

}  // namespace
}  // namespace aiauv::test
