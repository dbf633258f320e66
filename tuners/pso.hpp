#pragma once
// Particle swarm optimisation, defaults as in the paper's Table 2 (Al-Haddad & Wahid, Sec. 4):
// swarm 50, 100 iterations, inertia w = 1 damped by w_damp = 0.99 per iteration (Eq. 22),
// c1 = c2 = 2 (Eq. 20):
//   v ← w·v + c1·r1∘(p − x) + c2·r2∘(g − x),   x ← x + v   (r1, r2 ~ U(0,1) per dimension),
// p the particle's best, g the swarm's best (updated synchronously after each iteration).
// One iteration = one batch = the whole swarm (the last batch is cut to the remaining budget);
// the tuner stops after `iterations` batches or when the budget is spent.
//
// Additions the paper leaves open, stated here:
//  - initial positions uniform in the box, initial velocities uniform in ±vmax;
//  - velocity clamp per dimension |v_i| ≤ vmax_i = vclamp·(upper_i − lower_i), vclamp = 0.1
//    by default (0 disables the clamp; initial velocities are then uniform in ±range);
//  - bounds by reflection: a coordinate that leaves [lower, upper] is mirrored back at the bound
//    it crossed and its velocity sign flipped (repeated if needed, finally clamped);
//  - constriction = 1 switches to Clerc–Kennedy: v ← χ·(w·v + c1·r1∘(p − x) + c2·r2∘(g − x)),
//    c1 = c2 = 2.05 unless given, χ = 2/|2 − φ − √(φ² − 4φ)| with φ = c1 + c2 > 4 (χ ≈ 0.7298),
//    and w = w_damp = 1 unless given.
//
// Constraints: personal and global bests by Deb's rules (tuner.hpp better()); without
// violations the comparisons are the plain cost comparisons.
//
// Options: swarm (50), iterations (100), w (1), w_damp (0.99), c1 (2), c2 (2), vclamp (0.1),
// constriction (0).
#include "tuners/detail.hpp"
#include "tuners/tuner.hpp"

namespace tras::tuners {

class PsoTuner : public Tuner {
 public:
  PsoTuner(const Box& box, const Settings& settings);
  std::string name() const override { return "pso"; }

  double inertia() const { return w_; }  ///< current w (after damping)
  double chi() const { return chi_; }    ///< 1 unless constriction

 protected:
  std::vector<Point> propose(std::size_t limit) override;
  void observe(const std::vector<Point>& batch, const std::vector<double>& costs,
               const std::vector<double>& violations) override;
  bool finished() const override { return moves_ >= iterations_; }

 private:
  void move();

  detail::Rng rng_;
  std::size_t swarm_, iterations_, moves_ = 0;
  double w_, w_damp_, c1_, c2_, chi_ = 1.0;
  std::vector<double> vmax_;
  std::vector<Point> x_, v_, p_;
  std::vector<double> pf_, pv_;  // personal best cost and violation
  std::size_t g_ = 0;            // index of the swarm's best personal best
};

}  // namespace tras::tuners
