#include "engine/journal.hpp"

#include <cstdio>
#include <sstream>

#include "util/error.hpp"
#include "util/file.hpp"

namespace tras::engine {

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex64(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

JournalContents readJournal(const std::string& path) {
  const std::string text = util::readFile(path, "cannot read the journal");
  JournalContents j;
  std::size_t pos = 0, line = 0;
  bool have_header = false;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // torn last line
    ++line;
    nlohmann::json v = nlohmann::json::parse(text.begin() + static_cast<std::ptrdiff_t>(pos),
                                             text.begin() + static_cast<std::ptrdiff_t>(nl),
                                             nullptr, /*allow_exceptions=*/false);
    const bool last = nl + 1 >= text.size();
    if (v.is_discarded() || !v.is_object()) {
      if (last) break;
      throw InputError(path, "line " + std::to_string(line), "expected a JSON object");
    }
    if (!have_header) {
      if (v.value("type", "") != "header")
        throw InputError(path, "line 1", "expected the journal header");
      j.header = std::move(v);
      have_header = true;
    } else {
      j.offsets.push_back(pos);
      j.evals.push_back(std::move(v));
    }
    pos = nl + 1;
    j.end = pos;
  }
  if (!have_header) throw InputError(path, "line 1", "expected the journal header");
  return j;
}

JournalWriter::JournalWriter(const std::string& path, bool truncate)
    : path_(path), out_(path, std::ios::binary | (truncate ? std::ios::trunc : std::ios::app)) {
  if (!out_) throw InputError(path, "", "cannot write the journal");
}

void JournalWriter::write(const nlohmann::json& line) {
  out_ << line.dump() << '\n';
}

void JournalWriter::flush() {
  out_.flush();
  if (!out_) throw InputError(path_, "", "writing the journal failed");
}

}  // namespace tras::engine
