#include "cli/number_checks.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "aiauv/app/input_guard.hpp"

namespace aiauv::cli {
namespace {

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// The option's text as a finite double, or an error message.
std::string parseFinite(const std::string& text, double& value) {
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0')
    return "expected a number, got '" + text + "'";
  if (!std::isfinite(value)) return "must be a finite number, got " + text;
  return "";
}

}  // namespace

CLI::Validator finiteAtLeast(double min, bool strict) {
  const std::string bound = (strict ? "> " : ">= ") + shortNumber(min);
  return CLI::Validator(
      [min, strict, bound](std::string& text) -> std::string {
        double v = 0.0;
        if (std::string why = parseFinite(text, v); !why.empty()) return why;
        if (strict ? !(v > min) : !(v >= min)) return "must be " + bound + ", got " + text;
        return "";
      },
      "NUMBER " + bound);
}

CLI::Validator finiteBetween(double min, double max) {
  const std::string bound = "in [" + shortNumber(min) + ", " + shortNumber(max) + "]";
  return CLI::Validator(
      [min, max, bound](std::string& text) -> std::string {
        double v = 0.0;
        if (std::string why = parseFinite(text, v); !why.empty()) return why;
        if (!(v >= min && v <= max)) return "must be " + bound + ", got " + text;
        return "";
      },
      "NUMBER " + bound);
}

CLI::Validator finiteNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        return parseFinite(text, v);
      },
      "NUMBER");
}

CLI::Validator readTimeoutSeconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0.0;
        if (std::string why = parseFinite(text, v); !why.empty()) return why;
        if (v < 0.0 || v > kMaxReadTimeoutS)
          return "must be 0 (no deadline) or a number of seconds up to " +
                 shortNumber(kMaxReadTimeoutS) + ", got " + text;
        return "";
      },
      "SECONDS");
}

}  // namespace aiauv::cli
