#pragma once
// A small JSON reader for tests of the CLI's --json output (no JSON library in the
// dependency set). Throws std::runtime_error on malformed input.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "aiauv/math/types.hpp"

namespace aiauv::test {

struct JsonValue {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject } kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> array;
  std::map<std::string, JsonValue> object;

  const JsonValue& operator[](const std::string& key) const;
  const JsonValue& operator[](size_t i) const { return array.at(i); }
  bool has(const std::string& key) const { return object.count(key) > 0; }
  /// An array of numbers as a vector; an array of equal-length arrays as a matrix (rows).
  VecX asVector() const;
  MatX asMatrix() const;
};

JsonValue parseJson(const std::string& text);

}  // namespace aiauv::test
