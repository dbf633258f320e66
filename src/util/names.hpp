#pragma once
// Names for files and run directories: the one slug rule (run ids, evaluation folders, figure
// names). util::timestamp() (default run ids) lives in util/time.hpp, included here.
#include <cctype>
#include <string>

#include "util/time.hpp"

namespace tras::util {

/// "CCPIDC (PSO)" -> "ccpidc_pso": lower-case letters, digits, '.' and '-'; runs of anything
/// else become one '_'; no leading '.' or '_' and no trailing '_' (never "." or ".." or a hidden
/// name). A string that leaves nothing gives `fallback`. slug(slug(s)) == slug(s).
inline std::string slug(const std::string& s, const std::string& fallback = "run") {
  std::string r;
  for (char ch : s) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if (std::isalnum(u) || ((ch == '.' || ch == '-') && !(r.empty() && ch == '.')))
      r += static_cast<char>(std::tolower(u));
    else if (!r.empty() && r.back() != '_')
      r += '_';
  }
  while (!r.empty() && r.back() == '_') r.pop_back();
  return r.empty() ? fallback : r;
}

}  // namespace tras::util
