#pragma once
// Internal: one pagmo2 algorithm driven batch by batch by replay (no pagmo headers here; the
// pagmo code is in pagmo_replay.cpp only).
//
// CAPTURE BY REPLAY. pagmo's evolve() pulls fitness values one point at a time. Each next()
// builds the population and the algorithm afresh (same seeds) and runs them on a problem whose
// fitness returns the values already told, in order (each replayed point checked bit for bit
// against the one handed out: std::logic_error on a mismatch), and then records the points it
// is asked for beyond them, returning a placeholder, until one batch is complete: the initial
// population, then one generation (`batch` points; 1 for MOEA/D, whose every offspring updates
// its neighbours before the next is bred). The algorithms listed breed a whole generation
// before they read any of its fitness values, so the placeholders never reach a point handed
// out; the check proves it on every replay. The asked batches are a pure function of
// (algorithm, box, settings, values told). pagmo's own parallelism is not used (no bfe, no
// islands); pagmo's generators are std::mt19937 with std:: distributions (reproducible on one
// standard library, not across them). Cost: O(G²) generations replayed for G generations.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "tuners/tuner.hpp"

namespace tras::tuners::detail {

/// Single-objective names ("cmaes", ...) or multi-objective ("nsga2", "moead").
const std::vector<std::string>& pagmoSingleAlgorithms();
const std::vector<std::string>& pagmoMultiAlgorithms();

class PagmoReplay {
 public:
  /// algorithm: a name above (lower case, no prefix); objectives: 1 for the single-objective
  /// ones, 2..3 for the multi-objective ones. Options as documented in pagmo_tuner.hpp;
  /// unknown or bad ones: std::invalid_argument.
  PagmoReplay(const std::string& algorithm, const Box& box, std::size_t objectives,
              const Settings& settings);
  ~PagmoReplay();

  /// The next batch after the points `xs` with fitness vectors `fs` (as pagmo minimises them);
  /// empty when the algorithm has finished.
  std::vector<Point> next(const std::vector<Point>& xs,
                          const std::vector<std::vector<double>>& fs) const;
  std::size_t population() const { return population_; }
  double penalty() const { return penalty_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t population_ = 0;
  double penalty_ = 1e30;
};

/// The fitness pagmo sees for (cost, violation): Deb's order in one number. Feasible finite
/// costs as they are; infeasible ones penalty·(1 + v/(1 + v)) (above every feasible cost below
/// penalty, ordered by the violation); a failed evaluation (non-finite cost or violation)
/// 2·penalty.
double pagmoFitness(double cost, double violation, double penalty);
/// `name` in lower case without a leading "pagmo:" (the tuner names are given either way).
std::string pagmoStripped(const std::string& name);

}  // namespace tras::tuners::detail
