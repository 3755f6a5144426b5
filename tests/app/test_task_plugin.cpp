// Task plug-ins (include/aiauv/control/task_plugin.hpp, docs/extending.md) through the
// aiauv-sim binary: the built-in joint_configuration task written as a plug-in
// (tests/plugins/joint_task_plugin.cpp) gives the built-in task's run on the paper's fig2 stack,
// the run file records the library, and every failure of the loader has its message, exit code
// 3 and leaves nothing under the output name.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "aiauv/app/exit_codes.hpp"
#include "aiauv/io/hdf5_reader.hpp"
#include "app/plugin_library.hpp"
#include "support/sim_support.hpp"

namespace aiauv::test {
namespace {

bool contains(const std::string& text, const std::string& fragment) {
  return text.find(fragment) != std::string::npos;
}

// joints 3 and 4 (joint4, joint5), priority 3 under the paper's three tasks.
const char* const kBuiltInJointTask =
    "  - name: joints\n"
    "    type: joint_configuration\n"
    "    components: [joint4, joint5]\n";

std::string pluginJointTask(const std::string& library, const std::string& params) {
  return "  - name: joints\n"
         "    type: plugin\n"
         "    library: " + library + "\n"
         "    params: " + params + "\n";
}

const char* const kJointTaskRest =
    "    gain: [0.5, 0.5]\n"
    "    priority: 3\n"
    "    setpoints:\n"
    "      - {time_s: 0, value: [0.0, 0.0]}\n"
    "      - {time_s: 0.5, value: [0.15, -0.1]}\n";

/// fig2_smc (robot, the paper's three tasks plus `joint_task`, SMC), 1 s of RK4, in dir.
std::string fig2With(const TempDir& dir, const std::string& joint_task,
                     const std::string& controller_extra = "") {
  const std::string tasks = readTextFile(sourcePath("configs/tasks/paper_three_tasks.yaml"));
  dir.write("tasks.yaml", tasks + joint_task + kJointTaskRest);
  return "name: task_plugin_probe\n"
         "robot: " + sourcePath("configs/robots/eelume_table1.yaml") + "\n"
         "kinematic_control: tasks.yaml\n"
         "duration_s: 1\n"
         "integrator: {method: rk4, step_s: 1.0e-3}\n"
         "output: {rate_hz: 20}\n"
         "controller:\n"
         "  type: smc\n"
         "  gains:\n"
         "    k:   [50, 50, 50, 50, 50, 50, 75, 75, 75, 75, 75, 75, 75, 75]\n"
         "    k_d: [30, 30, 30, 30, 30, 30, 45, 45, 45, 45, 45, 45, 45, 45]\n"
         "    phi: 0.07\n"
         "  allocation: {mode: damped, damping: 0.02}\n" + controller_extra;
}

const std::string kPlugin = AIAUV_TEST_JOINT_TASK_PLUGIN;

TEST(TaskPlugin, JointTaskPluginReproducesTheBuiltInJointTask) {
  TempDir dir;
  dir.write("builtin.yaml", fig2With(dir, kBuiltInJointTask));
  const CliResult builtin = runCli({"run", "builtin.yaml", "-q", "-o", "builtin.h5"}, dir.path());
  ASSERT_EQ(builtin.exit_code, 0) << builtin.output;
  dir.write("plugin.yaml", fig2With(dir, pluginJointTask(kPlugin, "{first: 3, count: 2}")));
  const CliResult plugin = runCli({"run", "plugin.yaml", "-q", "-o", "plugin.h5"}, dir.path());
  ASSERT_EQ(plugin.exit_code, 0) << plugin.output;
  // Bit for bit: J_model T^-1 of joint columns is the same selection (0 * x = 0), and the
  // general inverse of a selection equals its scatter exactly.
  // Every signal equal; only the recorded selection differs (the plug-in's own component
  // indices 0 1 against the built-in's joint indices 3 4).
  const CliResult same =
      runCli({"compare", "plugin.h5", "builtin.h5", "--rtol", "0", "--atol", "0"}, dir.path());
  EXPECT_TRUE(contains(same.output, "datasets, 1 differ")) << same.output;
  EXPECT_TRUE(contains(same.output, "DIFF     /tasks/joints/components")) << same.output;

  // The joint task acts: another set-point gives other joint angles.
  dir.write("other.yaml", fig2With(dir, pluginJointTask(kPlugin, "{first: 2, count: 2}")));
  ASSERT_EQ(runCli({"run", "other.yaml", "-q", "-o", "other.h5"}, dir.path()).exit_code, 0);
  EXPECT_NE(runCli({"compare", "other.h5", "builtin.h5", "--rtol", "0", "--atol", "0"},
                   dir.path())
                .exit_code,
            0);

  const Hdf5Reader file(dir.file("plugin.h5"));
  EXPECT_EQ(file.readStringAttribute("/tasks/joints", "type"), "plugin");
  EXPECT_EQ(file.readStringAttribute("/tasks/joints", "plugin_name"), "joint_task_plugin");
  EXPECT_EQ(file.readStringAttribute("/tasks/joints", "plugin_library"), kPlugin);
  EXPECT_EQ(file.readStringAttribute("/tasks/joints", "plugin_library_fnv1a64"),
            app::fnv1a64File(kPlugin));
  EXPECT_EQ(file.readIntAttribute("/tasks/joints", "plugin_interface_version"), 1);
}

TEST(TaskPlugin, ExactZetaRDotUsesThePluginsRatesOrIsRefused) {
  // PID needs zeta_r_dot: exact with the plug-in's rates equals the built-in task's run.
  const std::string pid =
      "controller:\n  type: pid\n  gains: {k_p: 100, k_i: 10, k_d: 1}\n"
      "  allocation: {mode: damped, damping: 0.02}\n";
  const auto scenario = [&](const TempDir& dir, const std::string& task) {
    std::string s = fig2With(dir, task);
    return s.substr(0, s.find("controller:\n")) + pid;
  };
  TempDir dir;
  dir.write("builtin.yaml", scenario(dir, kBuiltInJointTask));
  const CliResult builtin = runCli({"run", "builtin.yaml", "-q", "-o", "builtin.h5"}, dir.path());
  ASSERT_EQ(builtin.exit_code, 0) << builtin.output;
  dir.write("plugin.yaml", scenario(dir, pluginJointTask(kPlugin, "{first: 3, count: 2}")));
  const CliResult plugin = runCli({"run", "plugin.yaml", "-q", "-o", "plugin.h5"}, dir.path());
  ASSERT_EQ(plugin.exit_code, 0) << plugin.output;
  const CliResult close =
      runCli({"compare", "plugin.h5", "builtin.h5", "--rtol", "0", "--atol", "0"}, dir.path());
  EXPECT_TRUE(contains(close.output, "datasets, 1 differ")) << close.output;
  EXPECT_TRUE(contains(close.output, "DIFF     /tasks/joints/components")) << close.output;

  // Without rates: refused at the controller, and central_difference runs.
  TempDir none;
  none.write("s.yaml", scenario(none, pluginJointTask(kPlugin, "{first: 3, count: 2, rates: 0}")));
  const CliResult refused = runCli({"run", "s.yaml", "-o", "out.h5"}, none.path());
  EXPECT_EQ(refused.exit_code, exit_code::kInvalidInput) << refused.output;
  EXPECT_TRUE(contains(refused.output, "controller.type")) << refused.output;
  EXPECT_TRUE(contains(refused.output, "plug-in task 'joints' gives no rates")) << refused.output;
  EXPECT_EQ(none.entries(), (std::vector<std::string>{"s.yaml", "tasks.yaml"}));
  EXPECT_EQ(runCli({"validate", "s.yaml", "--set", "controller.zeta_r_dot=central_difference"},
                   none.path())
                .exit_code,
            0);
}

struct ErrorCase {
  const char* name;
  std::string task;
  std::vector<std::string> fragments;
};

TEST(TaskPlugin, LoadErrorsAreInputErrorsAtTheirKeyAndLeaveNoOutput) {
  const std::vector<ErrorCase> cases = {
      {"missing library", pluginJointTask("no/such/libtask.so", "{first: 3}"),
       {"tasks.yaml:", "tasks[3].library", "plug-in library 'no/such/libtask.so' not found"}},
      {"missing symbol", pluginJointTask(AIAUV_TEST_NO_ENTRY_POINT, "{first: 3}"),
       {"tasks[3].library", "does not export aiauv_task_plugin_v1"}},
      {"a law, not a task", pluginJointTask(AIAUV_TEST_SMC_PLUGIN, "{first: 3}"),
       {"tasks[3].library", "does not export aiauv_task_plugin_v1"}},
      {"wrong component count", pluginJointTask(kPlugin, "{first: 3, count: 3}"),
       {"tasks[3].gain", "expected 3 gains (one per component of task 'joints': joint4 joint5 "
                         "joint6), got a list of 2"}},
      {"no component", pluginJointTask(kPlugin, "{first: 3, count: 0}"),
       {"tasks[3].params", "built a task of 0 components"}},
      {"bad params", pluginJointTask(kPlugin, "{first: 3, cuont: 2}"),
       {"tasks[3].params.cuont", "did you mean 'count'"}},
      {"missing required", pluginJointTask(kPlugin, "{count: 2}"),
       {"tasks[3].params.first", "missing required key 'first'"}},
      {"out of range", pluginJointTask(kPlugin, "{first: 3, rates: 2}"),
       {"tasks[3].params.rates", "must be in [0, 1], got 2"}},
      {"factory refuses", pluginJointTask(kPlugin, "{first: 7, count: 2}"),
       {"tasks[3].params", "refused its parameters: joints 7 .. 8 beyond the model's 8"}},
      {"built-in key", pluginJointTask(kPlugin, "{first: 3}") + "    link: link5\n",
       {"tasks[3].link", "a plugin task has no link"}},
      {"library on a built-in type",
       std::string(kBuiltInJointTask) + "    library: x.so\n",
       {"tasks[3].library", "only a plugin task has library"}},
  };
  for (const ErrorCase& c : cases) {
    SCOPED_TRACE(c.name);
    TempDir dir;
    dir.write("s.yaml", fig2With(dir, c.task));
    const CliResult r = runCli({"run", "s.yaml", "-o", "out.h5"}, dir.path());
    EXPECT_EQ(r.exit_code, exit_code::kInvalidInput) << r.output;
    for (const std::string& f : c.fragments)
      EXPECT_TRUE(contains(r.output, f)) << f << "\n" << r.output;
    EXPECT_EQ(dir.entries(), (std::vector<std::string>{"s.yaml", "tasks.yaml"}));
  }
}

TEST(TaskPlugin, ExceptionDuringTheRunFailsItWithThePluginsMessage) {
  TempDir dir;
  dir.write("s.yaml",
            fig2With(dir, pluginJointTask(kPlugin, "{first: 3, count: 2, throw_at: 0.001}")));
  const CliResult r = runCli({"run", "s.yaml", "-o", "out.h5"}, dir.path());
  EXPECT_EQ(r.exit_code, exit_code::kRunFailed) << r.output;
  EXPECT_TRUE(contains(r.output, "task plug-in 'joint_task_plugin' failed in value: joint beyond "
                                 "the test's limit"))
      << r.output;
  const Hdf5Reader file(dir.file("out.h5"));
  EXPECT_EQ(file.readStringAttribute("/", "status"), "failed");
}

}  // namespace
}  // namespace aiauv::test
