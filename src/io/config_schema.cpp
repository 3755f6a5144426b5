#include "io/config_schema.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace aiauv::io {

namespace {

constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;

/// The sign rule of a number read in a degree form (the accessors check only its bound).
void checkSign(const YamlNode& node, const Range& r, double value) {
  const std::string got = node.isMap() ? "" : ", got " + node.asString();
  if (r.rule == Range::Rule::kPositive && !(value > 0.0)) node.fail("must be positive" + got);
  if (r.rule == Range::Rule::kNonNegative && value < 0.0) node.fail("must not be negative" + got);
}

}  // namespace

double readNumber(const YamlNode& node, const FieldInfo& info) {
  if (info.accepts_none && node.isPlainScalar() && node.asString() == "none") return kUnbounded;
  const Range& r = info.range;
  if (info.type == FieldType::kAngle) {
    const double value =
        node.asAngle(info.what, std::isfinite(r.max) ? r.max : YamlNode::kMaxAngle_rad);
    checkSign(node, r, value);
    return value;
  }
  if (info.type == FieldType::kAngularRate && node.isMap()) {
    const double value = node.asAngularRate(r.max);
    checkSign(node, r, value);
    return value;
  }
  const bool bounded = std::isfinite(r.max);
  switch (r.rule) {
    case Range::Rule::kAny:
      return node.asDouble();
    case Range::Rule::kPositive:
      return bounded ? node.asPositiveDoubleAtMost(r.max) : node.asPositiveDouble();
    case Range::Rule::kNonNegative:
      return bounded ? node.asNonNegativeDoubleAtMost(r.max) : node.asNonNegativeDouble();
    case Range::Rule::kPlausible:
      return node.asPlausibleDouble(r.max);
    case Range::Rule::kInRange:
      return node.asDoubleInRange(r.min, r.max);
    case Range::Rule::kWithin:
      return node.asPositiveDoubleWithin(r.min, r.max);
    case Range::Rule::kAtLeast:
      break;
  }
  const double value = node.asDouble();
  if (value < r.min) node.fail("must be at least " + docNumber(r.min) + ", got " + node.asString());
  return value;
}

int readInteger(const YamlNode& node, const FieldInfo& info) {
  const Range& r = info.range;
  switch (r.rule) {
    case Range::Rule::kInRange:
      return node.asIntInRange(static_cast<int>(r.min), static_cast<int>(r.max));
    case Range::Rule::kAtLeast:
      return node.asIntAtLeast(static_cast<int>(r.min));
    case Range::Rule::kWithin:
      return node.asIntWithin(static_cast<int>(r.min), static_cast<int>(r.max));
    default:
      return node.asInt();
  }
}

std::string docNumber(double x) {
  if (x == YamlNode::kMaxAngle_rad) return "2π";
  if (std::isinf(x)) return x > 0 ? "∞" : "−∞";
  char buf[40];
  if (x == std::floor(x) && std::abs(x) < 1e5) {
    std::snprintf(buf, sizeof buf, "%.0f", x);
    return buf;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  // 1e-06 -> 1e-6, 1e+07 -> 1e7.
  std::string text = buf;
  const size_t e = text.find('e');
  if (e == std::string::npos) return text;
  std::string exponent = text.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent.erase(0, exponent[0] == '-' || exponent[0] == '+' ? 1 : 0);
  exponent.erase(0, exponent.find_first_not_of('0'));
  return text.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
}

namespace {

std::string rangeText(const Range& r) {
  const bool bounded = std::isfinite(r.max);
  switch (r.rule) {
    case Range::Rule::kAny:
      return "";
    case Range::Rule::kPositive:
      return bounded ? "(0, " + docNumber(r.max) + "]" : "> 0";
    case Range::Rule::kNonNegative:
      return bounded ? "[0, " + docNumber(r.max) + "]" : "≥ 0";
    case Range::Rule::kPlausible:
      return "|x| ≤ " + docNumber(r.max);
    case Range::Rule::kInRange:
    case Range::Rule::kWithin:
      return "[" + docNumber(r.min) + ", " + docNumber(r.max) + "]";
    case Range::Rule::kAtLeast:
      return "≥ " + docNumber(r.min);
  }
  return "";
}

/// "a, b or c".
std::string listText(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : i + 1 == items.size() ? " or " : ", ") + items[i];
  return out;
}

/// "a, b, c".
std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items)
    out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::string choiceText(const std::vector<std::string>& choices) {
  std::vector<std::string> quoted;
  for (const std::string& c : choices)
    quoted.push_back("`" + c + "`");
  return listText(quoted);
}

std::string typeText(const FieldInfo& f) {
  if (!f.type_text.empty()) return f.type_text;
  std::string number;
  switch (f.type) {
    case FieldType::kBool:
      return "true or false";
    case FieldType::kString:
      return f.non_empty ? "string, non-empty" : "string";
    case FieldType::kChoice:
      return choiceText(f.choices);
    case FieldType::kStructure:
      return "map";
    case FieldType::kVector:
      return std::to_string(f.size) + " numbers, each " + rangeText(f.range);
    case FieldType::kMatrix:
      return std::to_string(f.size) + "×" + std::to_string(f.size) + " matrix, entries " +
             rangeText(f.range);
    case FieldType::kAngleList:
      return std::to_string(f.size) + " angles (" + joined(f.element_names) + "), each " +
             "|angle| ≤ " + docNumber(f.range.max) + ", or `{deg: [...]}`";
    case FieldType::kInteger:
      number = "integer";
      break;
    case FieldType::kNumberOrList:
      number = "number or list of numbers";
      break;
    default:
      number = "number";
      break;
  }
  const std::string range = rangeText(f.range);
  if (!range.empty()) number += (range[0] == '(' || range[0] == '[' ? " in " : " ") + range;
  // The forms a value may take: "number > 0, `{deg_s: x}` or `none`".
  std::vector<std::string> forms = {number};
  if (f.type == FieldType::kAngle) forms.push_back("`{deg: x}`");
  if (f.type == FieldType::kAngularRate) forms.push_back("`{deg_s: x}`");
  if (f.accepts_none) forms.push_back("`none`");
  return listText(forms);
}

Json numberSchema(const Range& r, bool integer, double scale = 1.0) {
  Json s = Json::object();
  s.set("type", integer ? "integer" : "number");
  const bool bounded = std::isfinite(r.max);
  switch (r.rule) {
    case Range::Rule::kAny:
      break;
    case Range::Rule::kPositive:
      s.set("exclusiveMinimum", 0.0);
      break;
    case Range::Rule::kNonNegative:
      s.set("minimum", 0.0);
      break;
    case Range::Rule::kPlausible:
    case Range::Rule::kInRange:
    case Range::Rule::kAtLeast:
    case Range::Rule::kWithin:
      s.set("minimum", r.min * scale);
      break;
  }
  if (bounded && r.rule != Range::Rule::kAny) s.set("maximum", r.max * scale);
  return s;
}

/// {key: number} (the degree forms {deg: x}, {deg_s: x}).
Json degreeForm(const char* key, const Range& r) {
  return Json::object()
      .set("type", "object")
      .set("properties", Json::object().set(key, numberSchema(r, false, kDegPerRad)))
      .set("required", Json::strings({key}))
      .set("additionalProperties", false);
}

Json anyOf(std::vector<Json> options) {
  Json list = Json::array();
  for (Json& o : options)
    list.push(std::move(o));
  return Json::object().set("anyOf", std::move(list));
}

/// A list of exactly n items of one schema.
Json fixedList(const Json& item, int n) {
  return Json::object()
      .set("type", "array")
      .set("items", item)
      .set("minItems", n)
      .set("maxItems", n);
}

Json noneWord() {
  return Json::object().set("const", "none");
}

/// A doc line for an editor's hover text: links [text](target) become their text, and the
/// table's escaped bars plain ones.
std::string plainText(const std::string& doc) {
  std::string out;
  for (size_t i = 0; i < doc.size(); ++i) {
    if (doc[i] == '\\' && i + 1 < doc.size() && doc[i + 1] == '|') continue;
    if (doc[i] == '[') {
      const size_t close = doc.find("](", i);
      const size_t end = close == std::string::npos ? close : doc.find(')', close);
      if (end != std::string::npos && doc.find('[', i + 1) > close) {
        out += doc.substr(i + 1, close - i - 1);
        i = end;
        continue;
      }
    }
    out += doc[i];
  }
  return out;
}

}  // namespace

Json jsonSchema(const FieldInfo& f) {
  Json s;
  switch (f.type) {
    case FieldType::kNumber:
    case FieldType::kInteger:
      s = numberSchema(f.range, f.type == FieldType::kInteger);
      if (f.accepts_none) s = anyOf({s, noneWord()});
      break;
    case FieldType::kBool:
      s = Json::object().set("type", "boolean");
      break;
    case FieldType::kString:
      s = Json::object().set("type", "string");
      if (f.non_empty) s.set("minLength", 1);
      break;
    case FieldType::kChoice:
      s = Json::object().set("enum", Json::strings(f.choices));
      break;
    case FieldType::kAngle:
      s = anyOf({numberSchema(f.range, false), degreeForm("deg", f.range)});
      break;
    case FieldType::kAngularRate:
      s = f.accepts_none
              ? anyOf({numberSchema(f.range, false), degreeForm("deg_s", f.range), noneWord()})
              : anyOf({numberSchema(f.range, false), degreeForm("deg_s", f.range)});
      break;
    case FieldType::kNumberOrList: {
      const Json n = numberSchema(f.range, false);
      s = anyOf({n, Json::object().set("type", "array").set("items", n)});
      break;
    }
    case FieldType::kVector:
      s = fixedList(numberSchema(f.range, false), f.size);
      break;
    case FieldType::kMatrix:
      s = fixedList(fixedList(numberSchema(f.range, false), f.size), f.size);
      break;
    case FieldType::kAngleList: {
      const Json angle = numberSchema(f.range, false);
      const Json element = anyOf({angle, degreeForm("deg", f.range)});
      s = anyOf({fixedList(element, f.size),
                 Json::object()
                     .set("type", "object")
                     .set("properties", Json::object().set(
                                            "deg", fixedList(numberSchema(f.range, false,
                                                                          kDegPerRad),
                                                             f.size)))
                     .set("required", Json::strings({"deg"}))
                     .set("additionalProperties", false)});
      break;
    }
    case FieldType::kStructure:
      break;
  }
  if (f.json) s = *f.json;
  if (!s.isObject()) s = Json::object();
  std::string description = plainText(f.doc);
  if (!f.unit.empty()) description += " [" + f.unit + "]";
  if (!description.empty() && !s.has("description")) s.set("description", description);
  if (f.default_json) s.set("default", *f.default_json);
  return s;
}

Json jsonSchema(const SectionInfo& section) {
  Json properties = Json::object();
  std::vector<std::string> required;
  for (const FieldInfo& f : section.fields) {
    properties.set(f.key, jsonSchema(f));
    if (f.required) required.push_back(f.key);
  }
  Json s = Json::object().set("type", "object").set("properties", std::move(properties));
  if (!required.empty()) s.set("required", Json::strings(required));
  s.set("additionalProperties", false);
  return s;
}

namespace {

/// A table cell's text: a `|` in it (|sᵢ|) would end the cell.
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

}  // namespace

std::string markdownTable(const SectionInfo& section) {
  std::string out = "| key | type | unit | default | meaning |\n|---|---|---|---|---|\n";
  for (const FieldInfo& f : section.fields)
    out += "| `" + f.key + "` | " + cell(typeText(f)) + " | " + cell(f.unit) + " | " +
           cell(f.required ? "**required**" : f.default_text) + " | " + cell(f.doc) + " |\n";
  return out;
}

}  // namespace aiauv::io
