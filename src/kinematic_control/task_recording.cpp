#include "aiauv/kinematic_control/task_recording.hpp"

#include <vector>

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
  const std::string group = "/tasks/" + task.name();
  std::vector<std::string> names, units, rate_units;
  for (int i = 0; i < task.dimension(); ++i) {
    names.push_back(task.componentName(i));
    units.emplace_back(task.componentUnit(i));
    rate_units.emplace_back(task.componentRateUnit(i));
  }
  sink.setAttribute(group, "type", toString(task.spec().type));
  sink.setAttributeStrings(group, "component_names", names);
  sink.setAttributeStrings(group, "units", units);
  sink.setAttributeStrings(group, "rate_units", rate_units);
  if (task.spec().type != TaskType::kJointConfiguration && task.spec().type != TaskType::kPlugin)
    sink.setAttribute(group, "link", model.links().at(static_cast<size_t>(task.spec().link)).name);
  sink.setAttribute(group, "priority", static_cast<std::int64_t>(task.spec().priority));
  sink.setAttribute(group, "stack_index", static_cast<std::int64_t>(stack_index));
}

}  // namespace aiauv
