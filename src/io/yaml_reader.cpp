#include "io/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <utility>

#include "io/input_file.hpp"

namespace aiauv::io {
namespace {

/// 1-based line of a node, or -1 when yaml-cpp has no position for it.
int markLine(const YAML::Node& node) {
  if (!node.IsDefined()) return -1;
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? -1 : mark.line + 1;
}

int exceptionLine(const YAML::Exception& e) {
  return e.mark.is_null() ? 0 : e.mark.line + 1;
}

std::string plural(std::size_t n, const char* singular, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? singular : many);
}

std::string quotedList(const std::vector<std::string>& words) {
  std::string out;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i > 0) out += ", ";
    out += "'" + words[i] + "'";
  }
  return out;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// Optimal-string-alignment distance: Levenshtein plus adjacent transpositions, so that
/// "lenght" is one edit from "length".
std::size_t editDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
  for (std::size_t i = 0; i <= n; ++i)
    d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j)
    d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

/// Counts the nodes of the event stream as they would be after alias expansion (an alias adds
/// the size of the node it names) and the nesting depth, and stops at the first excess.
///
/// It also catches yaml-cpp 0.7 looping on some malformed text (`,.81` as a --set value emits
/// events without end, found by fuzz_set): without aliases a document cannot have more events
/// than a few per byte (an implicit null takes none, a key and its ':' two), so more than
/// kMaxEventsPerByte per byte means the parser no longer advances.
class BudgetCounter final : public YAML::EventHandler {
 public:
  BudgetCounter(std::string source, std::size_t text_bytes)
      : source_(std::move(source)), max_events_(kMaxEventsPerByte * (text_bytes + 4)) {}

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override { leaf(mark, anchor); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    // An alias inside the node it names makes the tree a cycle: every walk would loop.
    for (const Open& o : stack_)
      if (o.anchor == anchor) fail(mark, "a YAML alias refers to a node that contains it");
    const auto it = sizes_.find(anchor);
    add(mark, it == sizes_.end() ? 1 : it->second);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string&) override {
    leaf(mark, anchor);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    YAML::anchor_t anchor;
    std::size_t nodes;
  };

  static constexpr std::size_t kMaxEventsPerByte = 8;

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& what) const {
    throw InputError(source_, "", mark.is_null() ? 0 : mark.line + 1, what);
  }
  void count(const YAML::Mark& mark, std::size_t n) {
    if (++events_ > max_events_)
      fail(mark, "YAML syntax error: the parser does not advance (text yaml-cpp cannot parse)");
    total_ += n;
    if (total_ > kMaxYamlNodes)
      fail(mark, "more than " + std::to_string(kMaxYamlNodes) +
                     " YAML nodes after alias expansion (nested aliases: an alias bomb?)");
  }
  /// A leaf or an alias: n nodes of the innermost open collection.
  void add(const YAML::Mark& mark, std::size_t n) {
    count(mark, n);
    if (!stack_.empty()) stack_.back().nodes += n;
  }
  void leaf(const YAML::Mark& mark, YAML::anchor_t anchor) {
    add(mark, 1);
    if (anchor != YAML::NullAnchor) sizes_[anchor] = 1;
  }
  void open(const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (static_cast<int>(stack_.size()) >= kMaxYamlDepth)
      fail(mark, "YAML nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
    count(mark, 1);
    stack_.push_back({anchor, 1});
  }
  /// A finished collection counts, with everything in it, into its parent.
  void close() {
    const Open done = stack_.back();
    stack_.pop_back();
    if (!stack_.empty()) stack_.back().nodes += done.nodes;
    if (done.anchor != YAML::NullAnchor) sizes_[done.anchor] = done.nodes;
  }

  std::string source_;
  std::size_t max_events_;
  std::vector<Open> stack_;
  std::map<YAML::anchor_t, std::size_t> sizes_;
  std::size_t total_ = 0;   ///< nodes after alias expansion
  std::size_t events_ = 0;  ///< events as parsed
};

void checkDuplicateKeys(const YamlNode& node) {
  if (node.isMap()) {
    std::map<std::string, int> first_line;
    for (const YamlEntry& entry : node.entries()) {
      const auto [it, inserted] = first_line.emplace(entry.key, entry.key_line);
      if (!inserted) {
        throw InputError(node.file(), node.childPath(entry.key), entry.key_line,
                         "duplicate key '" + entry.key + "' (first given at line " +
                             std::to_string(it->second) + ")");
      }
      checkDuplicateKeys(entry.value);
    }
  } else if (node.isSequence()) {
    for (const YamlNode& element : node.elements())
      checkDuplicateKeys(element);
  }
}

}  // namespace

YamlNode::YamlNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path,
                   int fallback_line)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {
  // A null value ("key:") is marked at the next token, often the next line: use the key's.
  const int own = (node_.IsDefined() && !node_.IsNull()) ? markLine(node_) : -1;
  line_ = own > 0 ? own : std::max(fallback_line, 0);
}

const std::string& YamlNode::file() const {
  static const std::string kNone;
  return file_ ? *file_ : kNone;
}

bool YamlNode::isPlainScalar() const {
  if (!isScalar()) return false;
  const std::string& tag = node_.Tag();
  return tag != "!" && tag != "tag:yaml.org,2002:str";
}

std::string YamlNode::describe() const {
  if (!isDefined()) return "nothing";
  switch (node_.Type()) {
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Scalar: {
      std::string text = node_.Scalar();
      if (text.size() > 40) text = text.substr(0, 37) + "...";
      return isPlainScalar() ? "'" + text + "'" : "the quoted string \"" + text + "\"";
    }
    case YAML::NodeType::Sequence:
      return node_.size() == 0 ? "an empty list"
                               : "a list of " + plural(node_.size(), "value", "values");
    case YAML::NodeType::Map:
      return "a map";
    default:
      return "nothing";
  }
}

InputError YamlNode::error(const std::string& message) const {
  return InputError(file(), path_, line_, message);
}

void YamlNode::fail(const std::string& message) const {
  throw error(message);
}

// ---- maps ------------------------------------------------------------------------------

void YamlNode::expectMap(const std::string& what) const {
  if (!isMap()) fail("expected " + what + ", got " + describe());
}

std::string YamlNode::childPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::vector<YamlEntry> YamlNode::entries() const {
  expectMap();
  std::vector<YamlEntry> out;
  out.reserve(node_.size());
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YamlNode key(it->first, file_, path_, line_);
    if (!key.isScalar()) {
      throw InputError(file(), path_, key.line(), "expected a plain key, got " + key.describe());
    }
    const std::string name = it->first.Scalar();
    out.push_back({name, key.line(), YamlNode(it->second, file_, childPath(name), key.line())});
  }
  return out;
}

void YamlNode::checkKeys(const std::vector<std::string>& allowed) const {
  for (const YamlEntry& entry : entries()) {
    if (std::find(allowed.begin(), allowed.end(), entry.key) != allowed.end()) continue;
    std::string message = "unknown key '" + entry.key + "'";
    if (const auto suggestion = closestMatch(entry.key, allowed)) {
      message += "; did you mean '" + *suggestion + "'?";
    } else {
      message += "; allowed keys are " + quotedList(allowed);
    }
    throw InputError(file(), childPath(entry.key), entry.key_line, message);
  }
}

std::optional<YamlNode> YamlNode::find(const std::string& key) const {
  expectMap();
  // Iterate rather than use operator[]: it cannot insert, and it gives the key's line.
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      return YamlNode(it->second, file_, childPath(key), markLine(it->first));
    }
  }
  return std::nullopt;
}

bool YamlNode::has(const std::string& key) const {
  return find(key).has_value();
}

YamlNode YamlNode::required(const std::string& key) const {
  if (auto node = find(key)) return *node;
  throw InputError(file(), childPath(key), line_, "missing required key '" + key + "'");
}

int YamlNode::keyLine(const std::string& key) const {
  expectMap();
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return std::max(markLine(it->first), 0);
  }
  return 0;
}

// ---- sequences -------------------------------------------------------------------------

void YamlNode::expectSequence(const std::string& what) const {
  if (!isSequence()) fail("expected " + what + ", got " + describe());
}

std::size_t YamlNode::size() const {
  expectSequence();
  return node_.size();
}

YamlNode YamlNode::element(std::size_t i, const YAML::Node& value) const {
  return YamlNode(value, file_, path_ + "[" + std::to_string(i) + "]", line_);
}

YamlNode YamlNode::at(std::size_t i) const {
  const std::size_t n = size();
  if (i >= n) fail("no element " + std::to_string(i) + " in a list of " + std::to_string(n));
  const YAML::Node& seq = node_;
  return element(i, seq[i]);
}

std::vector<YamlNode> YamlNode::elements() const {
  expectSequence();
  std::vector<YamlNode> out;
  out.reserve(node_.size());
  std::size_t i = 0;
  for (auto it = node_.begin(); it != node_.end(); ++it, ++i)
    out.push_back(element(i, *it));
  return out;
}

// ---- scalars ---------------------------------------------------------------------------

double YamlNode::asDouble() const {
  double value = 0.0;
  if (!isPlainScalar() || !YAML::convert<double>::decode(node_, value)) {
    fail("expected a number, got " + describe());
  }
  if (!std::isfinite(value)) fail("expected a finite number, got " + describe());
  return value;
}

double YamlNode::asPositiveDouble() const {
  const double value = asDouble();
  if (!(value > 0.0)) fail("must be positive, got " + node_.Scalar());
  return value;
}

double YamlNode::asNonNegativeDouble() const {
  const double value = asDouble();
  if (value < 0.0) fail("must not be negative, got " + node_.Scalar());
  return value;
}

double YamlNode::asDoubleInRange(double min, double max) const {
  const double value = asDouble();
  if (value < min || value > max) {
    std::ostringstream range;
    range << "must be in [" << min << ", " << max << "], got " << node_.Scalar();
    fail(range.str());
  }
  return value;
}

namespace {

std::string plausibleRange(double min, double max, const std::string& got) {
  std::ostringstream range;
  range << "outside the plausible range [" << min << ", " << max << "], got " << got;
  return range.str();
}

}  // namespace

double YamlNode::asPositiveDoubleAtMost(double max) const {
  return asPositiveDoubleWithin(0.0, max);
}

double YamlNode::asPositiveDoubleWithin(double min, double max) const {
  const double value = asPositiveDouble();
  if (value < min || value > max) fail(plausibleRange(min, max, node_.Scalar()));
  return value;
}

double YamlNode::asNonNegativeDoubleAtMost(double max) const {
  const double value = asNonNegativeDouble();
  if (value > max) fail(plausibleRange(0.0, max, node_.Scalar()));
  return value;
}

double YamlNode::asPlausibleDouble(double bound) const {
  const double value = asDouble();
  if (std::abs(value) > bound) fail(plausibleRange(-bound, bound, node_.Scalar()));
  return value;
}

int YamlNode::asInt() const {
  int value = 0;
  if (!isPlainScalar() || !YAML::convert<int>::decode(node_, value)) {
    fail("expected an integer, got " + describe());
  }
  return value;
}

int YamlNode::asIntAtLeast(int min) const {
  const int value = asInt();
  if (value < min) {
    fail("must be at least " + std::to_string(min) + ", got " + std::to_string(value));
  }
  return value;
}

int YamlNode::asIntWithin(int min, int max) const {
  const int value = asIntAtLeast(min);
  if (value > max) fail(plausibleRange(min, max, std::to_string(value)));
  return value;
}

int YamlNode::asIntInRange(int min, int max) const {
  const int value = asInt();
  if (value < min || value > max) {
    fail("must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
         std::to_string(value));
  }
  return value;
}

bool YamlNode::asBool() const {
  bool value = false;
  if (!isPlainScalar() || !YAML::convert<bool>::decode(node_, value)) {
    fail("expected true or false, got " + describe());
  }
  return value;
}

std::string YamlNode::asString() const {
  if (!isScalar()) fail("expected a string, got " + describe());
  return node_.Scalar();
}

std::string YamlNode::asNonEmptyString() const {
  std::string value = asString();
  if (value.empty()) fail("must not be empty");
  return value;
}

std::size_t YamlNode::asChoice(const std::vector<std::string>& choices) const {
  const std::string value = asString();
  const auto it = std::find(choices.begin(), choices.end(), value);
  if (it != choices.end()) return static_cast<std::size_t>(it - choices.begin());
  std::string message = "expected one of " + quotedList(choices) + ", got '" + value + "'";
  if (const auto suggestion = closestMatch(value, choices)) {
    message += "; did you mean '" + *suggestion + "'?";
  }
  fail(message);
}

// ---- numeric lists ---------------------------------------------------------------------

namespace {

/// The elements of a list of `expected` numbers, or an error that says what the count is.
std::vector<YamlNode> listOfNumbers(const YamlNode& node, std::size_t expected,
                                    const std::string& count) {
  const std::string why = count.empty() ? "" : " (" + count + ")";
  if (!node.isSequence()) {
    node.fail("expected a list of " + plural(expected, "number", "numbers") + why + ", got " +
              node.describe());
  }
  std::vector<YamlNode> items = node.elements();
  if (items.size() != expected) {
    node.fail("expected " + plural(expected, "value", "values") + why + ", got " +
              std::to_string(items.size()));
  }
  return items;
}

}  // namespace

VecX YamlNode::numberList(Eigen::Index length, double bound, const std::string& count) const {
  const std::vector<YamlNode> items = listOfNumbers(*this, static_cast<std::size_t>(length), count);
  VecX out(length);
  for (Eigen::Index i = 0; i < length; ++i) {
    const YamlNode& item = items[static_cast<std::size_t>(i)];
    out[i] = std::isinf(bound) ? item.asDouble() : item.asPlausibleDouble(bound);
  }
  return out;
}

Vec3 YamlNode::asVec3() const {
  return numberList(3);
}

Vec4 YamlNode::asVec4() const {
  return numberList(4);
}

VecX YamlNode::asVecX(Eigen::Index length) const {
  return numberList(length);
}

Mat6 YamlNode::asMat6() const {
  if (!isSequence()) fail("expected a 6x6 matrix as a list of 6 rows, got " + describe());
  const std::vector<YamlNode> rows = elements();
  if (rows.size() != 6) fail("expected 6 rows, got " + std::to_string(rows.size()));
  Mat6 out;
  for (Eigen::Index r = 0; r < 6; ++r) {
    out.row(r) = rows[static_cast<std::size_t>(r)].numberList(6).transpose();
  }
  return out;
}

Vec3 YamlNode::asVec3Bounded(double bound) const {
  return numberList(3, bound);
}

VecX YamlNode::asVecXBounded(Eigen::Index length, double bound) const {
  return numberList(length, bound);
}

VecX YamlNode::asVecXBounded(Eigen::Index length, double bound, const std::string& count) const {
  return numberList(length, bound, count);
}

// ---- angles ----------------------------------------------------------------------------

namespace {

constexpr double kPi = 3.141592653589793;

/// The bound of an angle as the messages write it: "2π" / "360°" for one turn.
std::string turnText(double max_rad, bool degrees) {
  if (max_rad == YamlNode::kMaxAngle_rad) return degrees ? "360°" : "2π";
  std::ostringstream text;
  text << (degrees ? max_rad * (180.0 / kPi) : max_rad) << (degrees ? "°" : " rad");
  return text.str();
}

double maxDegrees(double max_rad) {
  return max_rad == YamlNode::kMaxAngle_rad ? 360.0 : max_rad * (180.0 / kPi);
}

/// A number in degrees, checked against the bound, in radians.
double degreesToRadians(const YamlNode& number, const std::string& what, double max_rad) {
  const double degrees = number.asDouble();
  if (!(std::abs(degrees) <= maxDegrees(max_rad))) {
    number.fail(number.asString() + "° is not a plausible " + what + " (|angle| > " +
                turnText(max_rad, true) + ")");
  }
  return degrees * (kPi / 180.0);
}

}  // namespace

bool YamlNode::isDegreeForm() const {
  return isMap() && has("deg");
}

YamlNode YamlNode::degreeValue(const char* key) const {
  checkKeys({key});
  return required(key);
}

double YamlNode::asAngle(const std::string& what, double max_rad) const {
  if (isMap()) return degreesToRadians(degreeValue("deg"), what, max_rad);
  double value = 0.0;
  if (!isPlainScalar() || !YAML::convert<double>::decode(node_, value))
    fail("expected a number (radians) or {deg: x}, got " + describe());
  if (!std::isfinite(value)) fail("expected a finite number, got " + describe());
  if (!(std::abs(value) <= max_rad)) {
    const std::string text = node_.Scalar();
    std::string message =
        text + " rad is not a plausible " + what + " (|angle| > " + turnText(max_rad, false) + ")";
    // Suggest degrees only where the number would be a plausible angle in degrees.
    if (std::abs(value) <= maxDegrees(max_rad))
      message += "; write {deg: " + text + "} for degrees";
    fail(message);
  }
  return value;
}

VecX YamlNode::asAngleList(const std::vector<std::string>& names, const std::string& count,
                           double max_rad) const {
  const Eigen::Index n = static_cast<Eigen::Index>(names.size());
  VecX out(n);
  if (isMap()) {  // {deg: [a, b, c]}: the whole list in degrees
    const std::vector<YamlNode> items = listOfNumbers(degreeValue("deg"), names.size(), count);
    for (Eigen::Index i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(i);
      out[i] = degreesToRadians(items[k], names[k], max_rad);
    }
    return out;
  }
  const std::vector<YamlNode> items = listOfNumbers(*this, names.size(), count);
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    out[i] = items[k].asAngle(names[k], max_rad);
  }
  return out;
}

double YamlNode::asAngularRate(double bound_rad_s) const {
  if (!isMap()) return asPlausibleDouble(bound_rad_s);
  const YamlNode number = degreeValue("deg_s");
  const double value = number.asDouble() * (kPi / 180.0);
  if (!(std::abs(value) <= bound_rad_s)) {
    std::ostringstream range;
    range << "outside the plausible range [" << -bound_rad_s << ", " << bound_rad_s
          << "] rad/s, got " << number.asString() << " deg/s";
    number.fail(range.str());
  }
  return value;
}

Mat6 YamlNode::asMat6Bounded(double bound) const {
  if (!isSequence()) fail("expected a 6x6 matrix as a list of 6 rows, got " + describe());
  const std::vector<YamlNode> rows = elements();
  if (rows.size() != 6) fail("expected 6 rows, got " + std::to_string(rows.size()));
  Mat6 out;
  for (Eigen::Index r = 0; r < 6; ++r)
    out.row(r) = rows[static_cast<std::size_t>(r)].numberList(6, bound).transpose();
  return out;
}

template <>
double YamlNode::as<double>() const {
  return asDouble();
}
template <>
int YamlNode::as<int>() const {
  return asInt();
}
template <>
bool YamlNode::as<bool>() const {
  return asBool();
}
template <>
std::string YamlNode::as<std::string>() const {
  return asString();
}
template <>
Vec3 YamlNode::as<Vec3>() const {
  return asVec3();
}
template <>
Vec4 YamlNode::as<Vec4>() const {
  return asVec4();
}
template <>
Mat6 YamlNode::as<Mat6>() const {
  return asMat6();
}

// ---- documents -------------------------------------------------------------------------

std::vector<YAML::Node> loadAllBounded(const std::string& text, const std::string& source_name) {
  checkUtf8Text(text, source_name);
  try {
    std::istringstream events(text);
    YAML::Parser parser(events);
    BudgetCounter budget(source_name, text.size());
    while (parser.HandleNextDocument(budget)) {
    }
    return YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw InputError(source_name, "", exceptionLine(e), "YAML syntax error: " + e.msg);
  }
}

YamlNode parseString(const std::string& text, const std::string& source_name) {
  const std::vector<YAML::Node> documents = loadAllBounded(text, source_name);
  if (documents.empty()) throw InputError(source_name, "", 0, "no YAML document (empty input)");
  if (documents.size() > 1) {
    throw InputError(source_name, "", std::max(markLine(documents[1]), 0),
                     "expected a single YAML document, found " + std::to_string(documents.size()));
  }
  YamlNode root(documents.front(), std::make_shared<const std::string>(source_name), "", 1);
  checkDuplicateKeys(root);
  return root;
}

YamlNode loadFile(const std::string& path) {
  return parseString(readRegularFile(path, kMaxYamlFileBytes, "a YAML file"), path);
}

std::string zetaCount(int num_joints) {
  return "6 + n = 6 + " + std::to_string(num_joints) +
         ": one per component of ζ, the base twist then the joint rates";
}

std::string roundTripText(double x) {
  char text[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  return text;
}

std::optional<std::string> closestMatch(const std::string& word,
                                        const std::vector<std::string>& candidates) {
  const std::string w = lower(word);
  // Allow about one typo per four characters, and at least one.
  const std::size_t limit = std::max<std::size_t>(1, (w.size() + 2) / 4);
  std::optional<std::string> best;
  std::size_t best_score = 0;
  for (const std::string& candidate : candidates) {
    const std::string c = lower(candidate);
    std::size_t score = editDistance(w, c);
    // "mass" for "mass_kg": the unit suffix is missing. Rank it like a single typo.
    const bool missing_suffix = w.size() >= 3 && c.rfind(w + "_", 0) == 0;
    if (missing_suffix) score = std::min<std::size_t>(score, 1);
    if (score > limit && !missing_suffix) continue;
    if (!best || score < best_score) {
      best = candidate;
      best_score = score;
    }
  }
  return best;
}

}  // namespace aiauv::io
