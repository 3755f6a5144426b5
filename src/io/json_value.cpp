#include "io/json_value.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

namespace aiauv::io {

Json::Json(bool value) : kind_(Kind::kBool), bool_(value) {}
Json::Json(double value) : kind_(Kind::kNumber), number_(value) {
  // JSON has no infinity or NaN: a schema bound must be a finite number.
  if (!std::isfinite(value)) throw std::invalid_argument("JSON number must be finite");
}
Json::Json(const char* value) : Json(std::string(value)) {}
Json::Json(std::string value) : kind_(Kind::kString), string_(std::move(value)) {}

Json Json::object() {
  Json j;
  j.kind_ = Kind::kObject;
  return j;
}

Json Json::array() {
  Json j;
  j.kind_ = Kind::kArray;
  return j;
}

Json Json::strings(const std::vector<std::string>& values) {
  Json j = array();
  for (const std::string& v : values)
    j.push(v);
  return j;
}

Json& Json::set(const std::string& key, Json value) {
  if (kind_ != Kind::kObject) throw std::logic_error("Json::set on a value that is not an object");
  const auto it =
      std::find_if(members_.begin(), members_.end(), [&](const auto& m) { return m.first == key; });
  if (it != members_.end())
    it->second = std::move(value);
  else
    members_.emplace_back(key, std::move(value));
  return *this;
}

Json& Json::merge(const Json& other) {
  for (const auto& [key, value] : other.members_)
    set(key, value);
  return *this;
}

Json& Json::push(Json value) {
  if (kind_ != Kind::kArray) throw std::logic_error("Json::push on a value that is not an array");
  members_.emplace_back(std::string(), std::move(value));
  return *this;
}

bool Json::has(const std::string& key) const {
  return std::any_of(members_.begin(), members_.end(),
                     [&](const auto& m) { return m.first == key; });
}

namespace {

void writeString(std::string& out, const std::string& s) {
  out += '"';
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

/// The shortest text that reads back to x (integers as integers: 100, 10000000).
std::string numberText(double x) {
  char buf[32];
  if (x == std::floor(x) && std::abs(x) < 1e15) {
    std::snprintf(buf, sizeof buf, "%.0f", x);
    return buf;
  }
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x) break;
  }
  return buf;
}

}  // namespace

void Json::write(std::string& out, int depth) const {
  const std::string indent(static_cast<size_t>(2 * (depth + 1)), ' ');
  switch (kind_) {
    case Kind::kNull:
      out += "null";
      return;
    case Kind::kBool:
      out += bool_ ? "true" : "false";
      return;
    case Kind::kNumber:
      out += numberText(number_);
      return;
    case Kind::kString:
      writeString(out, string_);
      return;
    case Kind::kArray:
    case Kind::kObject:
      break;
  }
  const bool object = kind_ == Kind::kObject;
  if (members_.empty()) {
    out += object ? "{}" : "[]";
    return;
  }
  out += object ? "{\n" : "[\n";
  for (size_t i = 0; i < members_.size(); ++i) {
    out += indent;
    if (object) {
      writeString(out, members_[i].first);
      out += ": ";
    }
    members_[i].second.write(out, depth + 1);
    out += i + 1 < members_.size() ? ",\n" : "\n";
  }
  out += std::string(static_cast<size_t>(2 * depth), ' ') + (object ? "}" : "]");
}

std::string Json::dump() const {
  std::string out;
  write(out, 0);
  return out + "\n";
}

}  // namespace aiauv::io
