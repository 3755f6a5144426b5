#include "aiauv/io/robot_loader.hpp"

#include <string>
#include <optional>
#include <unordered_map>
#include <utility>

#include "aiauv/model/robot_validation.hpp"
#include "io/link_reference.hpp"
#include "io/robot_schema.hpp"
#include "io/robot_yaml.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv {
namespace io {
namespace {

// The keys, their ranges and their readers are declared once in io/robot_schema.cpp; what the
// loader reads itself is what has structure: link references, the tree, a link's joint and hull,
// the keys only some actuator types take, and the defaults that depend on a position.

HydroCoefficients readHydrodynamics(const YamlNode& node, HydroCoefficients coefficients) {
  hydrodynamicsSchema().read(node, coefficients);
  return coefficients;
}

RestoringDescription readRestoring(const YamlNode& node) {
  RestoringDescription r;
  restoringSchema().read(node, r);
  return r;
}

HullDescription readHull(const YamlNode& node) {
  node.expectMap("a map of hull coefficients");
  HullDescription hull;
  hullSchema().read(node, hull);
  return hull;
}

JointDescription readJoint(const YamlNode& node, int joint_number) {
  JointDescription joint;
  jointSchema().read(node, joint);
  joint.name = jointName(joint, joint_number);  // the model's default, written out
  return joint;
}

/// Where in the file each part of the description came from: a broken rule of the model is
/// reported at the key it names.
struct RobotSources {
  YamlNode root;
  std::vector<YamlNode> links, thrusters;

  struct Place {
    std::string path;
    int line = 0;
  };

  Place locate(const RobotField& field, bool about_key, bool missing) const {
    const YamlNode& base = field.part == RobotField::Part::kRobot ? root
                           : field.part == RobotField::Part::kLink
                               ? links.at(static_cast<std::size_t>(field.index))
                               : thrusters.at(static_cast<std::size_t>(field.index));
    return field.key.empty() ? Place{base.path(), base.line()}
                             : below(base, field.key, about_key, missing);
  }

  // By recursion on copies: assigning one YamlNode to another would rebind yaml-cpp's shared
  // node, changing the tree.
  static Place below(const YamlNode& node, const std::string& key_path, bool about_key,
                     bool missing) {
    const std::size_t dot = key_path.find('.');
    const std::string key = key_path.substr(0, dot);
    const std::optional<YamlNode> child = node.isMap() ? node.find(key) : std::nullopt;
    // A key the file does not hold: the missing key itself when a rule requires it, else the
    // nearest enclosing entry (a value the loader defaulted, such as a joint's name).
    if (!child) {
      return missing ? Place{node.childPath(key), node.line()} : Place{node.path(), node.line()};
    }
    if (dot != std::string::npos) {
      return below(*child, key_path.substr(dot + 1), about_key, missing);
    }
    return {child->path(), about_key ? node.keyLine(key) : child->line()};
  }

  [[noreturn]] void fail(const RobotRuleViolation& v) const {
    const Place at = locate(v.field, v.about_key, v.missing);
    const std::string message = v.text([&](const RobotField& related) {
      return "line " + std::to_string(locate(related, false, false).line);
    });
    throw InputError(root.file(), at.path, at.line, message);
  }
};

}  // namespace

RobotDescription readRobotDescription(const YamlNode& root) {
  RobotDescription d;
  robotTopLevelSchema().read(root, d);  // the sections below are the loader's structure
  if (auto node = root.find("fluid")) fluidSchema().read(*node, d.fluid);
  if (auto node = root.find("hydrodynamics")) d.hydrodynamics = readHydrodynamics(*node, {});
  if (auto node = root.find("restoring")) d.restoring = readRestoring(*node);
  if (auto node = root.find("crossflow")) crossflowSchema().read(*node, d);

  const YamlNode links = root.required("links");
  links.expectSequence("a list of links");
  const std::vector<YamlNode> link_nodes = links.elements();
  if (link_nodes.empty()) links.fail("must list at least one link");

  // First, each link on its own. Whether a link is the root is known from its keys alone.
  std::vector<std::string> names;
  std::unordered_map<std::string, int> link_index;
  std::vector<std::optional<YamlNode>> parents;
  int joint_count = 0;
  for (const YamlNode& node : link_nodes) {
    LinkDescription link;
    linkSchema().read(node, link);  // every key but the structure below
    link_index.emplace(link.name, static_cast<int>(names.size()));  // the first of a name
    names.push_back(link.name);
    // A partial per-link map overrides the robot-wide coefficients key by key.
    if (auto v = node.find("hydrodynamics"))
      link.hydrodynamics = readHydrodynamics(*v, d.hydrodynamics);
    if (auto v = node.find("hull")) link.hull = readHull(*v);

    const std::optional<YamlNode> parent = node.find("parent");
    const std::optional<YamlNode> joint = node.find("joint");
    if (!parent) {
      if (joint) {
        joint->fail("the root link (no 'parent') has no joint; remove 'joint' or give a parent");
      }
    } else {
      if (!parent->isScalar()) {
        parent->fail("expected a link name or a 1-based link number, got " +
                     parent->describe());
      }
      if (!joint) {
        throw InputError(node.file(), node.childPath("joint"), node.line(),
                         "missing required key 'joint' (every link with a parent is attached "
                         "to it by a joint)");
      }
      link.joint = readJoint(*joint, ++joint_count);
    }
    d.links.push_back(std::move(link));
    parents.push_back(parent);
  }

  // Then parents by name or number.
  for (std::size_t i = 0; i < parents.size(); ++i)
    if (parents[i])
      d.links[i].parent = names[resolveLinkReference(*parents[i], names, &link_index)];

  if (auto node = root.find("base_link"))
    d.base_link = names[resolveLinkReference(*node, names, &link_index)];

  std::vector<YamlNode> thruster_nodes;
  if (auto thrusters = root.find("thrusters")) {
    thrusters->expectSequence("a list of thrusters");
    thruster_nodes = thrusters->elements();  // into an empty vector: no node is assigned
    int number = 0;
    for (const YamlNode& node : thruster_nodes) {
      ++number;
      ThrusterDescription thruster;
      thruster.name = "thruster" + std::to_string(number);
      // The link is resolved against the links above, at its turn (after the type's rule).
      thrusterSchema().read(
          node, thruster, {},
          {{"link", [&](const YamlNode& entry) {
              thruster.link =
                  names[resolveLinkReference(entry.required("link"), names, &link_index)];
            }}});
      d.thrusters.push_back(std::move(thruster));
    }
  }

  // Last, the rules of the model, reported at the keys they name.
  try {
    validateRobotDescription(d);
  } catch (const ModelError& e) {
    if (!e.violation()) throw InputError(root.file(), e.keyPath(), root.line(), e.what());
    const RobotSources sources{root, link_nodes, thruster_nodes};
    sources.fail(*e.violation());
  }
  return d;
}

void applyRobotVariant(const YamlNode& node, RobotDescription& description) {
  node.checkKeys({"file", "name", "restoring"});
  if (node.has("name")) robotTopLevelSchema().readKey(node, "name", description);
  if (auto v = node.find("restoring")) description.restoring = readRestoring(*v);
}

}  // namespace io

namespace {

RobotModel buildModel(RobotDescription description, const std::string& file) {
  try {
    return RobotModel(std::move(description));
  } catch (const ModelError& e) {
    throw InputError(file, e.keyPath(), 0, std::string("invalid robot: ") + e.what());
  }
}

}  // namespace

RobotDescription parseRobotDescription(const std::string& yaml_text,
                                       const std::string& source_name) {
  return io::rethrowYamlErrors(source_name, [&] {
    return io::readRobotDescription(io::parseString(yaml_text, source_name));
  });
}

RobotDescription loadRobotDescription(const std::string& path) {
  return io::rethrowYamlErrors(path, [&] { return io::readRobotDescription(io::loadFile(path)); });
}

RobotModel loadRobotModel(const std::string& path) {
  return buildModel(loadRobotDescription(path), path);
}

const std::vector<std::string>& robotFileKeys() {
  static const std::vector<std::string> keys = io::robotTopLevelSchema().keys();
  return keys;
}

RobotModel parseRobotModel(const std::string& yaml_text, const std::string& source_name) {
  return buildModel(parseRobotDescription(yaml_text, source_name), source_name);
}

}  // namespace aiauv
