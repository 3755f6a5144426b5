#pragma once
// A small JSON document builder for the schemas `aiauv-sim schema` prints (objects keep their
// keys in insertion order, so the output is stable and reads in declaration order).
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace aiauv::io {

class Json {
 public:
  Json() = default;  ///< null
  Json(bool value);
  Json(double value);
  Json(int value) : Json(static_cast<double>(value)) {}
  Json(const char* value);
  Json(std::string value);

  static Json object();
  static Json array();
  /// An array of strings (enum lists, required keys).
  static Json strings(const std::vector<std::string>& values);

  /// Sets key of an object (replacing an earlier value of key); returns *this for chaining.
  Json& set(const std::string& key, Json value);
  /// Sets every member of the object other (in its order); returns *this.
  Json& merge(const Json& other);
  /// Appends to an array.
  Json& push(Json value);
  bool isObject() const { return kind_ == Kind::kObject; }
  bool has(const std::string& key) const;

  /// The document, indented by two spaces per level.
  std::string dump() const;

 private:
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  void write(std::string& out, int depth) const;

  Kind kind_ = Kind::kNull;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<std::pair<std::string, Json>> members_;  ///< object members or array elements
};

}  // namespace aiauv::io
