#include "aiauv/system/output_layout.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace aiauv {
namespace {

constexpr const char* kTaskMark = "<task>";

std::string substituteTask(const char* pattern, const std::string& task) {
  std::string path = pattern;
  const std::size_t at = path.find(kTaskMark);
  if (at == std::string::npos) {
    if (!task.empty())
      throw std::logic_error(std::string("output path ") + pattern + " takes no task name");
    return path;
  }
  if (task.empty())
    throw std::logic_error(std::string("output path ") + pattern + " needs a task name");
  return path.replace(at, std::char_traits<char>::length(kTaskMark), task);
}

const OutputComponentRule& componentRule(OutputComponents id) {
  return output_table::kComponents[static_cast<std::size_t>(id)];
}

const char* kindName(OutputKind k) {
  switch (k) {
    case OutputKind::kSeries:
      return "series";
    case OutputKind::kArray:
      return "array";
    case OutputKind::kStrings:
      return "strings";
  }
  return "";
}

const char* unitsRuleName(OutputUnits u) {
  switch (u) {
    case OutputUnits::kFixed:
      return "fixed";
    case OutputUnits::kActuators:
      return "actuators";
    case OutputUnits::kTask:
      return "task";
    case OutputUnits::kTaskRate:
      return "task_rate";
  }
  return "";
}

const char* writerName(OutputWriter w) {
  switch (w) {
    case OutputWriter::kRecorder:
      return "recorder";
    case OutputWriter::kKinematicController:
      return "kinematic controller";
    case OutputWriter::kDynamicController:
      return "velocity-control law";
    case OutputWriter::kGsta:
      return "gsta";
    case OutputWriter::kPid:
      return "pid";
    case OutputWriter::kRunner:
      return "runner";
  }
  return "";
}

const char* objectName(OutputObject o) {
  switch (o) {
    case OutputObject::kRoot:
      return "/";
    case OutputObject::kSeries:
      return "series";
    case OutputObject::kThrust:
      return "thrust";
    case OutputObject::kTask:
      return "/tasks/<task>";
  }
  return "";
}

const char* typeName(OutputValueType t) {
  switch (t) {
    case OutputValueType::kString:
      return "string";
    case OutputValueType::kStrings:
      return "strings";
    case OutputValueType::kFloat:
      return "float";
    case OutputValueType::kInteger:
      return "int";
  }
  return "";
}

const char* sectionName(OutputSection s) {
  switch (s) {
    case OutputSection::kDataset:
      return "dataset";
    case OutputSection::kTask:
      return "task";
    case OutputSection::kStatus:
      return "status";
    case OutputSection::kProvenance:
      return "provenance";
    case OutputSection::kIntegrator:
      return "integrator";
  }
  return "";
}

const char* extentMeaning(OutputExtent e) {
  switch (e) {
    case OutputExtent::kNone:
      return "";
    case OutputExtent::kJoints:
      return "number of joints";
    case OutputExtent::kLinks:
      return "number of links";
    case OutputExtent::kThrusters:
      return "number of thrusters (thrusters, rotors, torque sources)";
    case OutputExtent::kVelocities:
      return "dimension of zeta and tau";
    case OutputExtent::kInputs:
      return "thrusters and joints";
    case OutputExtent::kTwiceVelocities:
      return "two states per velocity";
    case OutputExtent::kTaskDimension:
      return "dimension of task i";
    case OutputExtent::kTasks:
      return "number of tasks";
    case OutputExtent::kOverrides:
      return "number of --set overrides";
    case OutputExtent::kOne:
    case OutputExtent::kThree:
    case OutputExtent::kFour:
      return "fixed";
  }
  return "";
}

/// A JSON string literal.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::vector<std::string> words(const char* text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}

std::string stringList(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i ? ", " : "") + quoted(items[i]);
  return out + "]";
}

std::string componentsJson(OutputComponents id) {
  const OutputComponentRule& r = componentRule(id);
  if (id == OutputComponents::kNone) return "null";
  std::vector<std::string> fields;
  fields.push_back("\"names\": " + stringList(words(r.names)));
  std::vector<std::string> then;
  for (const OutputDataset d : {r.then_first, r.then_second})
    if (d != OutputDataset::kCount) then.push_back(outputDataset(d).path);
  fields.push_back("\"then\": " + stringList(then));
  fields.push_back("\"unit_split\": " + std::to_string(r.unit_split));
  const auto attribute = [](OutputAttribute a) {
    return a == OutputAttribute::kCount ? std::string("null") : quoted(outputAttributeName(a));
  };
  fields.push_back("\"group_names_attribute\": " + attribute(r.group_names));
  fields.push_back("\"group_units_attribute\": " + attribute(r.group_units));
  fields.push_back("\"units_attribute\": " + attribute(r.own_units));
  fields.push_back(std::string("\"task_names\": ") + (r.task_names ? "true" : "false"));
  std::string out = "{";
  for (std::size_t i = 0; i < fields.size(); ++i)
    out += (i ? ", " : "") + fields[i];
  return out + "}";
}

}  // namespace

std::string outputPath(OutputDataset id, const std::string& task) {
  return substituteTask(outputDataset(id).path, task);
}

std::string outputPath(OutputGroup id, const std::string& task) {
  return substituteTask(outputGroup(id).path, task);
}

int outputExtentSize(OutputExtent extent, const OutputSizes& s) {
  switch (extent) {
    case OutputExtent::kNone:
      return 0;
    case OutputExtent::kJoints:
      return s.joints;
    case OutputExtent::kLinks:
      return s.links;
    case OutputExtent::kThrusters:
      return s.thrusters;
    case OutputExtent::kVelocities:
      return 6 + s.joints;
    case OutputExtent::kInputs:
      return s.thrusters + s.joints;
    case OutputExtent::kTwiceVelocities:
      return 2 * (6 + s.joints);
    case OutputExtent::kTaskDimension:
      return s.task_dimension;
    case OutputExtent::kTasks:
      return s.tasks;
    case OutputExtent::kOverrides:
      return s.overrides;
    case OutputExtent::kOne:
      return 1;
    case OutputExtent::kThree:
      return 3;
    case OutputExtent::kFour:
      return 4;
  }
  return 0;
}

const char* outputExtentSymbol(OutputExtent extent) {
  switch (extent) {
    case OutputExtent::kNone:
      return "";
    case OutputExtent::kJoints:
      return "n";
    case OutputExtent::kLinks:
      return "L";
    case OutputExtent::kThrusters:
      return "k";
    case OutputExtent::kVelocities:
      return "6+n";
    case OutputExtent::kInputs:
      return "k+n";
    case OutputExtent::kTwiceVelocities:
      return "2(6+n)";
    case OutputExtent::kTaskDimension:
      return "m_i";
    case OutputExtent::kTasks:
      return "T";
    case OutputExtent::kOverrides:
      return "o";
    case OutputExtent::kOne:
      return "1";
    case OutputExtent::kThree:
      return "3";
    case OutputExtent::kFour:
      return "4";
  }
  return "";
}

std::vector<int> outputShape(OutputDataset id, const OutputSizes& sizes) {
  std::vector<int> shape;
  for (const OutputExtent e : outputDataset(id).shape) {
    if (e == OutputExtent::kNone) break;
    shape.push_back(outputExtentSize(e, sizes));
  }
  return shape;
}

bool findOutputDataset(const std::string& path, OutputDataset* id, std::string* task) {
  for (const OutputDatasetSpec& spec : output_table::kDatasets) {
    const std::string pattern = spec.path;
    const std::size_t at = pattern.find(kTaskMark);
    std::string name;
    if (at == std::string::npos) {
      if (path != pattern) continue;
    } else {
      const std::string head = pattern.substr(0, at);
      const std::string tail = pattern.substr(at + std::char_traits<char>::length(kTaskMark));
      if (path.size() <= head.size() + tail.size() || path.compare(0, head.size(), head) != 0 ||
          path.compare(path.size() - tail.size(), tail.size(), tail) != 0)
        continue;
      name = path.substr(head.size(), path.size() - head.size() - tail.size());
      if (name.find('/') != std::string::npos) continue;
    }
    if (id) *id = spec.id;
    if (task) *task = name;
    return true;
  }
  return false;
}

namespace {

std::string declaredUnits(const OutputDatasetSpec& spec, const OutputDeclaration& d) {
  if (spec.units_rule == OutputUnits::kFixed) {
    if (!d.units.empty())
      throw std::logic_error(std::string(spec.path) + ": the layout fixes its units");
    return spec.units;
  }
  if (d.units.empty())
    throw std::logic_error(std::string(spec.path) + ": units required (" + spec.units + ")");
  return d.units;
}

}  // namespace

int declareOutput(RecordSink& sink, OutputDataset id, const OutputSizes& sizes,
                  const OutputDeclaration& d) {
  const OutputDatasetSpec& spec = outputDataset(id);
  if (spec.kind != OutputKind::kSeries)
    throw std::logic_error(std::string(spec.path) + " is not a time series");
  const std::string description = d.detail.empty()
                                      ? std::string(spec.description)
                                      : std::string(spec.description) + " (" + d.detail + ")";
  return sink.declare(outputPath(id, d.task), outputShape(id, sizes), declaredUnits(spec, d),
                      description);
}

void writeOutputArray(RecordSink& sink, OutputDataset id, const OutputSizes& sizes,
                      const std::vector<double>& data, const OutputDeclaration& d) {
  const OutputDatasetSpec& spec = outputDataset(id);
  if (spec.kind != OutputKind::kArray)
    throw std::logic_error(std::string(spec.path) + " is not a numeric array");
  const std::vector<int> shape = outputShape(id, sizes);
  std::size_t n = 1;
  for (const int e : shape)
    n *= static_cast<std::size_t>(e);
  if (n != data.size())
    throw std::logic_error(std::string(spec.path) + ": " + std::to_string(data.size()) +
                           " values for a shape of " + std::to_string(n));
  sink.writeArray(outputPath(id, d.task), data, shape, declaredUnits(spec, d));
}

void writeOutputStrings(RecordSink& sink, OutputDataset id, const std::vector<std::string>& values,
                        const std::string& task) {
  const OutputDatasetSpec& spec = outputDataset(id);
  if (spec.kind != OutputKind::kStrings)
    throw std::logic_error(std::string(spec.path) + " is not a string dataset");
  sink.writeStrings(outputPath(id, task), values);
}

std::string outputLayoutJson() {
  std::ostringstream os;
  os << "{\n  \"kind\": \"output\",\n  \"layout_version\": 1,\n";
  os << "  \"task_placeholder\": " << quoted(kTaskMark) << ",\n";
  os << "  \"extents\": {\n    \"N\": \"number of recorded samples (the first dimension of a "
        "series)\"";
  for (int e = static_cast<int>(OutputExtent::kJoints); e <= static_cast<int>(OutputExtent::kFour);
       ++e) {
    const auto extent = static_cast<OutputExtent>(e);
    os << ",\n    " << quoted(outputExtentSymbol(extent)) << ": " << quoted(extentMeaning(extent));
  }
  os << "\n  },\n  \"groups\": [";
  bool first = true;
  for (const OutputGroupSpec& g : output_table::kGroups) {
    os << (first ? "\n" : ",\n") << "    {\"path\": " << quoted(g.path)
       << ", \"content\": " << quoted(g.content) << "}";
    first = false;
  }
  os << "\n  ],\n  \"datasets\": [";
  first = true;
  for (const OutputDatasetSpec& d : output_table::kDatasets) {
    std::vector<std::string> shape;
    if (d.kind == OutputKind::kSeries) shape.emplace_back("N");
    for (const OutputExtent e : d.shape)
      if (e != OutputExtent::kNone)
        shape.emplace_back(outputExtentSymbol(e));
      else
        break;
    os << (first ? "\n" : ",\n") << "    {\"key\": " << quoted(d.key)
       << ", \"path\": " << quoted(d.path) << ", \"kind\": " << quoted(kindName(d.kind))
       << ", \"shape\": " << stringList(shape) << ", \"units\": " << quoted(d.units)
       << ", \"units_rule\": " << quoted(unitsRuleName(d.units_rule))
       << ",\n     \"components\": " << componentsJson(d.components)
       << ",\n     \"description\": " << quoted(d.description)
       << ", \"written_by\": " << quoted(writerName(d.writer))
       << ", \"present\": " << quoted(d.present) << ", \"fixed\": " << (d.fixed ? "true" : "false")
       << "}";
    first = false;
  }
  os << "\n  ],\n  \"attributes\": [";
  first = true;
  for (const OutputAttributeSpec& a : output_table::kAttributes) {
    os << (first ? "\n" : ",\n") << "    {\"object\": " << quoted(objectName(a.object))
       << ", \"name\": " << quoted(a.name) << ", \"type\": " << quoted(typeName(a.type))
       << ", \"section\": " << quoted(sectionName(a.section))
       << ", \"content\": " << quoted(a.content) << "}";
    first = false;
  }
  os << "\n  ]\n}\n";
  return os.str();
}

}  // namespace aiauv
