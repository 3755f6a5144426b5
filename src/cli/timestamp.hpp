#pragma once
// Time stamps of progress lines (run, sweep): ISO 8601 UTC to the second, 2026-12-15T04:05:06Z.
#include <ctime>
#include <string>

namespace aiauv::cli {

inline std::string utcTimestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buf;
}

}  // namespace aiauv::cli
