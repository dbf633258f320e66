#include "tuners/pagmo_multi.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "tuners/detail.hpp"
#include "tuners/pagmo_replay.hpp"

namespace tras::tuners {

std::vector<std::string> PagmoMultiTuner::algorithms() {
  return detail::pagmoMultiAlgorithms();
}

bool PagmoMultiTuner::isAlgorithm(const std::string& name) {
  const auto& a = detail::pagmoMultiAlgorithms();
  return std::find(a.begin(), a.end(), detail::pagmoStripped(name)) != a.end();
}

PagmoMultiTuner::PagmoMultiTuner(const std::string& algorithm, const Box& box,
                                 std::size_t objectives, const Settings& settings)
    : algorithm_(detail::pagmoStripped(algorithm)),
      box_(box),
      nobj_(objectives),
      budget_(settings.budget) {
  if (!isAlgorithm(algorithm))
    throw std::invalid_argument("unknown multi-objective tuner '" + algorithm +
                                "'; valid: " + detail::join(algorithms()));
  if (objectives < 2 || objectives > 3)
    throw std::invalid_argument(algorithm_ + ": needs 2 or 3 objectives, got " +
                                std::to_string(objectives));
  if (budget_ == 0) throw std::invalid_argument("tuner: budget (max evaluations) must be > 0");
  replay_ = std::make_unique<detail::PagmoReplay>(algorithm_, box, objectives, settings);
  next_ = replay_->next(xs_, fs_);
}

PagmoMultiTuner::~PagmoMultiTuner() = default;

bool PagmoMultiTuner::done() const {
  return pending_.empty() && (next_.empty() || points_.size() >= budget_);
}

std::vector<Point> PagmoMultiTuner::ask() {
  if (!pending_.empty() || done()) return pending_;
  const std::size_t n = std::min(next_.size(), budget_ - points_.size());
  pending_.assign(next_.begin(), next_.begin() + static_cast<std::ptrdiff_t>(n));
  for (auto& x : pending_)
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!std::isfinite(x[i])) x[i] = box_.lower()[i] + 0.5 * box_.range(i);
      x[i] = std::clamp(x[i], box_.lower()[i], box_.upper()[i]);
    }
  return pending_;
}

void PagmoMultiTuner::tell(const std::vector<Objectives>& f,
                           const std::vector<double>& violations) {
  if (pending_.empty()) throw std::logic_error(algorithm_ + ": tell() without a pending ask()");
  if (f.size() != pending_.size() || (!violations.empty() && violations.size() != f.size()))
    throw std::invalid_argument(algorithm_ + ": tell() got " + std::to_string(f.size()) +
                                " objective vectors and " + std::to_string(violations.size()) +
                                " violations for a batch of " + std::to_string(pending_.size()));
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < f.size(); ++k) {
    if (f[k].size() != nobj_)
      throw std::invalid_argument(algorithm_ + ": tell() got " + std::to_string(f[k].size()) +
                                  " objectives for point " + std::to_string(k) + ", expected " +
                                  std::to_string(nobj_));
    const double v = violations.empty()          ? 0.0
                     : std::isnan(violations[k]) ? inf
                     : violations[k] > 0         ? violations[k]
                                                 : 0.0;
    Objectives clean = f[k];
    bool failed = false;
    for (double& c : clean)
      if (!std::isfinite(c)) c = inf, failed = true;
    Objectives fit(nobj_);
    for (std::size_t j = 0; j < nobj_; ++j)
      fit[j] = detail::pagmoFitness(failed ? inf : clean[j], v, replay_->penalty());
    xs_.push_back(next_[k]);
    fs_.push_back(std::move(fit));
    points_.push_back(pending_[k]);
    values_.push_back(std::move(clean));
    violations_.push_back(v);
  }
  pending_.clear();
  ++iteration_;
  next_ = replay_->next(xs_, fs_);
}

std::vector<std::size_t> PagmoMultiTuner::front() const {
  std::vector<Objectives> feasible;
  std::vector<std::size_t> map;
  for (std::size_t i = 0; i < points_.size(); ++i)
    if (violations_[i] == 0) feasible.push_back(values_[i]), map.push_back(i);
  std::vector<std::size_t> out;
  for (std::size_t j : nonDominated(feasible)) out.push_back(map[j]);
  if (!out.empty() || points_.empty()) return out;
  std::size_t best = 0;
  for (std::size_t i = 1; i < points_.size(); ++i)
    if (violations_[i] < violations_[best]) best = i;
  return {best};
}

}  // namespace tras::tuners
