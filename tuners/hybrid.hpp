#pragma once
// PSO, then a local NLopt polish from the PSO best.
//
// The first `fraction` of the budget (default 0.5) goes to PsoTuner (batches = the swarm); its
// iterations default to that share divided by the swarm size, so the inertia schedule runs its
// course. The rest goes to a local NLopt algorithm (default BOBYQA; "hybrid:subplex" etc.)
// started at the PSO best (the box centre if PSO found no finite cost), batches of one point.
// The tuner is done when the polish ends (budget or NLopt's tolerance). BOBYQA is far quicker
// on smooth costs (NLopt's Subplex needs > 5000 evaluations on 4-D Rosenbrock); Subplex or
// Nelder–Mead may suit kinked costs better.
//
// Options: fraction (0.5, in (0, 1]); pso.<option> passed to PSO (see pso.hpp); local.<option>
// passed to the local tuner (see nlopt_tuner.hpp, except x0, which is set here).
//
// Constraints: PSO ranks by Deb's rules; the polish gets Settings::constrained, so hybrid:cobyla
// hands the violation to NLopt as an inequality constraint; BOBYQA, Subplex, Nelder–Mead and
// PRAXIS see the cost only, but the tuner's best is still ranked by Deb's rules over every point
// (an infeasible polish point never replaces a feasible best).
#include <memory>
#include <string>

#include "tuners/nlopt_tuner.hpp"
#include "tuners/pso.hpp"

namespace tras::tuners {

class HybridTuner : public Tuner {
 public:
  HybridTuner(const Box& box, const Settings& settings, const std::string& local = "bobyqa");
  std::string name() const override { return name_; }
  /// Evaluations spent in the PSO stage so far.
  std::size_t psoEvaluations() const { return pso_->evaluations(); }
  bool polishing() const { return polish_ != nullptr; }

 protected:
  std::vector<Point> propose(std::size_t limit) override;
  void observe(const std::vector<Point>& batch, const std::vector<double>& costs,
               const std::vector<double>& violations) override;
  bool finished() const override;

 private:
  void startPolish();

  std::string name_, local_;
  std::uint64_t seed_;
  bool constrained_ = false;  ///< Settings::constrained, handed to the polish
  std::map<std::string, double> local_options_;
  std::unique_ptr<PsoTuner> pso_;
  std::unique_ptr<NloptTuner> polish_;
  bool no_polish_ = false;
};

}  // namespace tras::tuners
