#pragma once
// How a task describes itself in the recorded output (docs/output.md, "What a task is"): the
// attributes of /tasks/<name> and the units strings of its datasets, from the task library.
#include <string>

#include "aiauv/kinematic_control/task.hpp"
#include "aiauv/system/record_sink.hpp"

namespace aiauv {

/// The units string of a task dataset: the one unit when all components share it ("rad"),
/// else the list in column order ("m, m, m, rad, rad, rad"). rates: of the rates ("m/s").
std::string taskUnitsText(const Task& task, bool rates = false);

/// Writes type, component_names, units, rate_units, link (link tasks), priority and
/// stack_index on the group /tasks/<name>, which must exist (a series declared below it).
void writeTaskAttributes(RecordSink& sink, const RobotModel& model, const Task& task,
                         int stack_index);

}  // namespace aiauv
