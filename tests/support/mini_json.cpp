#include "support/mini_json.hpp"

#include <cctype>
#include <cstdlib>
#include <stdexcept>

namespace aiauv::test {
namespace {

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  JsonValue document() {
    JsonValue v = value();
    skip();
    if (i_ != s_.size()) fail("trailing characters");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error("JSON: " + what + " at offset " + std::to_string(i_));
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_])))
      ++i_;
  }
  bool consume(const std::string& word) {
    if (s_.compare(i_, word.size(), word) != 0) return false;
    i_ += word.size();
    return true;
  }
  JsonValue value() {
    skip();
    if (i_ >= s_.size()) fail("unexpected end");
    JsonValue v;
    const char c = s_[i_];
    if (c == '{') {
      v.kind = JsonValue::Kind::kObject;
      ++i_;
      skip();
      if (s_[i_] == '}') return ++i_, v;
      while (true) {
        skip();
        const std::string key = stringLiteral();
        skip();
        if (s_[i_++] != ':') fail("expected ':'");
        v.object[key] = value();
        skip();
        if (s_[i_] == ',') {
          ++i_;
          continue;
        }
        if (s_[i_++] != '}') fail("expected '}'");
        return v;
      }
    }
    if (c == '[') {
      v.kind = JsonValue::Kind::kArray;
      ++i_;
      skip();
      if (s_[i_] == ']') return ++i_, v;
      while (true) {
        v.array.push_back(value());
        skip();
        if (s_[i_] == ',') {
          ++i_;
          continue;
        }
        if (s_[i_++] != ']') fail("expected ']'");
        return v;
      }
    }
    if (c == '"') {
      v.kind = JsonValue::Kind::kString;
      v.string = stringLiteral();
      return v;
    }
    if (consume("null")) return v;
    if (consume("true")) {
      v.kind = JsonValue::Kind::kBool;
      v.boolean = true;
      return v;
    }
    if (consume("false")) {
      v.kind = JsonValue::Kind::kBool;
      return v;
    }
    const char* begin = s_.c_str() + i_;
    char* end = nullptr;
    v.number = std::strtod(begin, &end);
    if (end == begin) fail("unexpected character");
    v.kind = JsonValue::Kind::kNumber;
    i_ += static_cast<size_t>(end - begin);
    return v;
  }
  std::string stringLiteral() {
    if (s_[i_] != '"') fail("expected a string");
    ++i_;
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') {
        ++i_;
        const char e = s_[i_];
        if (e == 'n')
          out += '\n';
        else if (e == 't')
          out += '\t';
        else if (e == 'u') {
          out += '?';
          i_ += 4;
        } else
          out += e;
        ++i_;
      } else {
        out += s_[i_++];
      }
    }
    if (i_ >= s_.size()) fail("unterminated string");
    ++i_;
    return out;
  }

  const std::string& s_;
  size_t i_ = 0;
};

}  // namespace

const JsonValue& JsonValue::operator[](const std::string& key) const {
  const auto it = object.find(key);
  if (it == object.end()) throw std::runtime_error("JSON: no key '" + key + "'");
  return it->second;
}

VecX JsonValue::asVector() const {
  VecX v(static_cast<Eigen::Index>(array.size()));
  for (size_t i = 0; i < array.size(); ++i) {
    if (array[i].kind != Kind::kNumber) throw std::runtime_error("JSON: not a number");
    v[static_cast<Eigen::Index>(i)] = array[i].number;
  }
  return v;
}

MatX JsonValue::asMatrix() const {
  if (array.empty()) return MatX();
  const auto rows = static_cast<Eigen::Index>(array.size());
  const auto cols = static_cast<Eigen::Index>(array[0].array.size());
  MatX m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    const VecX row = array[static_cast<size_t>(r)].asVector();
    if (row.size() != cols) throw std::runtime_error("JSON: ragged matrix");
    m.row(r) = row.transpose();
  }
  return m;
}

JsonValue parseJson(const std::string& text) {
  return Parser(text).document();
}

}  // namespace aiauv::test
