#pragma once
// Recorded time series for identification: reading CSV and MATLAB .mat files (v5, v7.3,
// Simulink "structure with time") through a signal mapping, and the data checks.
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace tras::identify {

/// The signals identification knows, in this order: inputs, then the four outputs.
enum Signal : int { kUh = 0, kUv, kAlphaH, kAlphaV, kWh, kWv, kSignals };
/// Signal names as used in configs and CSV output ("u_h", ..., "w_h", "w_v").
const char* signalName(int s);
/// Output index (0..3, model output order a_h, a_v, w_h, w_v) to signal.
inline constexpr std::array<int, 4> kOutputSignals = {kAlphaH, kAlphaV, kWh, kWv};

/// Where one signal comes from. CSV: `column`. MAT: variable `var`, optional struct signal
/// index `signal` (1-based, Simulink structure with time) and `column` index (1-based).
struct SignalSource {
  std::string column;    ///< CSV column name, or MAT column as text index ("" = 1)
  std::string var;       ///< MAT variable name
  int signal = 0;        ///< MAT: 0 = plain matrix/vector variable; k >= 1 = .signals(k).values
  int col = 1;           ///< MAT: column of the matrix (1-based)
  double scale = 1.0;    ///< multiplied into the values (e.g. deg -> rad conversion)
  bool required = true;  ///< false: a CSV column that may be absent (default mapping)
};

/// A CSV column source.
inline SignalSource csvColumn(const std::string& name) {
  SignalSource s;
  s.column = name;
  return s;
}

/// A mapping from signals (and the time) to their sources in a file. MAT: a structure signal
/// always comes with its own structure's .time; `time` is the time of plain variables (a vector,
/// or a structure whose .time is meant) and its scale converts every time vector.
struct Mapping {
  std::optional<SignalSource> time;  ///< MAT: absent = the .time of the first struct variable
  std::array<std::optional<SignalSource>, kSignals> signals;
};
/// The default CSV mapping: columns t, u_h, u_v, alpha_h, alpha_v, w_h_rpm, w_v_rpm (those
/// present).
Mapping defaultCsvMapping();

/// Samples cut from one time vector to align the signals on their common time range.
struct TimeCut {
  std::string source;              ///< e.g. "rt_angles.time"
  std::size_t start = 0, end = 0;  ///< samples cut at the start and at the end
  double first = 0, last = 0;      ///< the vector's own time range before the cut (s)
};

/// Uniformly sampled data; absent signals are empty vectors.
struct Series {
  std::string file;
  double Ts = 0;
  std::vector<double> t;
  std::array<std::vector<double>, kSignals> s;
  std::vector<TimeCut> cuts;  ///< MAT: what aligning the time vectors cut (empty: nothing)
  bool has(int sig) const { return !s[sig].empty(); }
  std::size_t size() const { return t.size(); }
  /// Samples [begin, end) as a new series.
  Series slice(std::size_t begin, std::size_t end) const;
};

/// Reading options: resample a non-uniform record onto Ts (0 = the median step) instead of
/// refusing it; `warnings` collects non-fatal findings.
struct ReadOptions {
  bool resample = false;
  double Ts = 0;
};

/// Reads a CSV or .mat file (by extension) through the mapping and runs checkSeries.
Series readSeries(const std::string& file, const Mapping& m, const ReadOptions& o,
                  std::vector<std::string>& warnings);
/// Raw columns (time + signals, unchecked) from a .mat file; used by readSeries.
Series readMatRaw(const std::string& file, const Mapping& m);

/// Signals that share one time vector (MAT: a structure's .time, or the mapped 't').
struct TimeGroup {
  std::string source;  ///< names the time vector in messages and cuts
  std::vector<double> t;
  std::vector<int> signals;  ///< indices into Series::s (already filled)
};
/// Aligns the groups on their common time range by exact sample matching (tolerance 1e-9 Ts,
/// Ts the first group's median step); sets s.t, cuts s.s and records s.cuts. Grids that differ
/// (another Ts, an offset that is not a whole number of samples) are refused, as are signals
/// whose length differs from their own time vector's.
void alignTimeGroups(Series& s, const std::vector<TimeGroup>& groups);

/// The data checks: strictly increasing time, uniform sampling (or resampling), finite values,
/// equal lengths, plausible units. Errors are InputErrors naming file, signal and sample.
void checkSeries(Series& s, const ReadOptions& o, std::vector<std::string>& warnings);

}  // namespace tras::identify
