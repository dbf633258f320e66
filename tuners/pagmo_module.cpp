// The pagmo module (libtras_pagmo.so): pagmo's algorithms run by replay (pagmo_replay.hpp); the
// only code that includes pagmo's headers and links libpagmo (pagmo_module.hpp says why).
#include "tuners/pagmo_module.hpp"

#include <map>
#include <memory>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/moead.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/xnes.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <stdexcept>
#include <type_traits>

namespace tras::tuners::detail {

namespace {

/// Thrown by the capturing problem when a batch is complete (never leaves this file).
struct BatchComplete {};

/// What one replay reads and records; shared by every copy pagmo makes of the problem.
struct Capture {
  const std::vector<Point>* xs = nullptr;
  const std::vector<std::vector<double>>* fs = nullptr;
  std::size_t calls = 0;  // fitness evaluations so far in this replay
  std::size_t want = 0;   // points to record beyond the known ones (0: validation run)
  std::vector<Point> recorded;
  std::string algorithm;
};

/// The pagmo problem: the box and the replayed/recorded fitness.
struct CaptureProblem {
  std::shared_ptr<Capture> c;
  std::vector<double> lo, hi;
  std::size_t nobj = 1;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    Capture& s = *c;
    const std::size_t k = s.calls++;
    if (s.xs && k < s.xs->size()) {
      if ((*s.xs)[k] != x)
        throw std::logic_error("pagmo:" + s.algorithm + ": replayed point " + std::to_string(k) +
                               " differs from the one handed out (not batch-deterministic)");
      return (*s.fs)[k];
    }
    if (s.want > 0) {
      s.recorded.push_back(x);
      if (s.recorded.size() == s.want) throw BatchComplete{};
    }
    return pagmo::vector_double(nobj, 0.0);  // a placeholder no handed-out point depends on
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const { return {lo, hi}; }
  pagmo::vector_double::size_type get_nobj() const { return nobj; }
  std::string get_name() const { return "tras capture"; }
};

pagmo::population evolve(const PagmoSetup& m, pagmo::population p, unsigned g) {
  const std::map<std::string, double>& o = m.o;
  const auto u = [&o](const char* k) { return static_cast<unsigned>(o.at(k)); };
  const std::string& a = m.algorithm;
  const unsigned seed = m.algo_seed;
  if (a == "cmaes")
    return pagmo::cmaes(g, o.at("cc"), o.at("cs"), o.at("c1"), o.at("cmu"), o.at("sigma0"),
                        o.at("ftol"), o.at("xtol"), false, true, seed)
        .evolve(p);
  if (a == "xnes")
    return pagmo::xnes(g, o.at("eta_mu"), o.at("eta_sigma"), o.at("eta_b"), o.at("sigma0"),
                       o.at("ftol"), o.at("xtol"), false, true, seed)
        .evolve(p);
  if (a == "de")
    return pagmo::de(g, o.at("F"), o.at("CR"), u("variant"), o.at("ftol"), o.at("xtol"), seed)
        .evolve(p);
  if (a == "sade")
    return pagmo::sade(g, u("variant"), u("variant_adptv"), o.at("ftol"), o.at("xtol"), false, seed)
        .evolve(p);
  if (a == "de1220")
    return pagmo::de1220(g, pagmo::de1220_statics<void>::allowed_variants, u("variant_adptv"),
                         o.at("ftol"), o.at("xtol"), false, seed)
        .evolve(p);
  if (a == "pso_gen")
    return pagmo::pso_gen(g, o.at("omega"), o.at("eta1"), o.at("eta2"), o.at("max_vel"),
                          u("variant"), u("neighb_type"), u("neighb_param"), false, seed)
        .evolve(p);
  if (a == "sga")
    return pagmo::sga(g, o.at("cr"), o.at("eta_c"), o.at("m"), o.at("param_m"), u("param_s"),
                      "exponential", "polynomial", "tournament", seed)
        .evolve(p);
  if (a == "nsga2")
    return pagmo::nsga2(g, o.at("cr"), o.at("eta_c"), o.at("m"), o.at("eta_m"), seed).evolve(p);
  return pagmo::moead(g, m.nobj == 2 ? "grid" : "low discrepancy", "tchebycheff", u("neighbours"),
                      o.at("CR"), o.at("F"), o.at("eta_m"), o.at("realb"), u("limit"),
                      o.at("preserve_diversity") != 0, seed)
      .evolve(p);
}

}  // namespace

}  // namespace tras::tuners::detail

// The module's entry point (pagmo_module.hpp: PagmoRunFn), looked up by name after dlopen.
extern "C" __attribute__((visibility("default"))) void tras_pagmo_run(
    const tras::tuners::detail::PagmoSetup& s, const std::vector<tras::tuners::Point>* xs,
    const std::vector<std::vector<double>>* fs, std::size_t want, unsigned generations,
    std::vector<tras::tuners::Point>& out) {
  using namespace tras::tuners::detail;
  auto cap = std::make_shared<Capture>();
  cap->xs = xs, cap->fs = fs, cap->want = want, cap->algorithm = s.algorithm;
  const pagmo::problem prob(CaptureProblem{cap, s.lo, s.hi, s.nobj});
  try {
    pagmo::population p(prob, s.pop, s.pop_seed);
    (void)evolve(s, std::move(p), generations);
  } catch (const BatchComplete&) {
  }
  out = std::move(cap->recorded);
}

// The check that the entry point has the type pagmo_replay.cpp calls it by.
static_assert(std::is_same_v<decltype(&tras_pagmo_run), tras::tuners::detail::PagmoRunFn>);
