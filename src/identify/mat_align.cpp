// Per-signal time vectors: signals of different Simulink structures (each with its own .time)
// are aligned on the common time range by exact sample matching.
#include <algorithm>
#include <cmath>

#include "identify/series.hpp"
#include "util/error.hpp"
#include "util/format.hpp"

namespace tras::identify {
namespace {

double medianStep(const std::vector<double>& t) {
  std::vector<double> d(t.size() - 1);
  for (std::size_t k = 1; k < t.size(); ++k) d[k - 1] = t[k] - t[k - 1];
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

// Finite, strictly increasing, at least 2 samples: what matching needs.
void checkTime(const std::string& file, const TimeGroup& g) {
  if (g.t.size() < 2)
    throw InputError(file, "time '" + g.source + "'",
                     "expected at least 3 samples, got " + std::to_string(g.t.size()));
  for (std::size_t k = 0; k < g.t.size(); ++k)
    if (!std::isfinite(g.t[k]) || (k > 0 && !(g.t[k] > g.t[k - 1])))
      throw InputError(
          file, "time '" + g.source + "', sample " + std::to_string(k),
          "expected finite, strictly increasing time, got " + util::messageNumber(g.t[k]) + " s" +
              (k > 0 ? " after " + util::messageNumber(g.t[k - 1]) + " s" : std::string()));
}

}  // namespace

void alignTimeGroups(Series& s, const std::vector<TimeGroup>& groups) {
  const std::string& f = s.file;
  for (const auto& g : groups)
    for (int i : g.signals)
      if (s.s[i].size() != g.t.size())
        throw InputError(f, std::string("signal '") + signalName(i) + "'",
                         "length mismatch: " + std::to_string(s.s[i].size()) +
                             " samples, but its time '" + g.source + "' has " +
                             std::to_string(g.t.size()));
  s.cuts.clear();
  if (groups.empty()) return;
  if (groups.size() == 1) {
    s.t = groups[0].t;
    return;
  }
  for (const auto& g : groups) checkTime(f, g);
  const TimeGroup& ref = groups[0];
  const double Ts = medianStep(ref.t), tol = 1e-9 * Ts;
  double from = -1e300, to = 1e300;
  for (const auto& g : groups) from = std::max(from, g.t.front()), to = std::min(to, g.t.back());
  auto range = [](const TimeGroup& g) {
    return "'" + g.source + "' covers [" + util::messageNumber(g.t.front()) + ", " +
           util::messageNumber(g.t.back()) + "] s";
  };
  if (from > to + tol) {
    std::string r;
    for (const auto& g : groups) r += (r.empty() ? "" : ", ") + range(g);
    throw InputError(f, "time", "the time vectors do not overlap: " + r);
  }
  std::size_t starter = 0;  // the group that starts last (defines the common start)
  for (std::size_t j = 0; j < groups.size(); ++j)
    if (groups[j].t.front() == from) starter = j;
  auto differ = [&](const TimeGroup& g, const TimeGroup& other, double at, double got) {
    const double Tg = medianStep(g.t), To = medianStep(other.t);
    const std::string why = std::abs(Tg - To) > tol
                                ? "a different sample time (" + util::messageNumber(Tg) + " s vs " +
                                      util::messageNumber(To) + " s)"
                                : "an offset that is not a whole number of samples";
    throw InputError(f, "time '" + g.source + "' vs '" + other.source + "'",
                     "the samples do not match (where '" + other.source +
                         "' has t = " + util::messageNumber(at) + " s, '" + g.source + "' has " +
                         util::messageNumber(got) +
                         " s; tolerance 1e-9 Ts = " + util::messageNumber(tol) + " s): " + why +
                         "; resample the log onto one grid before identifying");
  };
  std::vector<std::size_t> i0(groups.size()), n(groups.size());
  for (std::size_t j = 0; j < groups.size(); ++j) {
    const auto& t = groups[j].t;
    i0[j] = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), from - tol) - t.begin());
    const auto last = std::upper_bound(t.begin(), t.end(), to + tol) - t.begin();
    if (i0[j] >= t.size()) differ(groups[j], groups[starter], from, t.back());
    if (std::abs(t[i0[j]] - from) > tol) differ(groups[j], groups[starter], from, t[i0[j]]);
    n[j] = static_cast<std::size_t>(last) - i0[j];
  }
  const std::size_t len = *std::min_element(n.begin(), n.end());
  for (std::size_t j = 1; j < groups.size(); ++j) {
    for (std::size_t k = 0; k < len; ++k) {
      const double a = ref.t[i0[0] + k], b = groups[j].t[i0[j] + k];
      if (std::abs(a - b) > tol) differ(groups[j], ref, a, b);
    }
    if (n[j] != len || n[0] != len)
      differ(groups[j], ref, ref.t[i0[0] + std::min(len, n[0] - 1)],
             groups[j].t[i0[j] + std::min(len, n[j] - 1)]);
  }
  s.t.assign(ref.t.begin() + static_cast<std::ptrdiff_t>(i0[0]),
             ref.t.begin() + static_cast<std::ptrdiff_t>(i0[0] + len));
  for (std::size_t j = 0; j < groups.size(); ++j) {
    const auto& g = groups[j];
    const std::size_t cut_end = g.t.size() - i0[j] - len;
    if (i0[j] > 0 || cut_end > 0)
      s.cuts.push_back({g.source, i0[j], cut_end, g.t.front(), g.t.back()});
    for (int i : g.signals) {
      auto& v = s.s[i];
      v.erase(v.begin() + static_cast<std::ptrdiff_t>(i0[j] + len), v.end());
      v.erase(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(i0[j]));
    }
  }
}

}  // namespace tras::identify
