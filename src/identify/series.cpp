#include "identify/series.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "config/csv.hpp"
#include "util/error.hpp"
#include "util/format.hpp"

namespace tras::identify {
namespace {

std::string where(int sig, std::size_t k, const Series& s) {
  std::string w = std::string("signal '") + signalName(sig) + "', sample " + std::to_string(k);
  if (k < s.t.size()) w += " (t = " + util::messageNumber(s.t[k]) + " s)";
  return w;
}

double maxAbs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

void resampleOnto(Series& s, double Ts) {
  const std::size_t n =
      static_cast<std::size_t>(std::floor((s.t.back() - s.t.front()) / Ts + 1e-9)) + 1;
  std::vector<double> t(n);
  for (std::size_t k = 0; k < n; ++k) t[k] = s.t.front() + static_cast<double>(k) * Ts;
  for (auto& sig : s.s) {
    if (sig.empty()) continue;
    std::vector<double> v(n);
    std::size_t j = 0;
    for (std::size_t k = 0; k < n; ++k) {
      while (j + 2 < s.t.size() && s.t[j + 1] <= t[k]) ++j;
      const double a = (t[k] - s.t[j]) / (s.t[j + 1] - s.t[j]);
      v[k] = sig[j] + std::clamp(a, 0.0, 1.0) * (sig[j + 1] - sig[j]);
    }
    sig = std::move(v);
  }
  s.t = std::move(t);
}

}  // namespace

const char* signalName(int s) {
  static const char* names[] = {"u_h", "u_v", "alpha_h", "alpha_v", "w_h", "w_v"};
  return s >= 0 && s < kSignals ? names[s] : "?";
}

Mapping defaultCsvMapping() {
  Mapping m;
  m.time = csvColumn("t");
  const char* cols[] = {"u_h", "u_v", "alpha_h", "alpha_v", "w_h_rpm", "w_v_rpm"};
  for (int i = 0; i < kSignals; ++i) {
    m.signals[i] = csvColumn(cols[i]);
    m.signals[i]->required = false;
  }
  return m;
}

Series Series::slice(std::size_t begin, std::size_t end) const {
  Series r;
  r.file = file;
  r.Ts = Ts;
  r.cuts = cuts;
  end = std::min(end, t.size());
  r.t.assign(t.begin() + begin, t.begin() + end);
  for (int i = 0; i < kSignals; ++i)
    if (!s[i].empty()) r.s[i].assign(s[i].begin() + begin, s[i].begin() + end);
  return r;
}

void checkSeries(Series& s, const ReadOptions& o, std::vector<std::string>& warnings) {
  const std::string& f = s.file;
  if (s.t.size() < 3)
    throw InputError(f, "time", "expected at least 3 samples, got " + std::to_string(s.t.size()));
  for (int i = 0; i < kSignals; ++i)
    if (!s.s[i].empty() && s.s[i].size() != s.t.size())
      throw InputError(f, std::string("signal '") + signalName(i) + "'",
                       "length mismatch: " + std::to_string(s.s[i].size()) +
                           " samples, but the time has " + std::to_string(s.t.size()));
  for (std::size_t k = 0; k < s.t.size(); ++k)
    if (!std::isfinite(s.t[k]))
      throw InputError(f, "time, sample " + std::to_string(k),
                       "expected a finite time, got " + util::messageNumber(s.t[k]));
  for (int i = 0; i < kSignals; ++i)
    for (std::size_t k = 0; k < s.s[i].size(); ++k)
      if (!std::isfinite(s.s[i][k]))
        throw InputError(f, where(i, k, s),
                         "expected a finite value, got " + util::messageNumber(s.s[i][k]));
  for (std::size_t k = 1; k < s.t.size(); ++k)
    if (!(s.t[k] > s.t[k - 1]))
      throw InputError(f, "time, sample " + std::to_string(k),
                       "expected strictly increasing time, got " + util::messageNumber(s.t[k - 1]) +
                           " then " + util::messageNumber(s.t[k]) + " s");
  std::vector<double> dt(s.t.size() - 1);
  for (std::size_t k = 1; k < s.t.size(); ++k) dt[k - 1] = s.t[k] - s.t[k - 1];
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double med = sorted[sorted.size() / 2];
  bool uniform = true;
  std::size_t bad = 0;
  for (std::size_t k = 0; k < dt.size() && uniform; ++k)
    if (std::abs(dt[k] - med) > 1e-3 * med + 1e-9) uniform = false, bad = k + 1;
  if (o.resample) {
    const double Ts = o.Ts > 0 ? o.Ts : med;
    if (!uniform || std::abs(Ts - med) > 1e-9) {
      warnings.push_back(f + ": resampled onto a uniform grid, Ts = " + util::messageNumber(Ts) +
                         " s (linear interpolation)");
      resampleOnto(s, Ts);
    }
    s.Ts = Ts;
  } else {
    if (!uniform)
      throw InputError(f, "time, sample " + std::to_string(bad),
                       "expected uniform sampling (median step " + util::messageNumber(med) +
                           " s), got a step of " + util::messageNumber(dt[bad - 1]) +
                           " s; set 'resample: true' to interpolate");
    s.Ts = std::round(med * 1e9) / 1e9;  // e.g. 0.0099999999999998 from printed times -> 0.01
  }
  // Units: angles in rad, controls normalised to [-1, 1], rotor speeds in rpm.
  const double lim[] = {1.05, 1.05, 6.6, std::numbers::pi / 2 + 0.2};
  const char* hint[] = {
      "volts or percent? expected a normalised control in [-1, 1] (+-1 = +-24 V); use 'scale'",
      "volts or percent? expected a normalised control in [-1, 1] (+-1 = +-24 V); use 'scale'",
      "degrees? expected rad (azimuth stops at +-6 rad); use 'scale: 0.017453292519943295'",
      "degrees? expected rad (pitch within +-pi/2); use 'scale: 0.017453292519943295'"};
  for (int i = 0; i < 4; ++i)
    for (std::size_t k = 0; k < s.s[i].size(); ++k)
      if (std::abs(s.s[i][k]) > lim[i])
        throw InputError(f, where(i, k, s),
                         "value " + util::messageNumber(s.s[i][k]) + " out of range: " + hint[i]);
  for (int i : {kWh, kWv}) {
    if (s.s[i].empty()) continue;
    const double m = maxAbs(s.s[i]);
    if (m > 20000) {
      std::size_t k = 0;
      while (std::abs(s.s[i][k]) <= 20000) ++k;
      throw InputError(f, where(i, k, s),
                       "value " + util::messageNumber(s.s[i][k]) +
                           " rpm is beyond any TRAS rotor (|w| < 10000 rpm); wrong unit?");
    }
    const int u = i == kWh ? kUh : kUv;
    if (m > 0 && m < 1000 && !s.s[u].empty() && maxAbs(s.s[u]) > 0.2)
      warnings.push_back(
          f + ": signal '" + signalName(i) + "' reaches only " + util::messageNumber(m) +
          " with |" + signalName(u) + "| up to " + util::messageNumber(maxAbs(s.s[u])) +
          ": looks like rad/s, expected rpm (rad/s -> rpm: scale 9.549296585513721)");
  }
}

Series readSeries(const std::string& file, const Mapping& m, const ReadOptions& o,
                  std::vector<std::string>& warnings) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file, "", "file not found");
  std::string ext = std::filesystem::path(file).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  Series s;
  if (ext == ".mat") {
    s = readMatRaw(file, m);
  } else {
    const config::CsvTable csv = config::readCsv(file);
    s.file = file;
    if (!m.time) throw InputError(file, "mapping.t", "expected the time column");
    s.t = csv.column(m.time->column);
    for (double& v : s.t) v *= m.time->scale;
    for (int i = 0; i < kSignals; ++i) {
      if (!m.signals[i]) continue;
      if (!csv.columns.count(m.signals[i]->column) && !m.signals[i]->required) continue;
      s.s[i] = csv.column(m.signals[i]->column);
      for (double& v : s.s[i]) v *= m.signals[i]->scale;
    }
  }
  checkSeries(s, o, warnings);
  return s;
}

}  // namespace tras::identify
