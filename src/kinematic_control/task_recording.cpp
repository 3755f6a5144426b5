#include "aiauv/kinematic_control/task_recording.hpp"

#include <vector>

#include "aiauv/system/output_layout.hpp"

namespace aiauv {

std::string taskUnitsText(const Task& task, bool rates) {
  const auto unit = [&](int i) {
    return std::string(rates ? task.componentRateUnit(i) : task.componentUnit(i));
  };
  bool uniform = true;
  std::string list;
  for (int i = 0; i < task.dimension(); ++i) {
    uniform = uniform && unit(i) == unit(0);
    list += (i ? ", " : "") + unit(i);
  }
  return uniform && task.dimension() > 0 ? unit(0) : list;
}

void writeTaskAttributes(RecordSink& sink, const RobotModel& model, const Task& task,
                         int stack_index) {
  using A = OutputAttribute;
  const std::string group = outputPath(OutputGroup::kTask, task.name());
  std::vector<std::string> names, units, rate_units;
  for (int i = 0; i < task.dimension(); ++i) {
    names.push_back(task.componentName(i));
    units.emplace_back(task.componentUnit(i));
    rate_units.emplace_back(task.componentRateUnit(i));
  }
  sink.setAttribute(group, outputAttributeName(A::kTaskType), toString(task.spec().type));
  sink.setAttributeStrings(group, outputAttributeName(A::kTaskComponentNames), names);
  sink.setAttributeStrings(group, outputAttributeName(A::kTaskUnits), units);
  sink.setAttributeStrings(group, outputAttributeName(A::kTaskRateUnits), rate_units);
  if (task.spec().type != TaskType::kJointConfiguration && task.spec().type != TaskType::kPlugin)
    sink.setAttribute(group, outputAttributeName(A::kTaskLink),
                      model.links().at(static_cast<size_t>(task.spec().link)).name);
  sink.setAttribute(group, outputAttributeName(A::kTaskPriority),
                    static_cast<std::int64_t>(task.spec().priority));
  sink.setAttribute(group, outputAttributeName(A::kTaskStackIndex),
                    static_cast<std::int64_t>(stack_index));
}

}  // namespace aiauv
