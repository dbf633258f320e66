#pragma once
// printf into a std::string.
#include <cstdarg>
#include <cstdio>
#include <string>

namespace tras::util {

/// std::snprintf into a std::string of any length (an encoding error gives "").
inline std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
inline std::string format(const char* fmt, ...) {
  char buf[256];
  va_list a, b;
  va_start(a, fmt);
  va_copy(b, a);
  const int n = std::vsnprintf(buf, sizeof buf, fmt, a);
  va_end(a);
  std::string s;
  if (n >= 0 && static_cast<std::size_t>(n) < sizeof buf) {
    s.assign(buf, static_cast<std::size_t>(n));
  } else if (n >= 0) {
    s.resize(static_cast<std::size_t>(n));
    std::vsnprintf(s.data(), s.size() + 1, fmt, b);
  }
  va_end(b);
  return s;
}

/// `v` with up to 10 significant digits ("%.10g", as an ostream of precision 10 prints it): the
/// numbers quoted in messages.
inline std::string messageNumber(double v) {
  return format("%.10g", v);
}

}  // namespace tras::util
