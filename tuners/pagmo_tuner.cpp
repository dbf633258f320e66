#include "tuners/pagmo_tuner.hpp"

#include <algorithm>
#include <stdexcept>

#include "tuners/detail.hpp"
#include "tuners/pagmo_replay.hpp"

namespace tras::tuners {

std::vector<std::string> PagmoTuner::algorithms() {
  std::vector<std::string> v;
  for (const auto& a : detail::pagmoSingleAlgorithms()) v.push_back("pagmo:" + a);
  return v;
}

bool PagmoTuner::isAlgorithm(const std::string& name) {
  const std::string n = detail::lower(name);
  const auto& a = detail::pagmoSingleAlgorithms();
  return n.rfind("pagmo:", 0) == 0 && std::find(a.begin(), a.end(), n.substr(6)) != a.end();
}

PagmoTuner::PagmoTuner(const std::string& algorithm, const Box& box, const Settings& settings)
    : Tuner(box, settings.budget), algorithm_(detail::pagmoStripped(algorithm)) {
  const auto& a = detail::pagmoSingleAlgorithms();
  if (std::find(a.begin(), a.end(), algorithm_) == a.end())
    throw std::invalid_argument("unknown pagmo algorithm '" + algorithm +
                                "'; valid: " + detail::join(algorithms()));
  replay_ = std::make_unique<detail::PagmoReplay>(algorithm_, box, 1, settings);
  next_ = replay_->next(xs_, fs_);
  finished_ = next_.empty();
}

PagmoTuner::~PagmoTuner() = default;

std::vector<Point> PagmoTuner::propose(std::size_t limit) {
  if (finished_) return {};
  std::vector<Point> batch(
      next_.begin(), next_.begin() + static_cast<std::ptrdiff_t>(std::min(limit, next_.size())));
  return batch;
}

void PagmoTuner::observe(const std::vector<Point>& batch, const std::vector<double>& costs,
                         const std::vector<double>& violations) {
  for (std::size_t k = 0; k < batch.size(); ++k) {
    xs_.push_back(next_[k]);
    fs_.push_back({detail::pagmoFitness(costs[k], violations[k], replay_->penalty())});
  }
  next_ = replay_->next(xs_, fs_);  // now, so that finished() is known before the next ask
  finished_ = next_.empty();
}

}  // namespace tras::tuners
