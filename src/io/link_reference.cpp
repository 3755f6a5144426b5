#include "io/link_reference.hpp"

#include <algorithm>

namespace aiauv::io {

std::optional<int> parseDecimalInteger(const std::string& text, int min, int max,
                                       bool& out_of_range) {
  out_of_range = false;
  const bool sign = !text.empty() && (text[0] == '+' || text[0] == '-');
  const std::string digits = text.substr(sign ? 1 : 0);
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
    return std::nullopt;
  const std::size_t first = std::min(digits.find_first_not_of('0'), digits.size());
  // More than 9 significant digits is beyond any int bound; fewer never overflows a long.
  const std::string significant = digits.substr(first);
  if (significant.size() > 9) {
    out_of_range = true;
    return std::nullopt;
  }
  const long magnitude = significant.empty() ? 0L : std::stol(significant);
  const long value = sign && text[0] == '-' ? -magnitude : magnitude;
  if (value < min || value > max) {
    out_of_range = true;
    return std::nullopt;
  }
  return static_cast<int>(value);
}

int resolveLinkReference(const YamlNode& ref, const std::vector<std::string>& names,
                         const std::unordered_map<std::string, int>* index) {
  if (!ref.isScalar())
    ref.fail("expected a link name or a 1-based link number, got " + ref.describe());
  const std::string text = ref.asString();
  const int count = static_cast<int>(names.size());
  if (ref.isPlainScalar()) {
    bool out_of_range = false;
    if (const std::optional<int> number = parseDecimalInteger(text, 1, count, out_of_range))
      return *number - 1;
    if (out_of_range)
      ref.fail("link number " + text + " is out of range: there are " + std::to_string(count) +
               " links, numbered from 1");
  }
  if (text.empty()) ref.asNonEmptyString();  // its message
  if (index) {
    const auto it = index->find(text);
    if (it != index->end()) return it->second;
  } else {
    const auto it = std::find(names.begin(), names.end(), text);
    if (it != names.end()) return static_cast<int>(it - names.begin());
  }
  std::string message = "unknown link '" + text + "'";
  if (const auto suggestion = closestMatch(text, names))
    message += "; did you mean '" + *suggestion + "'?";
  ref.fail(message);
}

}  // namespace aiauv::io
