#include "results/journal.hpp"

#include <cstdio>
#include <sstream>

#include "results/names.hpp"
#include "util/error.hpp"
#include "util/file.hpp"

namespace tras::results {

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

namespace {

/// An evaluation record has the fields a resume and a report read, each of its type: refused
/// here naming the line and the field, so no reader meets a JSON type error later.
void checkRecord(const nlohmann::json& v, const std::string& path, std::size_t line) {
  const std::string where = "line " + std::to_string(line);
  auto bad = [&](const char* field, const char* expected) {
    throw InputError(path, where + ": " + field,
                     std::string("expected ") + expected + " (a damaged or hand-edited journal)");
  };
  if (!v.contains("type") || !v["type"].is_string()) bad("type", "a string");
  if (v["type"].get_ref<const std::string&>() != "eval") return;
  // Present fields have their types (a resume also requires phase, iteration and x).
  if (v.contains("phase") && !v["phase"].is_string()) bad("phase", "a string");
  if (v.contains("iteration") && !v["iteration"].is_number_unsigned())
    bad("iteration", "a non-negative integer");
  if (v.contains("x")) {
    if (!v["x"].is_array()) bad("x", "an array of numbers");
    for (const auto& xi : v["x"])
      if (!xi.is_number()) bad("x", "an array of numbers");
  }
  // null: a non-finite cost (JSON has no Inf).
  if (!v.contains("cost") || !(v["cost"].is_number() || v["cost"].is_null()))
    bad("cost", "a number");
  if (v.contains("status") && !v["status"].is_string()) bad("status", "a string");
}

}  // namespace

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
      checkRecord(v, path, line);
      j.offsets.push_back(pos);
      j.evals.push_back(std::move(v));
    }
    pos = nl + 1;
    j.end = pos;
  }
  if (!have_header) throw InputError(path, "line 1", "expected the journal header");
  return j;
}

nlohmann::json headerJson(const JournalHeader& h) {
  return {{"type", "header"}, {"format", kJournalFormat}, {"campaign", h.campaign},
          {"file", h.file},   {"hash", h.hash},           {"tuner", h.tuner},
          {"seed", h.seed},   {"budget", h.budget},       {"mode", h.mode}};
}

JournalHeader parseHeader(const nlohmann::json& j, const std::string& path) {
  JournalHeader h;
  try {
    h.campaign = j.at("campaign").get<std::string>();
    h.file = j.at("file").get<std::string>();
    h.hash = j.at("hash").get<std::string>();
    h.tuner = j.at("tuner").get<std::string>();
    h.mode = j.at("mode").get<std::string>();
    h.seed = j.at("seed").get<std::uint64_t>();
    h.budget = j.at("budget").get<std::size_t>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, "line 1",
                     std::string("expected the journal header's fields (") + e.what() + ")");
  }
  return h;
}

JournalSummary summarizeJournal(const std::string& path) {
  const JournalContents c = readJournal(path);
  JournalSummary s;
  s.header = parseHeader(c.header, path);
  for (const auto& e : c.evals)
    if (e.value("type", "") == "eval") {
      ++s.evaluations;
      if (e.value("status", "ok") != "ok") ++s.failed;
    }
  return s;
}

JournalWriter::JournalWriter(const std::string& path, bool truncate)
    : path_(path), out_(path, std::ios::binary | (truncate ? std::ios::trunc : std::ios::app)) {
  if (!out_) throw InputError(path, "", "cannot write the journal");
}

void JournalWriter::write(const nlohmann::json& line) {
  out_ << line.dump() << '\n';
  if (!out_) throw WriteError(path_, "appending to the journal failed");
}

void JournalWriter::flush() {
  out_.flush();
  if (!out_) throw WriteError(path_, "appending to the journal failed (disk full?)");
}

}  // namespace tras::results
