#include "app/key_path.hpp"

#include <algorithm>

namespace aiauv::app {

std::vector<KeyPathSegment> parseKeyPath(const std::string& path, Wildcard wildcard) {
  if (path.size() > kMaxKeyPathChars)
    throw KeyPathError(KeyPathError::Kind::kTooLong,
                       "key path too long: " + std::to_string(path.size()) +
                           " characters, at most " + std::to_string(kMaxKeyPathChars));
  const auto bad = [](const std::string& why) {
    return KeyPathError(KeyPathError::Kind::kMalformed, why);
  };
  const bool star = wildcard == Wildcard::kAllowed;
  std::vector<KeyPathSegment> out;
  std::size_t i = 0;
  while (i < path.size()) {
    if (path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos) throw bad("missing ']'");
      const std::string inner = path.substr(i + 1, close - i - 1);
      if (star && inner == "*") {
        out.push_back({"", KeyPathSegment::kEveryElement});
      } else {
        if (inner.empty() || inner.find_first_not_of("0123456789") != std::string::npos)
          throw bad("list index '" + inner + "' is " +
                    (star ? "neither a non-negative integer nor *" : "not a non-negative integer"));
        if (inner.size() > 9) throw bad("list index '" + inner + "' is too large");
        out.push_back({"", std::stol(inner)});
      }
      i = close + 1;
      if (i < path.size() && path[i] != '.' && path[i] != '[')
        throw bad("expected '.' or '[' after ']'");
      if (i < path.size() && path[i] == '.' && ++i == path.size()) throw bad("empty key");
      continue;
    }
    const std::size_t end = path.find_first_of(".[]", i);
    if (end != std::string::npos && path[end] == ']') throw bad("']' without '['");
    const std::string key = path.substr(i, end == std::string::npos ? std::string::npos : end - i);
    if (key.empty()) throw bad("empty key");
    out.push_back({key, KeyPathSegment::kEveryElement});
    if (end == std::string::npos) break;
    i = path[end] == '.' ? end + 1 : end;
    if (i == path.size()) throw bad("empty key");
  }
  if (out.empty()) throw bad("empty");
  if (out.size() > kMaxKeyPathSegments)
    throw KeyPathError(KeyPathError::Kind::kTooDeep,
                       "key path too deep: " + std::to_string(out.size()) + " segments, at most " +
                           std::to_string(kMaxKeyPathSegments));
  return out;
}

std::string keyPathText(const std::vector<KeyPathSegment>& segments, std::size_t n) {
  std::string out;
  for (std::size_t i = 0; i < n && i < segments.size(); ++i) {
    const KeyPathSegment& s = segments[i];
    if (!s.isIndex())
      out += (out.empty() ? "" : ".") + s.key;
    else
      out += "[" + (s.isEveryElement() ? std::string("*") : std::to_string(s.index)) + "]";
  }
  return out;
}

const std::vector<FileSection>& fileSections() {
  static const std::vector<FileSection> sections = {{"robot", "robot"},
                                                    {"controller_robot", "robot"},
                                                    {"controller", "controller"},
                                                    {"kinematic_control", "kinematic-control"}};
  return sections;
}

const FileSection* findFileSection(const std::string& key) {
  const std::vector<FileSection>& all = fileSections();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const FileSection& s) { return s.key == key; });
  return it == all.end() ? nullptr : &*it;
}

}  // namespace aiauv::app
