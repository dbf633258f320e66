#pragma once
// Names for files and run directories.
#include <cctype>
#include <ctime>
#include <string>

namespace tras::util {

/// "CCPIDC (PSO)" -> "ccpidc_pso": lower-case letters, digits, '.' and '-'; runs of anything
/// else become one '_'. Empty input gives `fallback`.
inline std::string slug(const std::string& s, const std::string& fallback = "run") {
  std::string r;
  for (char ch : s) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if (std::isalnum(u) || ch == '.' || ch == '-')
      r += static_cast<char>(std::tolower(u));
    else if (!r.empty() && r.back() != '_')
      r += '_';
  }
  while (!r.empty() && r.back() == '_') r.pop_back();
  return r.empty() ? fallback : r;
}

/// Local time as YYYYmmdd-HHMMSS (default run ids).
inline std::string timestamp() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &tm);
  return buf;
}

}  // namespace tras::util
