#pragma once
// Minimal streaming JSON writer for machine-readable CLI output (no JSON library in the
// dependency set). Doubles are written with 17 significant digits so they round-trip;
// non-finite values become null.
#include <ostream>
#include <string>
#include <vector>

#include "aiauv/math/types.hpp"

namespace aiauv::cli {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(const std::string& k);
  JsonWriter& value(double v);
  JsonWriter& value(int v);
  JsonWriter& value(const std::string& v);
  JsonWriter& value(const char* v) { return value(std::string(v)); }
  /// A vector as an array of numbers.
  JsonWriter& vector(const Eigen::Ref<const VecX>& v);
  /// A matrix as an array of rows.
  JsonWriter& matrix(const Eigen::Ref<const MatX>& m);

 private:
  void separator();
  std::ostream& out_;
  std::vector<bool> first_;  // one flag per open container: no element written yet
  bool after_key_ = false;
};

}  // namespace aiauv::cli
