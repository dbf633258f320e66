#pragma once
// Multi-objective batch tuners: pagmo2's NSGA-II ("nsga2", batches of one generation,
// `population` points, a multiple of 4, default 40) and MOEA/D ("moead", batches of one point:
// each offspring updates its neighbours before the next is bred; Tchebycheff decomposition,
// grid weights for 2 objectives, low-discrepancy ones for 3), "pagmo:" prefix optional.
// Same ask/tell, replay and determinism rules as tuner.hpp (pagmo_replay.hpp); 2 or 3
// objectives per point, all minimised.
//
// Constraints (Deb's order per objective): an infeasible point's every objective is
// penalty·(1 + v/(1 + v)), so every feasible point dominates it and the less violated of two
// infeasible ones dominates; a failed evaluation (a non-finite objective) is 2·penalty.
// The front (front()) is taken over every point told, not only pagmo's last population.
//
// Options: population, penalty (1e30); nsga2 cr (0.95) eta_c (10) m (0.01) eta_m (50);
// moead neighbours (min(20, population − 1)) CR (1) F (0.5) eta_m (20) realb (0.9) limit (2)
// preserve_diversity (1).
#include <memory>
#include <string>
#include <vector>

#include "tuners/pareto.hpp"
#include "tuners/tuner.hpp"

namespace tras::tuners {

namespace detail {
class PagmoReplay;
}

class PagmoMultiTuner {
 public:
  /// objectives: 2 or 3 (else std::invalid_argument, as for unknown names or bad options).
  PagmoMultiTuner(const std::string& algorithm, const Box& box, std::size_t objectives,
                  const Settings& settings);
  ~PagmoMultiTuner();
  PagmoMultiTuner(const PagmoMultiTuner&) = delete;
  PagmoMultiTuner& operator=(const PagmoMultiTuner&) = delete;

  static std::vector<std::string> algorithms();  ///< "nsga2", "moead"
  static bool isAlgorithm(const std::string& name);

  /// The next batch (inside the box), empty when done(); the pending one until tell().
  std::vector<Point> ask();
  /// One objective vector per point of the batch (non-finite entries: a failed evaluation),
  /// and optionally the violations (empty: all feasible).
  void tell(const std::vector<Objectives>& f, const std::vector<double>& violations = {});
  bool done() const;

  std::string name() const { return algorithm_; }
  std::size_t objectives() const { return nobj_; }
  std::size_t iteration() const { return iteration_; }
  std::size_t evaluations() const { return points_.size(); }
  std::size_t budget() const { return budget_; }
  const Box& box() const { return box_; }

  /// Every point told (as handed out), its objectives (non-finite → +inf) and violation.
  const std::vector<Point>& points() const { return points_; }
  const std::vector<Objectives>& values() const { return values_; }
  const std::vector<double>& violations() const { return violations_; }
  /// Indices into points() of the Pareto front: the non-dominated feasible points (sorted by
  /// objectives); none feasible: the least violated point alone; none told: empty.
  std::vector<std::size_t> front() const;

 private:
  std::string algorithm_;
  Box box_;
  std::size_t nobj_, budget_;
  std::unique_ptr<detail::PagmoReplay> replay_;
  std::vector<Point> xs_, next_, pending_;  // xs_, next_: as pagmo gave them
  std::vector<Objectives> fs_;
  std::vector<Point> points_;
  std::vector<Objectives> values_;
  std::vector<double> violations_;
  std::size_t iteration_ = 0;
};

}  // namespace tras::tuners
