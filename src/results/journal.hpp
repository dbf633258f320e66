#pragma once
// The campaign journal (journal.jsonl): JSON Lines, append-only while a run goes on. Line 1 is
// the header ({"type": "header", "format": "tras-journal/1", "campaign", "file" (the campaign
// copy in the run directory), "hash" (FNV-1a 64 of the campaign file and every file it reads,
// 16 hex digits), "tuner", "seed", "budget", "mode"}); then one {"type": "eval", ...} object per
// evaluation (engine/campaign.hpp). The writer flushes after every batch, so a kill leaves at
// worst one torn last line, which the reader ignores. The one reader and writer of the journal.
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace tras::results {

/// FNV-1a 64-bit hash of bytes, and its 16-digit lower-case hex form.
std::uint64_t fnv1a64(std::string_view bytes);
std::string hex64(std::uint64_t h);

/// A journal's complete lines: the header and the evaluations, each with the byte offset where
/// its line starts (to cut a resumed journal back to a batch boundary).
struct JournalContents {
  nlohmann::json header;
  std::vector<nlohmann::json> evals;
  std::vector<std::uintmax_t> offsets;  ///< start of each eval line
  std::uintmax_t end = 0;               ///< end of the last complete line
};

/// Reads a journal; a torn (unterminated or unparsable) last line is ignored, any other defect
/// (no header, an unparsable line in the middle) is an InputError naming the file and line.
JournalContents readJournal(const std::string& path);

/// The header's fields.
struct JournalHeader {
  std::string campaign, file, hash, tuner, mode;
  std::uint64_t seed = 0;
  std::size_t budget = 0;
};
nlohmann::json headerJson(const JournalHeader& h);
/// The header of parsed contents; an InputError naming `path` if a field is missing.
JournalHeader parseHeader(const nlohmann::json& header, const std::string& path);

/// What a report shows of a journal: the header, evaluations and failed evaluations.
struct JournalSummary {
  JournalHeader header;
  std::size_t evaluations = 0, failed = 0;
};
JournalSummary summarizeJournal(const std::string& path);

class JournalWriter {
 public:
  /// Opens for appending; truncate = true starts an empty file.
  JournalWriter(const std::string& path, bool truncate);
  void write(const nlohmann::json& line);  ///< one compact line
  void flush();                            ///< after every batch

 private:
  std::string path_;
  std::ofstream out_;
};

}  // namespace tras::results
