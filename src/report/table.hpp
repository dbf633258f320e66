#pragma once
// Tolerant reading of the CSV files a run writes (header row, text or numeric cells): the
// report shows what is there and notes what is not, so nothing here throws on bad content.
#include <optional>
#include <string>
#include <vector>

namespace tras::report {

struct Table {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  ///< each padded to header.size()
  /// Index of the named column, -1 if absent.
  int col(const std::string& name) const;
  bool has(const std::string& name) const { return col(name) >= 0; }
  /// The column as numbers (NaN where a cell is not a number); empty if absent.
  std::vector<double> numbers(const std::string& name) const;
  std::vector<std::string> strings(const std::string& name) const;
};

/// Reads a comma-separated file with a header row; nullopt (and `error` set) if it is missing,
/// unreadable or has no header.
std::optional<Table> readTable(const std::string& file, std::string* error = nullptr);

/// The number in `s` (leading/trailing blanks allowed; nan, inf accepted), NaN otherwise.
double parseNumber(const std::string& s);

}  // namespace tras::report
