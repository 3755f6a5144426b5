#include "cli/json_writer.hpp"

#include <cmath>
#include <cstdio>

namespace aiauv::cli {

void JsonWriter::separator() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ << ',';
    first_.back() = false;
  }
}

JsonWriter& JsonWriter::beginObject() {
  separator();
  out_ << '{';
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::endObject() {
  first_.pop_back();
  out_ << '}';
  return *this;
}
JsonWriter& JsonWriter::beginArray() {
  separator();
  out_ << '[';
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::endArray() {
  first_.pop_back();
  out_ << ']';
  return *this;
}
JsonWriter& JsonWriter::key(const std::string& k) {
  value(k);
  out_ << ':';
  after_key_ = true;
  return *this;
}
JsonWriter& JsonWriter::value(double v) {
  separator();
  if (!std::isfinite(v)) {
    out_ << "null";
  } else {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out_ << buf;
  }
  return *this;
}
JsonWriter& JsonWriter::value(int v) {
  separator();
  out_ << v;
  return *this;
}
JsonWriter& JsonWriter::value(const std::string& v) {
  separator();
  out_ << '"';
  for (char c : v) {
    switch (c) {
      case '"':
        out_ << "\\\"";
        break;
      case '\\':
        out_ << "\\\\";
        break;
      case '\n':
        out_ << "\\n";
        break;
      case '\t':
        out_ << "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out_ << buf;
        } else {
          out_ << c;
        }
    }
  }
  out_ << '"';
  return *this;
}
JsonWriter& JsonWriter::vector(const Eigen::Ref<const VecX>& v) {
  beginArray();
  for (Eigen::Index i = 0; i < v.size(); ++i)
    value(v[i]);
  return endArray();
}
JsonWriter& JsonWriter::matrix(const Eigen::Ref<const MatX>& m) {
  beginArray();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    vector(m.row(r).transpose());
  return endArray();
}

}  // namespace aiauv::cli
