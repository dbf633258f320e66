#pragma once
// pagmo2's single-objective population algorithms as batch tuners, by name "pagmo:<algorithm>"
// (case-insensitive; pagmo 2.18):
//   cmaes   CMA-ES (Hansen), bounds forced      xnes    exponential natural evolution strategy
//   de      differential evolution (Storn)      sade    self-adaptive DE (jDE / iDE)
//   de1220  pagmo's DE 1220 (adaptive variant)  pso_gen generational particle swarm
//   sga     simple genetic algorithm
// (pagmo's gwo, pso, bee_colony, sea, simulated_annealing read a generation's fitness values
// while breeding it; the replay's check refuses them, so they are not offered.)
// One batch = the initial population, then one generation (`population` points, default 20),
// asked and told by replay (pagmo_replay.hpp: the batches are a pure function of the name,
// box, settings and costs told; resume by replay as every tuner). The generation count is
// what the budget allows; an algorithm stopping on its own (ftol/xtol) finishes the tuner.
//
// Constraints: pagmo's algorithms are unconstrained; they minimise one number in Deb's order
// (detail::pagmoFitness: feasible cost, else penalty·(1 + v/(1 + v)), a failed evaluation
// 2·penalty); the best is ranked by Deb's rules as for every tuner.
//
// Options: population, penalty (1e30), and per algorithm pagmo's parameters by their pagmo
// names: cmaes sigma0 (0.5) cc cs c1 cmu (−1 = pagmo's) ftol xtol (1e-6); xnes sigma0 eta_mu
// eta_sigma eta_b (−1) ftol xtol; de F (0.8) CR (0.9) variant (2) ftol xtol; sade variant (2)
// variant_adptv (1) ftol xtol; de1220 variant_adptv (1) ftol xtol; pso_gen omega (0.7298)
// eta1 eta2 (2.05) max_vel (0.5) variant (5) neighb_type (2) neighb_param (4); sga cr (0.9)
// eta_c (1) m (0.02) param_m (1) param_s (2).
#include <memory>
#include <string>
#include <vector>

#include "tuners/tuner.hpp"

namespace tras::tuners {

namespace detail {
class PagmoReplay;
}

class PagmoTuner : public Tuner {
 public:
  /// algorithm: "cmaes", "pagmo:cmaes", ... Unknown: std::invalid_argument.
  PagmoTuner(const std::string& algorithm, const Box& box, const Settings& settings);
  ~PagmoTuner() override;
  std::string name() const override { return "pagmo:" + algorithm_; }

  /// "pagmo:cmaes", ... (the single-objective ones).
  static std::vector<std::string> algorithms();
  /// True if `name` ("pagmo:<algorithm>", any case) names one of them.
  static bool isAlgorithm(const std::string& name);

 protected:
  std::vector<Point> propose(std::size_t limit) override;
  void observe(const std::vector<Point>& batch, const std::vector<double>& costs,
               const std::vector<double>& violations) override;
  bool finished() const override { return finished_; }

 private:
  std::string algorithm_;
  std::unique_ptr<detail::PagmoReplay> replay_;
  std::vector<Point> xs_;  // the points pagmo asked for (before the base's clamping)
  std::vector<std::vector<double>> fs_;
  std::vector<Point> next_;
  bool finished_ = false;
};

}  // namespace tras::tuners
