#include <functional>
#include <stdexcept>
#include <utility>

#include "aiauv/app/schema.hpp"
#include "aiauv/system/output_layout.hpp"
#include "app/controller_schema.hpp"
#include "app/scenario_schema.hpp"
#include "app/study_schema.hpp"
#include "io/robot_schema.hpp"
#include "io/state_schema.hpp"

namespace aiauv {

namespace {

using Sections = std::vector<app::SectionInfo> (*)();

/// The names of a kind's sections.
std::function<std::vector<std::string>()> names(Sections sections) {
  return [sections] {
    std::vector<std::string> out;
    for (const app::SectionInfo& s : sections())
      out.push_back(s.name);
    return out;
  };
}

/// The markdown table of one of sections.
std::function<std::string(const std::string&)> tables(Sections sections) {
  return [sections](const std::string& section) {
    for (const app::SectionInfo& s : sections())
      if (s.name == section) return app::markdownTable(s);
    throw std::invalid_argument("no section '" + section + "'");
  };
}

/// A scenario's sections: the plain ones, then the controller's.
std::vector<app::SectionInfo> scenarioKindSections() {
  std::vector<app::SectionInfo> out = app::scenarioSections();
  for (app::SectionInfo& s : app::controllerSections())
    out.push_back(std::move(s));
  return out;
}

}  // namespace

const std::vector<SchemaKind>& schemaKinds() {
  static const std::vector<SchemaKind> kinds = {
      {"scenario", "scenario files (docs/scenario.md)",
       [] { return app::scenarioJsonSchema().dump(); }, names(&scenarioKindSections),
       tables(&scenarioKindSections)},
      {"robot", "robot files (docs/robot-format.md)", [] { return io::robotJsonSchema().dump(); },
       names(&io::robotSections), tables(&io::robotSections)},
      {"study", "study files (docs/sweeps.md)", [] { return app::studyJsonSchema().dump(); },
       names(&app::studySections), tables(&app::studySections)},
      {"state", "state files and a scenario's initial_state (docs/robot-format.md)",
       [] { return io::stateJsonSchema().dump(); }, names(&io::stateSections),
       tables(&io::stateSections)},
      {"output", "the run file's datasets, groups and attributes (docs/output.md)",
       &outputLayoutJson, nullptr, nullptr},
  };
  return kinds;
}

}  // namespace aiauv
