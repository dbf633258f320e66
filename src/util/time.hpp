#pragma once
// Time stamps of the current time (run ids, report footers, gain-file provenance).
#include <ctime>
#include <string>

namespace tras::util {

enum class Zone { Utc, Local };

/// The current time formatted by std::strftime `format` in UTC or local time.
inline std::string timeStamp(const char* format, Zone zone) {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  if (zone == Zone::Utc)
    gmtime_r(&t, &tm);
  else
    localtime_r(&t, &tm);
  char buf[64];
  const std::size_t n = std::strftime(buf, sizeof buf, format, &tm);
  return std::string(buf, n);
}

/// Default run ids: local time as YYYYmmdd-HHMMSS.
inline std::string timestamp() {
  return timeStamp("%Y%m%d-%H%M%S", Zone::Local);
}

/// ISO 8601 UTC, e.g. 2026-01-01T00:00:00Z.
inline std::string isoUtc() {
  return timeStamp("%Y-%m-%dT%H:%M:%SZ", Zone::Utc);
}

}  // namespace tras::util
