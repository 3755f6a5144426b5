#pragma once
// The schema mechanism (io/config_schema.hpp) with the context of the scenario's readers: a
// scenario section's key may depend on what the scenario has read before it (duration_s) and on
// the robot the section refers to.
#include "io/config_schema.hpp"

namespace aiauv {
struct Scenario;
class RobotModel;
}  // namespace aiauv

namespace aiauv::app {

/// What a reader may consult besides its own section.
struct ReadContext {
  const Scenario* scenario = nullptr;  ///< the scenario as read so far (duration_s, ...)
  const RobotModel* model = nullptr;   ///< the robot the section refers to
};

template <typename S>
using SectionSchema = io::SectionSchema<S, ReadContext>;
template <typename S>
using Field = io::Field<S, ReadContext>;

using io::anyValue;
using io::at;
using io::atLeast;
using io::docNumber;
using io::FieldInfo;
using io::FieldType;
using io::inRange;
using io::Json;
using io::jsonSchema;
using io::kUnbounded;
using io::markdownTable;
using io::Member;
using io::nonNegative;
using io::plausible;
using io::positive;
using io::Range;
using io::SectionInfo;

}  // namespace aiauv::app
