#pragma once
// Configuration fields declared once (docs/architecture.md, "Configuration schemas"). A section
// of a configuration file (a robot's `fluid`, a scenario's `integrator`, a study's axes, ...) is
// a SectionSchema<S, Context> over
// the struct S it fills; each key is one declaration: the YAML key, the member it sets, its
// type, unit, plausibility range, default (the member's initialiser, unless a text says more)
// and a one-line meaning. From that one list come
//   - the reader: the allowed-key check with did-you-mean, then every present key read by the
//     YamlNode accessor its type and range name (the messages are the accessors'), then the
//     field's own check and the section's. The keys are read in the order of the list; a field
//     that depends on a later key says so (readAfter), a rule that involves several keys takes
//     its place in the list (rule), and a loader that reads a structure key itself does so at
//     that key's turn (read's LoaderSteps), so that a section is read with one call;
//   - the key table of the docs (markdownTable: `aiauv-sim schema KIND --markdown ...`);
//   - the JSON Schema of the section (jsonSchema: `aiauv-sim schema KIND`).
// Keys whose value has a structure of its own (a subsection, a file reference, a task list) are
// declared with `structure`: documented, allowed and described in the JSON Schema, and read by
// the loader's own code. Context is what a reader may consult besides its own section (the
// scenario read so far, the study file's directory); the mechanism does not look into it. It is
// in io, the lowest layer that reads YAML, so that the robot loader (io) and the scenario and
// study loaders (app) declare their keys the same way.
#include <algorithm>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "aiauv/math/types.hpp"
#include "io/json_value.hpp"
#include "io/yaml_reader.hpp"

namespace aiauv::io {

/// The context of a section whose readers need nothing besides their own keys.
struct NoContext {};

/// The sign rule and plausibility range of a number, and so the YamlNode accessor that reads
/// it (and its message): positive(1.0) is asPositiveDoubleAtMost(1.0), "(0, 1]".
struct Range {
  enum class Rule {
    kAny,          ///< asDouble, asInt
    kPositive,     ///< > 0, at most max: asPositiveDouble(AtMost)
    kNonNegative,  ///< >= 0, at most max: asNonNegativeDouble(AtMost)
    kPlausible,    ///< |x| <= max: asPlausibleDouble
    kInRange,      ///< a hard domain [min, max]: asDoubleInRange, asIntInRange ("must be in")
    kAtLeast,      ///< >= min: asIntAtLeast
    kWithin,       ///< a plausibility range [min, max]: asPositiveDoubleWithin (min > 0),
                   ///< asIntWithin ("outside the plausible range")
  };
  Rule rule = Rule::kAny;
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};

constexpr double kUnbounded = std::numeric_limits<double>::infinity();
inline Range anyValue() {
  return {};
}
inline Range positive(double max = kUnbounded) {
  return {Range::Rule::kPositive, 0.0, max};
}
inline Range nonNegative(double max = kUnbounded) {
  return {Range::Rule::kNonNegative, 0.0, max};
}
inline Range plausible(double bound) {
  return {Range::Rule::kPlausible, -bound, bound};
}
inline Range inRange(double min, double max) {
  return {Range::Rule::kInRange, min, max};
}
inline Range atLeast(double min) {
  return {Range::Rule::kAtLeast, min, kUnbounded};
}
inline Range within(double min, double max) {
  return {Range::Rule::kWithin, min, max};
}

enum class FieldType {
  kNumber,
  kInteger,
  kBool,
  kString,
  kChoice,
  kAngle,         ///< radians, or {deg: x}
  kAngularRate,   ///< rad/s, or {deg_s: x}
  kNumberOrList,  ///< one number for every element, or a list (its length fixed by the robot)
  kVector,        ///< `size` numbers, each within the range (asVec3Bounded)
  kMatrix,        ///< `size` rows of `size` numbers, each within the range (asMat6Bounded)
  kAngleList,     ///< one angle per name of `element_names`, or {deg: [...]} (asAngleList)
  kStructure,     ///< a map, list or file reference read by the loader's own code
};

/// One key as the docs and the JSON Schema see it.
struct FieldInfo {
  std::string key;
  FieldType type = FieldType::kNumber;
  std::string unit;
  Range range;
  std::vector<std::string> choices;        ///< kChoice
  std::vector<std::string> element_names;  ///< kAngleList: what names each element in messages
  int size = 0;                            ///< kVector, kMatrix: the length, the number of rows
  bool accepts_none = false;               ///< `none` for no limit (+inf)
  bool non_empty = false;                  ///< kString: must not be empty
  bool required = false;
  std::string what;          ///< kAngle: the angle's name in messages ("angle deviation")
  std::string type_text;     ///< the docs' type column, when the generic text is not enough
  std::string default_text;  ///< the docs' default column; empty: the member's initial value
  std::optional<Json> default_json;  ///< the JSON Schema's default (none for a text default)
  std::optional<Json> json;          ///< the JSON Schema of the value (kStructure, or to replace
                                     ///< the generic one)
  std::string doc;                   ///< one line (markdown)
};

/// A section as the docs and the JSON Schema see it: its keys in declaration order, which is
/// also the order of the allowed-key list in messages.
struct SectionInfo {
  std::string name;
  std::vector<FieldInfo> fields;
};

/// The markdown table of a section (| key | type | unit | default | meaning |).
std::string markdownTable(const SectionInfo& section);
/// The JSON Schema of a section: an object with exactly these keys.
Json jsonSchema(const SectionInfo& section);
/// The JSON Schema of one value.
Json jsonSchema(const FieldInfo& field);
/// A number as the docs write it: 1e-6, 1000, 0.1, 2π.
std::string docNumber(double x);

/// How a field reaches its member: at(&S::x), or at(&S::inner, &Inner::x) for a nested struct.
template <typename S, typename T>
struct Member {
  std::function<T&(S&)> ref;
  const T& get(const S& s) const { return ref(const_cast<S&>(s)); }
};
template <typename S, typename T>
Member<S, T> at(T S::*m) {
  return {[m](S& s) -> T& { return s.*m; }};
}
template <typename S, typename M, typename T>
Member<S, T> at(M S::*outer, T M::*inner) {
  return {[outer, inner](S& s) -> T& { return (s.*outer).*inner; }};
}

// Generic readers of one value by its declaration (config_schema.cpp).
double readNumber(const YamlNode& node, const FieldInfo& info);
int readInteger(const YamlNode& node, const FieldInfo& info);

template <typename S, typename Context = NoContext>
struct Field {
  FieldInfo info;
  /// Reads node into the struct, by the declaration info; empty for a structure key (read by
  /// the loader's own code).
  std::function<void(const YamlNode&, const FieldInfo&, S&, const Context&)> read;
  /// An extra check after the read (a limit that depends on other keys).
  std::function<void(const YamlNode&, const S&, const Context&)> check;
  /// Required when this holds of what is read before it (a key an actuator type requires).
  std::function<bool(const S&, const Context&)> required_when;
  /// The keys read before this one, whatever their place in the list (see SectionSchema::read).
  std::vector<std::string> after;

  Field& required() {
    info.required = true;
    info.default_json.reset();
    return *this;
  }
  Field& defaultText(std::string text) {
    info.default_text = std::move(text);
    info.default_json.reset();
    return *this;
  }
  Field& typeText(std::string text) {
    info.type_text = std::move(text);
    return *this;
  }
  /// The JSON Schema of the value, for a key of its own structure.
  Field& json(Json schema) {
    info.json = std::move(schema);
    return *this;
  }
  Field& acceptsNone() {
    info.accepts_none = true;
    return *this;
  }
  Field& checkWith(std::function<void(const YamlNode&, const S&, const Context&)> f) {
    check = std::move(f);
    return *this;
  }
  /// Missing, an error at the section (as a required key) when `when` holds of the keys read
  /// before it.
  Field& requiredWhen(std::function<bool(const S&, const Context&)> when) {
    required_when = std::move(when);
    return *this;
  }
  /// Read once these keys are (its reader or check needs them), not at its place in the list,
  /// which stays the order of the docs and of the allowed keys in messages.
  Field& readAfter(std::vector<std::string> keys) {
    after = std::move(keys);
    return *this;
  }
};

/// What a loader does itself at a key's turn in the read order, given the section's node: it
/// reads a structure key (present or not: the step sees the whole section), or checks a key's
/// value with its own code after the schema read it. Keyed by the declared key.
using LoaderSteps = std::vector<std::pair<std::string, std::function<void(const YamlNode&)>>>;

template <typename S, typename Context = NoContext>
class SectionSchema {
 public:
  using F = Field<S, Context>;
  /// Reads one value (node, the section read so far, the context) into the member's type.
  template <typename T>
  using Reader = std::function<T(const YamlNode&, const S&, const Context&)>;

  explicit SectionSchema(std::string name) : name_(std::move(name)) {}

  /// A number (double or any arithmetic member), read by the accessor of its range.
  template <typename T>
  F& number(std::string key, Member<S, T> m, std::string unit, Range range, std::string doc) {
    return add<T>(std::move(key), m, FieldType::kNumber, std::move(unit), range, std::move(doc),
                  [](const YamlNode& n, const FieldInfo& info, const S&, const Context&) {
                    return static_cast<T>(readNumber(n, info));
                  });
  }
  template <typename T>
  F& integer(std::string key, Member<S, T> m, Range range, std::string doc) {
    return add<T>(std::move(key), m, FieldType::kInteger, "", range, std::move(doc),
                  [](const YamlNode& n, const FieldInfo& info, const S&, const Context&) {
                    return static_cast<T>(readInteger(n, info));
                  });
  }
  F& boolean(std::string key, Member<S, bool> m, std::string doc) {
    return add<bool>(
        std::move(key), m, FieldType::kBool, "", anyValue(), std::move(doc),
        [](const YamlNode& n, const FieldInfo&, const S&, const Context&) { return n.asBool(); });
  }
  F& string(std::string key, Member<S, std::string> m, bool non_empty, std::string doc) {
    F& f = add<std::string>(std::move(key), m, FieldType::kString, "", anyValue(), std::move(doc),
                            [](const YamlNode& n, const FieldInfo& info, const S&, const Context&) {
                              return info.non_empty ? n.asNonEmptyString() : n.asString();
                            });
    f.info.non_empty = non_empty;
    return f;
  }
  /// One of the named options (asChoice: an unknown name lists them, with a close match).
  template <typename T>
  F& choice(std::string key, Member<S, T> m, std::vector<std::pair<std::string, T>> options,
            std::string doc) {
    std::vector<std::string> names;
    for (const auto& o : options)
      names.push_back(o.first);
    F& f = add<T>(std::move(key), m, FieldType::kChoice, "", anyValue(), std::move(doc),
                  [options](const YamlNode& n, const FieldInfo& info, const S&, const Context&) {
                    return options[n.asChoice(info.choices)].second;
                  });
    f.info.choices = names;
    const T initial = m.get(S{});
    for (const auto& o : options)
      if (o.second == initial) {
        f.info.default_text = "`" + o.first + "`";
        f.info.default_json = Json(o.first);
      }
    return f;
  }
  /// An angle in radians or {deg: x}; what names it in messages.
  F& angle(std::string key, Member<S, double> m, std::string what, Range range, std::string doc) {
    F& f = add<double>(std::move(key), m, FieldType::kAngle, "rad", range, std::move(doc),
                       [](const YamlNode& n, const FieldInfo& info, const S&, const Context&) {
                         return readNumber(n, info);
                       });
    f.info.what = std::move(what);
    return f;
  }
  /// An angular rate in rad/s or {deg_s: x}.
  F& angularRate(std::string key, Member<S, double> m, Range range, std::string doc) {
    return add<double>(std::move(key), m, FieldType::kAngularRate, "rad/s", range, std::move(doc),
                       [](const YamlNode& n, const FieldInfo& info, const S&, const Context&) {
                         return readNumber(n, info);
                       });
  }
  /// Three numbers, each with |x| <= bound (a Vec3 member or an optional one).
  template <typename T>
  F& vec3(std::string key, Member<S, T> m, std::string unit, double bound, std::string doc) {
    F& f = add<T>(std::move(key), m, FieldType::kVector, std::move(unit), plausible(bound),
                  std::move(doc),
                  [](const YamlNode& n, const FieldInfo& info, const S&, const Context&) {
                    return T(n.asVec3Bounded(info.range.max));
                  });
    f.info.size = 3;
    return f;
  }
  /// A 6x6 matrix (6 rows of 6 numbers), each entry with |x| <= bound.
  template <typename T>
  F& matrix6(std::string key, Member<S, T> m, std::string unit, double bound, std::string doc) {
    F& f = add<T>(std::move(key), m, FieldType::kMatrix, std::move(unit), plausible(bound),
                  std::move(doc),
                  [](const YamlNode& n, const FieldInfo& info, const S&, const Context&) {
                    return T(n.asMat6Bounded(info.range.max));
                  });
    f.info.size = 6;
    return f;
  }
  /// Three angles named in messages by names (roll, pitch, yaw), each within one turn.
  F& angleList3(std::string key, Member<S, Vec3> m, std::vector<std::string> names,
                std::string doc) {
    F& f = add<Vec3>(std::move(key), m, FieldType::kAngleList, "rad",
                     plausible(YamlNode::kMaxAngle_rad), std::move(doc),
                     [](const YamlNode& n, const FieldInfo& info, const S&, const Context&) {
                       return Vec3(n.asAngleList(info.element_names, "", info.range.max));
                     });
    f.info.element_names = std::move(names);
    f.info.size = 3;
    return f;
  }
  /// A key with its own reader (a value whose limits depend on other keys or on the robot).
  template <typename T>
  F& custom(std::string key, Member<S, T> m, FieldType type, std::string unit, Range range,
            std::string doc, Reader<T> read) {
    return add<T>(std::move(key), m, type, std::move(unit), range, std::move(doc),
                  [read](const YamlNode& n, const FieldInfo&, const S& s, const Context& c) {
                    return read(n, s, c);
                  });
  }
  /// A key whose value the loader reads itself; json describes the value.
  F& structure(std::string key, std::string type_text, Json json, std::string doc) {
    F f;
    f.info.key = std::move(key);
    f.info.type = FieldType::kStructure;
    f.info.type_text = std::move(type_text);
    f.info.json = std::move(json);
    f.info.doc = std::move(doc);
    return push(std::move(f));
  }
  /// A rule that involves several keys (one excludes another, a key refuses what a type does
  /// not take), checked at its place in the list: after the keys before it, before the keys
  /// after it. Its errors are at the keys it names.
  void rule(std::function<void(const YamlNode&, S&, const Context&)> f) {
    steps_.push_back({-1, std::move(f)});
  }
  /// The section's own checks and settings once every key is read (errors at its keys).
  void finally(std::function<void(const YamlNode&, S&, const Context&)> f) {
    finally_ = std::move(f);
  }

  const std::string& name() const { return name_; }
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const F& f : fields_)
      out.push_back(f.info.key);
    return out;
  }

  /// Checks the keys, then takes each key's turn in the order of the list (a field with
  /// readAfter once the keys it names are read; a rule at its place): reads the key if present
  /// (a required one that is missing is an error at the section), runs its check, then the
  /// loader's step for it, if any. Last, the section's final check.
  void read(const YamlNode& node, S& out, const Context& context = Context{},
            const LoaderSteps& loader_steps = {}) const {
    node.checkKeys(keys());
    for (const auto& step : loader_steps)
      fieldIndex(step.first);  // a step for an undeclared key is a mistake of the loader
    for (const int i : readOrder()) {
      const Step& step = steps_[static_cast<std::size_t>(i)];
      if (step.field < 0) {
        step.rule(node, out, context);
        continue;
      }
      const F& f = fields_[static_cast<std::size_t>(step.field)];
      const auto own = std::find_if(loader_steps.begin(), loader_steps.end(),
                                    [&f](const auto& s) { return s.first == f.info.key; });
      readField(node, f, out, context, own != loader_steps.end());
      if (own != loader_steps.end()) own->second(node);
    }
    if (finally_) finally_(node, out, context);
  }
  /// Reads one key only (the caller checks the section's keys): for a section whose keys are
  /// read in an order set by what they depend on, or beside keys of its own structure.
  void readKey(const YamlNode& node, const std::string& key, S& out,
               const Context& context = Context{}) const {
    readField(node, fields_[static_cast<std::size_t>(fieldIndex(key))], out, context, false);
  }

  /// The steps in the order read takes them: by the list, each field with readAfter once the
  /// keys it names are read (a field or rule waiting for none keeps its place).
  std::vector<int> readOrder() const {
    std::vector<int> order;
    std::vector<bool> taken(steps_.size(), false), read(fields_.size(), false);
    while (order.size() < steps_.size()) {
      int next = -1;
      for (std::size_t i = 0; i < steps_.size() && next < 0; ++i) {
        if (taken[i]) continue;
        bool ready = true;
        if (steps_[i].field >= 0)
          for (const std::string& key : fields_[static_cast<std::size_t>(steps_[i].field)].after)
            ready = ready && read[static_cast<std::size_t>(fieldIndex(key))];
        if (ready) next = static_cast<int>(i);
      }
      if (next < 0)
        throw std::logic_error("the readAfter keys of section '" + name_ + "' form a cycle");
      taken[static_cast<std::size_t>(next)] = true;
      if (steps_[static_cast<std::size_t>(next)].field >= 0)
        read[static_cast<std::size_t>(steps_[static_cast<std::size_t>(next)].field)] = true;
      order.push_back(next);
    }
    return order;
  }

  SectionInfo info() const {
    SectionInfo s{name_, {}};
    for (const F& f : fields_)
      s.fields.push_back(f.info);
    return s;
  }

 private:
  template <typename T>
  using InfoReader = std::function<T(const YamlNode&, const FieldInfo&, const S&, const Context&)>;

  /// A field's turn, or a rule (field < 0).
  struct Step {
    int field = -1;
    std::function<void(const YamlNode&, S&, const Context&)> rule;
  };

  int fieldIndex(const std::string& key) const {
    for (std::size_t i = 0; i < fields_.size(); ++i)
      if (fields_[i].info.key == key) return static_cast<int>(i);
    throw std::logic_error("no key '" + key + "' declared in section '" + name_ + "'");
  }

  F& push(F f) {
    steps_.push_back({static_cast<int>(fields_.size()), {}});
    fields_.push_back(std::move(f));
    return fields_.back();
  }

  /// Reads a present key by its declaration. A structure key is the loader's: with a step of
  /// the loader, a missing required one is an error here; without, it is left alone.
  static void readField(const YamlNode& node, const F& f, S& out, const Context& context,
                        bool loader_step) {
    if (!f.read && !loader_step) return;
    std::optional<YamlNode> v = node.find(f.info.key);
    const bool required = f.info.required || (f.required_when && f.required_when(out, context));
    if (!v && required) v = node.required(f.info.key);  // throws at the section
    if (!v || !f.read) return;
    f.read(*v, f.info, out, context);
    if (f.check) f.check(*v, out, context);
  }

  template <typename T>
  F& add(std::string key, Member<S, T> m, FieldType type, std::string unit, Range range,
         std::string doc, InfoReader<T> read) {
    F f;
    f.info.key = std::move(key);
    f.info.type = type;
    f.info.unit = std::move(unit);
    f.info.range = range;
    f.info.doc = std::move(doc);
    f.read = [m, read](const YamlNode& n, const FieldInfo& info, S& s, const Context& c) {
      m.ref(s) = read(n, info, s, c);
    };
    // The default is the member's initial value (an optional one has none: a text says it).
    const S initial{};
    if constexpr (std::is_same_v<T, bool>) {
      f.info.default_text = m.get(initial) ? "true" : "false";
      f.info.default_json = Json(m.get(initial));
    } else if constexpr (std::is_arithmetic_v<T>) {
      const double v = static_cast<double>(m.get(initial));
      if (v == kUnbounded) {
        f.info.default_text = "none";
      } else {
        f.info.default_text = docNumber(v);
        f.info.default_json = Json(v);
      }
    } else if constexpr (std::is_same_v<T, std::string>) {
      f.info.default_text = m.get(initial).empty() ? "empty" : "`" + m.get(initial) + "`";
      f.info.default_json = Json(m.get(initial));
    } else if constexpr (std::is_same_v<T, Vec3>) {
      const Vec3& v = m.get(initial);
      f.info.default_text =
          "[" + docNumber(v[0]) + ", " + docNumber(v[1]) + ", " + docNumber(v[2]) + "]";
      f.info.default_json = Json::array().push(v[0]).push(v[1]).push(v[2]);
    }
    return push(std::move(f));
  }

  std::string name_;
  std::vector<F> fields_;
  std::vector<Step> steps_;  ///< the fields and rules in the order of their declaration
  std::function<void(const YamlNode&, S&, const Context&)> finally_;
};

}  // namespace aiauv::io
