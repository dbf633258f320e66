#pragma once
// NLopt's derivative-free algorithms as batch tuners (batches of one point).
//
// Algorithms, friendly name = NLopt name (both accepted, case-insensitive, "NLOPT_"/"nlopt:"
// prefixes optional):
//   global: direct = GN_DIRECT, direct-l = GN_DIRECT_L, direct-l-rand = GN_DIRECT_L_RAND,
//           crs2 = GN_CRS2_LM, isres = GN_ISRES, esch = GN_ESCH,
//           mlsl = G_MLSL_LDS with a local Subplex ("mlsl:<local>" for another local one;
//           G_MLSL, plain MLSL, likewise as "mlsl-rand")
//   local:  neldermead = LN_NELDERMEAD, subplex = LN_SBPLX, bobyqa = LN_BOBYQA,
//           cobyla = LN_COBYLA, praxis = LN_PRAXIS
//   constrained: auglag = AUGLAG (augmented Lagrangian around a local method, Subplex by
//           default, "auglag:<local>" for another)
// Derivative-based NLopt algorithms are rejected (std::invalid_argument).
//
// ASK/TELL OVER A CALLBACK API, BY REPLAY. NLopt pulls points through a callback. Each time a
// cost is told, NLopt is run again from the start (same settings, nlopt_srand(seed) just before)
// with a callback that returns the costs already known, in order, and force-stops at the first
// evaluation beyond them: that point is the next batch. A run that ends on its own (budget =
// maxeval, tolerance reached) finishes the tuner. No threads; the cost is O(N²) callback calls
// for N evaluations (cheap replays, fine up to a few thousand: DIRECT-L, 2-D, 3000 evaluations
// ≈ 3 s of replay in all). Each replayed point is checked bit for bit against the one handed
// out before (std::logic_error on a mismatch: NLopt not deterministic). NLopt's generator is
// per-thread and reseeded before every run, and every run completes inside one tell(), so tuners on
// different threads do not interfere.
//
// CONSTRAINTS. With Settings::constrained, COBYLA, ISRES and AUGLAG get one inequality
// constraint c(x) = violation(x) ≤ 0, replayed like the costs (NLopt evaluates the objective
// first at each point; the constraint callback returns the violation told for that point).
// Other algorithms see the cost only (the best is still ranked by Deb's rules).
//
// Non-finite costs reach NLopt as `penalty` (finite, so model-based methods stay finite).
// Points are clamped into the box when handed out (NLopt sees its own point).
//
// Options: x0.<index> or x0.<name> (start of local algorithms and of CRS2/ISRES/ESCH's first
// member; default the box centre), random_start (1: x0 drawn uniformly in the box from the
// seed, for local methods compared over seeds; 0 default), step (initial step as a fraction of
// each range, 0.1),
// xtol_rel (1e-8), ftol_rel (0 = off), ftol_abs (0 = off), stopval (stop at f ≤ stopval; off),
// population (0 = NLopt's default), local_xtol_rel (MLSL's local searches, 1e-6),
// penalty (1e30).
#include <string>
#include <vector>

#include "tuners/tuner.hpp"

namespace tras::tuners {

class NloptTuner : public Tuner {
 public:
  /// algorithm: a name as above. Unknown or gradient-based: std::invalid_argument.
  NloptTuner(const std::string& algorithm, const Box& box, const Settings& settings);
  std::string name() const override { return name_; }

  /// Friendly names of the supported algorithms (plus "mlsl:<local>").
  static std::vector<std::string> algorithms();
  /// True if `name` resolves to a supported algorithm.
  static bool isAlgorithm(const std::string& name);
  /// True if `name` resolves to a local algorithm (neldermead, subplex, bobyqa, cobyla, praxis).
  static bool isLocalAlgorithm(const std::string& name);
  /// NLopt's result code of the last (replayed) run; NLOPT_FORCED_STOP (-5) while running.
  int lastResult() const { return result_; }

 protected:
  std::vector<Point> propose(std::size_t limit) override;
  void observe(const std::vector<Point>& batch, const std::vector<double>& costs,
               const std::vector<double>& violations) override;
  bool finished() const override { return finished_; }

 private:
  void run();

  std::string name_;
  int algorithm_ = 0, local_ = -1;  // nlopt_algorithm values; local_ for MLSL
  bool uses_step_ = false;
  std::uint64_t seed_;
  Point x0_;
  std::vector<double> step_;
  double xtol_rel_, ftol_rel_, ftol_abs_, stopval_, local_xtol_rel_, penalty_;
  bool has_stopval_;
  unsigned population_;
  std::vector<Point> xs_;  // points NLopt asked for, as NLopt gave them
  std::vector<double> fs_, vs_;
  bool constrained_ = false;  // the inequality constraint is given to NLopt
  Point next_;
  bool finished_ = false;
  int result_ = 0;
};

}  // namespace tras::tuners
