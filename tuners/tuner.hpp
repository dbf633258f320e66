#pragma once
// Generic black-box minimisers behind one batch ask/tell interface (no TRAS types).
//
//   auto t = tras::tuners::makeTuner("pso", box, {.budget = 5000, .seed = 1});
//   while (!t->done()) {
//     auto batch = t->ask();                 // points inside the box
//     std::vector<double> costs = evaluate(batch);   // in order, possibly in parallel
//     t->tell(costs);
//   }
//   auto [x, f] = t->best();
//
// RESUME BY REPLAY. Tuners hold no hidden state beyond their own seeded generator: the sequence
// of batches asked is a pure function of (tuner name, box, settings incl. seed, costs told so
// far). A run is resumed by constructing the same tuner and replaying the journal's costs through
// ask()/tell(); the batches come out bit-identical. No global RNG state is used (NLopt's own
// per-thread generator is reseeded before each of its runs, see nlopt_tuner.hpp) and tuners start
// no threads; one tuner object is not thread-safe, distinct objects are independent.
//
// COSTS. Lower is better. A non-finite cost (NaN, ±inf: a failed evaluation) is the worst
// possible value: it is stored as +inf, never becomes the best, and never reaches the algorithm's
// arithmetic as NaN.
//
// CONSTRAINTS (optional). tell(costs, violations) passes a total constraint violation per point
// (≥ 0; 0 = feasible; NaN or negative is stored as +inf resp. 0). Points are then ranked by
// Deb's feasibility rules (better()): feasible beats infeasible, two infeasible points by the
// smaller violation, two feasible ones by the cost. The best and PSO's personal/global bests use
// that order; COBYLA, ISRES and AUGLAG hand the violation to NLopt as an inequality constraint.
// tell(costs) is tell(costs, all zero): bit-identical to the unconstrained tuners.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace tras::tuners {

using Point = std::vector<double>;

/// The search box. Always valid: every bound finite and lower < upper per parameter, at least
/// one parameter; otherwise the constructor throws std::invalid_argument naming the parameter.
class Box {
 public:
  /// names: empty (then "x0", "x1", ...) or one per parameter, unique and non-empty.
  Box(std::vector<double> lower, std::vector<double> upper, std::vector<std::string> names = {});

  std::size_t dim() const { return lower_.size(); }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }
  const std::vector<std::string>& names() const { return names_; }
  double range(std::size_t i) const { return upper_[i] - lower_[i]; }
  Point centre() const;
  /// Index of the parameter called `name`, or dim() if there is none.
  std::size_t index(const std::string& name) const;

 private:
  std::vector<double> lower_, upper_;
  std::vector<std::string> names_;
};

/// Common settings. budget: maximum number of evaluations (> 0; never exceeded). options: per
/// tuner, documented in its header; unknown names or bad values throw std::invalid_argument.
struct Settings {
  std::size_t budget = 0;
  std::uint64_t seed = 1;
  std::map<std::string, double> options;
  /// The caller tells violations (a constrained problem): COBYLA, ISRES and AUGLAG then give
  /// NLopt the inequality constraint violation ≤ 0. Other tuners rank by Deb's rules either way.
  bool constrained = false;
};

/// The best evaluated point so far. Before the first finite cost: x empty, cost = +inf.
struct Best {
  Point x;
  double cost = std::numeric_limits<double>::infinity();
  double violation = 0;  ///< total constraint violation of x (0: feasible)
  bool found() const { return !x.empty(); }
  bool feasible() const { return violation == 0; }
};

/// Deb's rules: is (cost a, violation va) better than (b, vb)? Feasible (0) beats infeasible,
/// infeasible ones by violation (ties by cost), feasible ones by cost. All zero: a < b.
inline bool better(double a, double va, double b, double vb) {
  if (va == 0 && vb == 0) return a < b;
  if (va == 0 || vb == 0) return va == 0;
  return va < vb || (va == vb && a < b);
}

/// Batch ask/tell minimiser. The base class does the bookkeeping (budget, pending batch, cost
/// sanitising, best); an algorithm implements propose/observe/finished.
class Tuner {
 public:
  virtual ~Tuner() = default;
  Tuner(const Tuner&) = delete;
  Tuner& operator=(const Tuner&) = delete;

  /// The next batch (inside the box), empty when done(). Asking again before tell() returns the
  /// same pending batch.
  std::vector<Point> ask();
  /// Costs of the last batch, in order. Wrong length: std::invalid_argument; nothing pending:
  /// std::logic_error.
  void tell(const std::vector<double>& costs);
  /// Costs and total constraint violations (same length as the batch; empty = all feasible).
  void tell(const std::vector<double>& costs, const std::vector<double>& violations);
  /// No further batch will be asked (budget spent or the algorithm has finished).
  bool done() const;

  Best best() const { return best_; }
  std::size_t iteration() const { return iteration_; }      ///< batches told
  std::size_t evaluations() const { return evaluations_; }  ///< costs told
  std::size_t budget() const { return budget_; }
  const Box& box() const { return box_; }
  virtual std::string name() const = 0;

 protected:
  Tuner(const Box& box, std::size_t budget);  // budget 0: std::invalid_argument
  /// The next batch, 1..limit points (limit ≥ 1 is the budget left). Empty: finished.
  virtual std::vector<Point> propose(std::size_t limit) = 0;
  /// Costs (+inf for non-finite) and violations (≥ 0, all 0 when unconstrained) of the batch
  /// last proposed.
  virtual void observe(const std::vector<Point>& batch, const std::vector<double>& costs,
                       const std::vector<double>& violations) = 0;
  /// The algorithm has stopped on its own (the base adds the budget).
  virtual bool finished() const = 0;

 private:
  Box box_;
  std::size_t budget_;
  std::size_t iteration_ = 0, evaluations_ = 0;
  std::vector<Point> pending_;
  bool exhausted_ = false;  // propose returned nothing
  Best best_;
};

/// Names makeTuner accepts: "pso", "hybrid" (PSO + BOBYQA; "hybrid:<local>" for another local
/// NLopt algorithm), "random", "lhs", and the NLopt algorithms of nlopt_tuner.hpp, by friendly
/// name ("direct-l", "neldermead", ...) or NLopt name ("GN_DIRECT_L", "NLOPT_LN_SBPLX"),
/// optionally prefixed "nlopt:", and pagmo2's "pagmo:cmaes", "pagmo:de", ... (pagmo_tuner.hpp).
/// Case-insensitive. The multi-objective ones are tuners/pagmo_multi.hpp's.
std::unique_ptr<Tuner> makeTuner(const std::string& name, const Box& box, const Settings& settings);
std::vector<std::string> tunerNames();

}  // namespace tras::tuners
