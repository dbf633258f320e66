#include "tuners/tuner.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <set>
#include <stdexcept>

#include "tuners/detail.hpp"
#include "tuners/hybrid.hpp"
#include "tuners/nlopt_tuner.hpp"
#include "tuners/pagmo_multi.hpp"
#include "tuners/pagmo_tuner.hpp"
#include "tuners/pso.hpp"
#include "tuners/sampling.hpp"

namespace tras::tuners {

namespace detail {

namespace {
std::uint64_t splitmix(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
std::uint64_t rotl(std::uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}
}  // namespace

Rng::Rng(std::uint64_t seed) {
  for (auto& s : s_) s = splitmix(seed);
}

std::uint64_t Rng::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

double Rng::uniform(double lo, double hi) {
  const double v = lo + (hi - lo) * uniform();
  return v < hi ? v : lo;  // rounding could give hi
}

std::size_t Rng::below(std::size_t n) {
  const auto k = static_cast<std::size_t>(uniform() * static_cast<double>(n));
  return std::min(k, n - 1);
}

OptionReader::OptionReader(std::string tuner, const std::map<std::string, double>& options)
    : tuner_(std::move(tuner)), options_(options) {
  for (const auto& [k, v] : options_)
    if (!std::isfinite(v)) fail(k, "must be finite, got " + fmt(v));
}

double OptionReader::get(const std::string& key, double fallback) {
  valid_.push_back(key);
  const auto it = options_.find(key);
  return it == options_.end() ? fallback : it->second;
}

double OptionReader::get(const std::string& key, double fallback, double lo, double hi) {
  const double v = get(key, fallback);
  if (!(v >= lo && v <= hi))
    fail(key, "must lie in [" + fmt(lo) + ", " + fmt(hi) + "], got " + fmt(v));
  return v;
}

std::size_t OptionReader::count(const std::string& key, std::size_t fallback, std::size_t lo,
                                std::size_t hi) {
  const double v = get(key, static_cast<double>(fallback));
  if (!(v >= static_cast<double>(lo) && v <= static_cast<double>(hi)) || v != std::floor(v))
    fail(key, "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                  "], got " + fmt(v));
  return static_cast<std::size_t>(v);
}

bool OptionReader::flag(const std::string& key, bool fallback) {
  const double v = get(key, fallback ? 1.0 : 0.0);
  if (v != 0.0 && v != 1.0) fail(key, "must be 0 or 1, got " + fmt(v));
  return v == 1.0;
}

std::map<std::string, double> OptionReader::prefixed(const std::string& prefix,
                                                     const std::string& label) {
  valid_.push_back(label);
  std::map<std::string, double> out;
  for (const auto& [k, v] : options_)
    if (k.size() > prefix.size() && k.compare(0, prefix.size(), prefix) == 0) {
      out[k.substr(prefix.size())] = v;
    }
  prefixes_.push_back(prefix);
  return out;
}

void OptionReader::finish() const {
  for (const auto& [k, v] : options_) {
    if (std::find(valid_.begin(), valid_.end(), k) != valid_.end()) continue;
    bool under_prefix = false;
    for (const auto& p : prefixes_) under_prefix |= k.size() > p.size() && k.rfind(p, 0) == 0;
    if (!under_prefix) {
      std::vector<std::string> shown;
      for (const auto& s : valid_)
        if (std::find(shown.begin(), shown.end(), s) == shown.end()) shown.push_back(s);
      throw std::invalid_argument(tuner_ + ": unknown option '" + k +
                                  "'; valid options: " + join(shown));
    }
  }
}

void OptionReader::fail(const std::string& key, const std::string& what) const {
  throw std::invalid_argument(tuner_ + ": option '" + key + "' " + what);
}

std::string lower(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string join(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? sep : "") + v[i];
  return out;
}

std::string fmt(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace detail

using detail::fmt;

// ---- Box -------------------------------------------------------------------------------------

Box::Box(std::vector<double> lower, std::vector<double> upper, std::vector<std::string> names)
    : lower_(std::move(lower)), upper_(std::move(upper)), names_(std::move(names)) {
  if (lower_.empty()) throw std::invalid_argument("Box: no parameters (lower bounds empty)");
  if (upper_.size() != lower_.size())
    throw std::invalid_argument("Box: " + std::to_string(lower_.size()) + " lower bounds but " +
                                std::to_string(upper_.size()) + " upper bounds");
  if (names_.empty()) {
    for (std::size_t i = 0; i < lower_.size(); ++i) names_.push_back('x' + std::to_string(i));
  } else if (names_.size() != lower_.size()) {
    throw std::invalid_argument("Box: " + std::to_string(lower_.size()) + " bounds but " +
                                std::to_string(names_.size()) + " names");
  }
  std::set<std::string> seen;
  for (std::size_t i = 0; i < lower_.size(); ++i) {
    const std::string who =
        "Box: parameter '" + names_[i] + "' (index " + std::to_string(i) + "): ";
    if (names_[i].empty()) throw std::invalid_argument(who + "empty name");
    if (!seen.insert(names_[i]).second) throw std::invalid_argument(who + "duplicate name");
    if (!std::isfinite(lower_[i]) || !std::isfinite(upper_[i]))
      throw std::invalid_argument(who + "bounds must be finite, got [" + fmt(lower_[i]) + ", " +
                                  fmt(upper_[i]) + "]");
    if (!(lower_[i] < upper_[i]))
      throw std::invalid_argument(who + "lower bound " + fmt(lower_[i]) +
                                  " must be below upper bound " + fmt(upper_[i]));
    if (!std::isfinite(upper_[i] - lower_[i])) throw std::invalid_argument(who + "range overflows");
  }
}

Point Box::centre() const {
  Point c(dim());
  for (std::size_t i = 0; i < dim(); ++i) c[i] = lower_[i] + 0.5 * range(i);
  return c;
}

std::size_t Box::index(const std::string& name) const {
  return static_cast<std::size_t>(std::find(names_.begin(), names_.end(), name) - names_.begin());
}

// ---- Tuner -----------------------------------------------------------------------------------

Tuner::Tuner(const Box& box, std::size_t budget) : box_(box), budget_(budget) {
  if (budget_ == 0) throw std::invalid_argument("tuner: budget (max evaluations) must be > 0");
}

bool Tuner::done() const {
  if (!pending_.empty()) return false;
  return exhausted_ || evaluations_ >= budget_ || finished();
}

std::vector<Point> Tuner::ask() {
  if (!pending_.empty()) return pending_;
  if (done()) return {};
  std::vector<Point> batch = propose(budget_ - evaluations_);
  if (batch.empty()) {
    exhausted_ = true;
    return {};
  }
  if (batch.size() > budget_ - evaluations_) batch.resize(budget_ - evaluations_);  // defensive
  // Defensive: every point handed out is finite and inside the box.
  for (auto& x : batch) {
    x.resize(box_.dim(), 0.0);
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!std::isfinite(x[i])) x[i] = box_.lower()[i] + 0.5 * box_.range(i);
      x[i] = std::clamp(x[i], box_.lower()[i], box_.upper()[i]);
    }
  }
  pending_ = std::move(batch);
  return pending_;
}

void Tuner::tell(const std::vector<double>& costs) {
  tell(costs, {});
}

void Tuner::tell(const std::vector<double>& costs, const std::vector<double>& violations) {
  if (pending_.empty()) throw std::logic_error(name() + ": tell() without a pending ask()");
  if (costs.size() != pending_.size())
    throw std::invalid_argument(name() + ": tell() got " + std::to_string(costs.size()) +
                                " costs for a batch of " + std::to_string(pending_.size()));
  if (!violations.empty() && violations.size() != pending_.size())
    throw std::invalid_argument(name() + ": tell() got " + std::to_string(violations.size()) +
                                " violations for a batch of " + std::to_string(pending_.size()));
  std::vector<double> clean(costs), viol(pending_.size(), 0.0);
  for (std::size_t k = 0; k < violations.size(); ++k)
    viol[k] = std::isnan(violations[k]) ? std::numeric_limits<double>::infinity()
              : violations[k] > 0       ? violations[k]
                                        : 0.0;
  for (std::size_t k = 0; k < clean.size(); ++k) {
    if (!std::isfinite(clean[k])) clean[k] = std::numeric_limits<double>::infinity();
    if (!std::isfinite(clean[k])) continue;  // a failed evaluation never becomes the best
    if (!best_.found() || better(clean[k], viol[k], best_.cost, best_.violation))
      best_ = {pending_[k], clean[k], viol[k]};
  }
  std::vector<Point> batch = std::move(pending_);
  pending_.clear();
  evaluations_ += batch.size();
  ++iteration_;
  observe(batch, clean, viol);
}

// ---- factory ---------------------------------------------------------------------------------

std::vector<std::string> tunerNames() {
  std::vector<std::string> names = {"pso", "hybrid", "hybrid:<local>", "random", "lhs"};
  for (const auto& a : NloptTuner::algorithms()) names.push_back(a);
  for (const auto& a : PagmoTuner::algorithms()) names.push_back(a);
  return names;
}

std::unique_ptr<Tuner> makeTuner(const std::string& name, const Box& box,
                                 const Settings& settings) {
  const std::string n = detail::lower(name);
  if (n == "pso") return std::make_unique<PsoTuner>(box, settings);
  if (n == "random") return std::make_unique<RandomTuner>(box, settings);
  if (n == "lhs") return std::make_unique<LhsTuner>(box, settings);
  if (n == "hybrid") return std::make_unique<HybridTuner>(box, settings);
  if (n.rfind("hybrid:", 0) == 0)
    return std::make_unique<HybridTuner>(box, settings, name.substr(7));
  if (PagmoTuner::isAlgorithm(n)) return std::make_unique<PagmoTuner>(name, box, settings);
  if (PagmoMultiTuner::isAlgorithm(n))
    throw std::invalid_argument("tuner '" + name +
                                "' is multi-objective: give the campaign `objectives:` (2-3 "
                                "metrics); single-objective tuners: " +
                                detail::join(tunerNames()));
  if (n.rfind("pagmo:", 0) == 0)
    return std::make_unique<PagmoTuner>(name, box, settings);  // throws: unknown pagmo algorithm
  if (NloptTuner::isAlgorithm(n)) return std::make_unique<NloptTuner>(name, box, settings);
  if (n.rfind("nlopt:", 0) == 0 || n.rfind("nlopt_", 0) == 0 || n.rfind("gn_", 0) == 0 ||
      n.rfind("ln_", 0) == 0 || n.rfind("g_", 0) == 0 || n.rfind("gd_", 0) == 0 ||
      n.rfind("ld_", 0) == 0)
    return std::make_unique<NloptTuner>(name, box, settings);  // throws: unknown NLopt algorithm
  throw std::invalid_argument("unknown tuner '" + name +
                              "'; valid tuners: " + detail::join(tunerNames()));
}

}  // namespace tras::tuners
