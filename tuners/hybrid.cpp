#include "tuners/hybrid.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tuners/detail.hpp"

namespace tras::tuners {

HybridTuner::HybridTuner(const Box& box, const Settings& settings, const std::string& local)
    : Tuner(box, settings.budget),
      local_(detail::lower(local)),
      seed_(settings.seed),
      constrained_(settings.constrained) {
  if (!NloptTuner::isLocalAlgorithm(local_))
    throw std::invalid_argument("hybrid: unknown local NLopt algorithm '" + local +
                                "'; valid: neldermead, subplex, bobyqa, cobyla, praxis");
  name_ = local_ == "bobyqa" ? "hybrid" : "hybrid:" + local_;
  detail::OptionReader opt(name_, settings.options);
  const double fraction = opt.get("fraction", 0.5, 1e-9, 1.0);
  Settings pso{std::max<std::size_t>(
                   1, static_cast<std::size_t>(std::floor(fraction * double(settings.budget)))),
               settings.seed, opt.prefixed("pso.", "pso.<option>")};
  local_options_ = opt.prefixed("local.", "local.<option>");
  opt.finish();
  for (const auto& [k, v] : local_options_)
    if (k.rfind("x0.", 0) == 0)
      throw std::invalid_argument(name_ + ": option 'local." + k +
                                  "' not allowed (the polish starts at the PSO best)");
  if (!pso.options.count("iterations")) {
    const double swarm = pso.options.count("swarm") ? pso.options.at("swarm") : 50.0;
    if (swarm >= 1.0)
      pso.options["iterations"] =
          std::max(1.0, std::floor(static_cast<double>(pso.budget) / std::floor(swarm)));
  }
  try {
    pso_ = std::make_unique<PsoTuner>(box, pso);
    NloptTuner check(local_, box, {1, seed_, local_options_});  // validates the local options
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(
        name_ + ": " + e.what() +
        " (give PSO options as pso.<option>, local ones as local.<option>)");
  }
}

std::vector<Point> HybridTuner::propose(std::size_t /*limit*/) {
  // The stages' own budgets sum to ours, so their batches never exceed `limit`.
  if (!pso_->done()) return pso_->ask();
  if (polish_ && !polish_->done()) return polish_->ask();
  return {};
}

void HybridTuner::observe(const std::vector<Point>& /*batch*/, const std::vector<double>& costs,
                          const std::vector<double>& violations) {
  if (!polish_) {
    pso_->tell(costs, violations);
    if (pso_->done()) startPolish();
  } else {
    polish_->tell(costs, violations);
  }
}

void HybridTuner::startPolish() {
  const std::size_t left = budget() - evaluations();
  if (left == 0) {
    no_polish_ = true;
    return;
  }
  Settings s{left, seed_, local_options_, constrained_};
  const Best b = best();  // over everything told, i.e. the PSO best
  if (b.found())
    for (std::size_t i = 0; i < b.x.size(); ++i) s.options["x0." + std::to_string(i)] = b.x[i];
  polish_ = std::make_unique<NloptTuner>(local_, box(), s);
}

bool HybridTuner::finished() const {
  if (!pso_->done()) return false;
  return no_polish_ || !polish_ || polish_->done();
}

}  // namespace tras::tuners
