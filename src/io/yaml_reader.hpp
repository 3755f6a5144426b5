#pragma once
// Strict YAML reading with error locations, shared by the robot, state and scenario loaders.
// Private to the library: yaml-cpp must not leak into the public headers under include/.
//
// A YamlNode wraps a yaml-cpp node together with the file name, its key path
// ("links[3].joint.axis"; list indices are 0-based, the root's path is empty) and its 1-based
// line. Every accessor either returns a checked value or throws an InputError located at the
// offending node, so a loader reads as a plain description of the format:
//
//   const YamlNode root = loadFile(path);
//   root.checkKeys({"name", "links"});
//   desc.name = root.required("name").asNonEmptyString();
//   for (const YamlNode& link : root.required("links").elements()) { ... }
//   if (auto v = link.find("mass_kg")) mass = v->asPositiveDouble();
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aiauv/io/input_error.hpp"
#include "aiauv/math/types.hpp"

namespace aiauv::io {

struct YamlEntry;

class YamlNode {
 public:
  YamlNode() = default;
  /// fallback_line is used when the node itself has no usable position (a missing key, or a
  /// null value such as "key:" whose yaml-cpp mark points at the next line).
  YamlNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path,
           int fallback_line);

  const std::string& file() const;
  /// Key path from the document root, e.g. "links[3].joint.axis"; empty for the root.
  const std::string& path() const { return path_; }
  /// 1-based line; 0 if unknown.
  int line() const { return line_; }
  const YAML::Node& raw() const { return node_; }

  /// False for a key that is absent from its map.
  bool isDefined() const { return node_.IsDefined(); }
  bool isNull() const { return node_.IsDefined() && node_.IsNull(); }
  bool isScalar() const { return node_.IsDefined() && node_.IsScalar(); }
  bool isMap() const { return node_.IsDefined() && node_.IsMap(); }
  bool isSequence() const { return node_.IsDefined() && node_.IsSequence(); }
  /// True for a plain (unquoted, untagged-by-quotes) scalar: 3 but not "3".
  bool isPlainScalar() const;
  /// What the node holds, for "expected X, got Y" messages: "a map", "a list of 2 values",
  /// "null", "'abc'", "the quoted string \"1.5\"".
  std::string describe() const;

  /// An InputError located at this node.
  InputError error(const std::string& message) const;
  [[noreturn]] void fail(const std::string& message) const;

  // ---- maps ------------------------------------------------------------------------------
  /// Throws unless this is a map ("expected <what>, got ...").
  void expectMap(const std::string& what = "a map") const;
  /// Requires a map whose keys are all in `allowed`. An unknown key is reported at its own
  /// line with a "did you mean" suggestion when one is close.
  void checkKeys(const std::vector<std::string>& allowed) const;
  bool has(const std::string& key) const;
  /// The value of key, or nullopt when the key is absent (a present null value is returned).
  std::optional<YamlNode> find(const std::string& key) const;
  /// The value of key; a missing key is reported with this map's path + key and this map's
  /// line.
  YamlNode required(const std::string& key) const;
  /// The line of key in this map (0 if absent).
  int keyLine(const std::string& key) const;
  /// Keys in document order, each with its value.
  std::vector<YamlEntry> entries() const;
  /// Path of a child key of this map (for errors about keys that are absent).
  std::string childPath(const std::string& key) const;

  // ---- sequences -------------------------------------------------------------------------
  /// Throws unless this is a list ("expected <what>, got ...").
  void expectSequence(const std::string& what = "a list") const;
  std::size_t size() const;  ///< number of elements; throws unless a list
  YamlNode at(std::size_t i) const;
  std::vector<YamlNode> elements() const;  ///< throws unless a list

  // ---- scalars ---------------------------------------------------------------------------
  /// A finite number. Quoted scalars ("1.5") are rejected: they are strings in YAML.
  double asDouble() const;
  double asPositiveDouble() const;                       ///< > 0
  double asNonNegativeDouble() const;                    ///< >= 0
  double asDoubleInRange(double min, double max) const;  ///< min <= x <= max
  // Plausibility ranges (docs/robot-format.md): the sign rule first, with its usual message,
  // then "outside the plausible range [min, max]".
  double asPositiveDoubleAtMost(double max) const;              ///< 0 < x <= max
  double asPositiveDoubleWithin(double min, double max) const;  ///< x > 0, min <= x <= max
  double asNonNegativeDoubleAtMost(double max) const;           ///< 0 <= x <= max
  double asPlausibleDouble(double bound) const;                 ///< |x| <= bound
  int asIntWithin(int min, int max) const;                      ///< asIntAtLeast(min), then <= max
  int asInt() const;                                     ///< an integer (3, not 3.0)
  int asIntAtLeast(int min) const;
  int asIntInRange(int min, int max) const;
  bool asBool() const;           ///< true/false (and YAML 1.1's yes/no/on/off)
  std::string asString() const;  ///< any scalar, as written
  std::string asNonEmptyString() const;
  /// One of `choices`; returns its index. Reports the choices and a close match otherwise.
  std::size_t asChoice(const std::vector<std::string>& choices) const;

  // ---- fixed-size numeric lists ----------------------------------------------------------
  Vec3 asVec3() const;
  Vec4 asVec4() const;
  /// A list of exactly `length` numbers ("expected 3 values, got 2").
  VecX asVecX(Eigen::Index length) const;
  /// A list of 6 rows of 6 numbers, row by row.
  Mat6 asMat6() const;
  /// The same, with every element in [-bound, bound] (plausibility ranges: an element out of
  /// range is reported at its own path, "cg_m[1]").
  Vec3 asVec3Bounded(double bound) const;
  VecX asVecXBounded(Eigen::Index length, double bound) const;
  Mat6 asMat6Bounded(double bound) const;

  /// asVecXBounded whose length error says what the count is: "expected 14 values (6 + n =
  /// 6 + 8: ...), got 3" for count "6 + n = 6 + 8: ...".
  VecX asVecXBounded(Eigen::Index length, double bound, const std::string& count) const;

  // ---- angles (docs/scenario.md, "Angles") -----------------------------------------------
  /// True for the degree form of an angle, a map {deg: ...}.
  bool isDegreeForm() const;
  /// An angle in radians: a plain number (radians) or the degree form {deg: x}. Either form
  /// must lie within max_rad (360 degrees for 2 pi); a plain number beyond it is refused as
  /// implausible radians with the degree form suggested: "45 rad is not a plausible yaw
  /// (|angle| > 2π); write {deg: 45} for degrees". what names the angle ("yaw").
  double asAngle(const std::string& what, double max_rad = kMaxAngle_rad) const;
  /// A list of names.size() angles, names[i] naming element i: each element a number or
  /// {deg: x}, or the whole list in degrees, {deg: [a, b, c]}. count says what the length is
  /// in the length error ("one per joint").
  VecX asAngleList(const std::vector<std::string>& names, const std::string& count = "",
                   double max_rad = kMaxAngle_rad) const;
  /// An angular rate in rad/s: a plain number or {deg_s: x}, |rate| <= bound_rad_s.
  double asAngularRate(double bound_rad_s) const;

  /// The plausibility bound of an angle in radians: one full turn. Degrees written as plain
  /// numbers (30, 45, 90) lie beyond it.
  static constexpr double kMaxAngle_rad = 6.283185307179586;

  // ---- typed shortcuts on maps -----------------------------------------------------------
  template <typename T>
  T as() const;
  template <typename T>
  T get(const std::string& key) const {
    return required(key).as<T>();
  }
  template <typename T>
  std::optional<T> getOptional(const std::string& key) const {
    if (auto n = find(key)) return n->as<T>();
    return std::nullopt;
  }
  template <typename T>
  T getOr(const std::string& key, T fallback) const {
    if (auto n = find(key)) return n->as<T>();
    return fallback;
  }

 private:
  YamlNode element(std::size_t i, const YAML::Node& value) const;
  VecX numberList(Eigen::Index length, double bound = std::numeric_limits<double>::infinity(),
                  const std::string& count = "") const;
  /// The number of a degree form {key: x} (key "deg" or "deg_s"), after checking the map.
  YamlNode degreeValue(const char* key) const;

  YAML::Node node_{YAML::NodeType::Undefined};
  std::shared_ptr<const std::string> file_;
  std::string path_;
  int line_ = 0;
};

/// One key/value pair of a map, in document order.
struct YamlEntry {
  std::string key;
  int key_line = 0;  ///< 1-based line of the key
  YamlNode value;
};

template <>
double YamlNode::as<double>() const;
template <>
int YamlNode::as<int>() const;
template <>
bool YamlNode::as<bool>() const;
template <>
std::string YamlNode::as<std::string>() const;
template <>
Vec3 YamlNode::as<Vec3>() const;
template <>
Vec4 YamlNode::as<Vec4>() const;
template <>
Mat6 YamlNode::as<Mat6>() const;

/// Limits of every YAML read (docs/reliability.md): nodes after alias expansion, and nesting.
/// yaml-cpp shares the node an alias names, so a few hundred bytes of nested aliases describe
/// billions of nodes; every walk over the tree (the readers, the duplicate-key check, the
/// emitter) would visit them all. The limits are checked on the parser's event stream, before
/// any tree is built or walked.
constexpr std::size_t kMaxYamlNodes = 1000000;
constexpr int kMaxYamlDepth = 100;

/// Every document of text, after checking the encoding (UTF-8, no NUL) and the limits above.
/// Throws InputError(source_name, "", line, ...) for a syntax error or a limit.
std::vector<YAML::Node> loadAllBounded(const std::string& text, const std::string& source_name);

/// Reads and parses a YAML file. A missing or unreadable file is an InputError with line 0, and
/// so is anything but a regular file of at most kMaxYamlFileBytes (io/input_file.hpp);
/// a syntax error carries its line. The file must hold exactly one document; duplicate keys
/// anywhere in it are errors.
YamlNode loadFile(const std::string& path);
/// Same as loadFile for text already in memory; source_name stands in for the file name.
YamlNode parseString(const std::string& text, const std::string& source_name);

/// Runs read() and turns a yaml-cpp exception that escapes it into an InputError naming file.
/// The reader itself reports everything as InputError; this is a safety net around loaders.
template <typename F>
auto rethrowYamlErrors(const std::string& file, F&& read) {
  try {
    return read();
  } catch (const YAML::Exception& e) {
    throw InputError(file, "", e.mark.is_null() ? 0 : e.mark.line + 1, e.msg);
  }
}

/// What the 6 + n components of zeta are, for count messages: "6 + n = 6 + 8: one per
/// component of ζ, the base twist then the joint rates" (num_joints = n).
std::string zetaCount(int num_joints);

/// The shortest decimal text of x that reads back to the same double ("0.1", not
/// "0.10000000000000001"), for values the loaders write into a resolved scenario.
std::string roundTripText(double x);

/// The candidate closest to word (edit distance, case-insensitive, or a word missing its
/// unit suffix such as "mass" for "mass_kg"), if one is close enough to be a likely typo.
std::optional<std::string> closestMatch(const std::string& word,
                                        const std::vector<std::string>& candidates);

}  // namespace aiauv::io
