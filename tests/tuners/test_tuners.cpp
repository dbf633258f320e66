// The tuners on textbook functions: convergence, determinism, budget, failed evaluations and
// bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>

#include "tuners/hybrid.hpp"
#include "tuners/nlopt_tuner.hpp"
#include "tuners/pso.hpp"
#include "tuners/sampling.hpp"
#include "tuners/tuner.hpp"

namespace tt = tras::tuners;
using Fn = std::function<double(const tt::Point&)>;

namespace {

double sphere(const tt::Point& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return s;
}

double rosenbrock(const tt::Point& x) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
  return s;
}

double rastrigin(const tt::Point& x) {
  double s = 10.0 * static_cast<double>(x.size());
  for (double v : x) s += v * v - 10 * std::cos(2 * std::numbers::pi * v);
  return s;
}

tt::Box cube(std::size_t n, double lo, double hi) {
  return tt::Box(std::vector<double>(n, lo), std::vector<double>(n, hi));
}

struct Trace {
  tt::Best best;
  std::vector<std::vector<tt::Point>> batches;
  std::size_t evaluations = 0;
};

// Drives a tuner to the end; records every batch.
Trace drive(tt::Tuner& t, const Fn& f) {
  Trace r;
  for (int guard = 0; !t.done() && guard < 1000000; ++guard) {
    auto batch = t.ask();
    if (batch.empty()) break;
    std::vector<double> c;
    for (const auto& x : batch) c.push_back(f(x));
    r.evaluations += batch.size();
    r.batches.push_back(std::move(batch));
    t.tell(c);
  }
  r.best = t.best();
  EXPECT_TRUE(t.done());
  EXPECT_TRUE(t.ask().empty());
  return r;
}

Trace drive(const std::string& name, const tt::Box& box, const tt::Settings& s, const Fn& f) {
  auto t = tt::makeTuner(name, box, s);
  return drive(*t, f);
}

template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  } catch (...) {
    return "<other exception>";
  }
  return "<no exception>";
}

const tt::Settings kPaper{5000, 1, {}};  // Table 2: 50 particles x 100 iterations

}  // namespace

// ---- convergence -----------------------------------------------------------------------------

TEST(Pso, PaperSettingsSolveSphere2D) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    tt::PsoTuner t(cube(2, -5.12, 5.12), {5000, seed, {}});
    const Trace r = drive(t, sphere);
    EXPECT_EQ(r.evaluations, 5000u);
    EXPECT_EQ(t.iteration(), 100u);
    EXPECT_NEAR(t.inertia(), std::pow(0.99, 99), 1e-12);  // damped after each of 99 moves
    EXPECT_LT(r.best.cost, 1e-6) << "seed " << seed;
  }
}

TEST(Pso, PaperSettingsSolveRosenbrock2D) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Trace r = drive("pso", cube(2, -2, 2), {5000, seed, {}}, rosenbrock);
    EXPECT_LT(r.best.cost, 1e-3) << "seed " << seed;
  }
}

TEST(Pso, ConstrictionVariant) {
  tt::PsoTuner t(cube(2, -5.12, 5.12), {5000, 3, {{"constriction", 1}}});
  EXPECT_NEAR(t.chi(), 0.7298, 1e-4);
  EXPECT_LT(drive(t, sphere).best.cost, 1e-10);
}

TEST(Pso, RastriginPaperSettingsSeeds1To5) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const Trace r = drive("pso", cube(2, -5.12, 5.12), {5000, seed, {}}, rastrigin);
    std::printf("pso paper Rastrigin 2-D seed %d: best %.6g at (%.6g, %.6g)\n",
                static_cast<int>(seed), r.best.cost, r.best.x[0], r.best.x[1]);
    EXPECT_LT(r.best.cost, 2.0);  // the global minimum or the first ring of local minima
  }
}

TEST(Nlopt, LocalMethodsSolveRosenbrock2DFromCentre) {
  for (const char* name : {"neldermead", "subplex", "bobyqa", "LN_SBPLX"}) {
    const Trace r = drive(name, cube(2, -2, 2), {3000, 1, {}}, rosenbrock);
    EXPECT_EQ(r.batches.front().front(), (tt::Point{0, 0})) << name;  // starts at the centre
    EXPECT_LT(r.best.cost, 1e-8) << name << " after " << r.evaluations;
  }
}

TEST(Nlopt, StartPointOption) {
  const tt::Box box({-2, -2}, {2, 2}, {"a", "b"});
  auto t = tt::makeTuner("neldermead", box, {100, 1, {{"x0.a", -1.2}, {"x0.1", 1}}});
  EXPECT_EQ(t->ask().front(), (tt::Point{-1.2, 1}));
}

TEST(Nlopt, RandomStartDependsOnTheSeedOnly) {
  const tt::Box box({-2, -2}, {2, 2}, {"a", "b"});
  auto start = [&](std::uint64_t seed) {
    return tt::makeTuner("neldermead", box, {100, seed, {{"random_start", 1}}})->ask().front();
  };
  const tt::Point a = start(1), b = start(2);
  EXPECT_EQ(a, start(1));  // reproducible
  EXPECT_NE(a, b);
  for (double v : a) {
    EXPECT_GE(v, -2);
    EXPECT_LT(v, 2);
  }
  EXPECT_NE(a, (tt::Point{0, 0}));
  // An explicit start wins over the random one.
  auto t = tt::makeTuner("neldermead", box, {100, 1, {{"random_start", 1}, {"x0.a", 0.5}}});
  EXPECT_EQ(t->ask().front()[0], 0.5);
}

TEST(Nlopt, DirectLFindsRastriginGlobalMinimum) {
  // Box centre (1, 1) is a local minimum, so DIRECT's first sample is not the answer.
  const Trace r = drive("direct-l", cube(2, -4, 6), {1500, 1, {}}, rastrigin);
  EXPECT_LT(r.best.cost, 1e-2);
  EXPECT_LT(std::hypot(r.best.x[0], r.best.x[1]), 1e-2);
}

TEST(Nlopt, EveryAlgorithmRunsOnSphere) {
  for (const char* name :
       {"direct", "direct-l", "direct-l-rand", "crs2", "isres", "esch", "mlsl", "mlsl:bobyqa",
        "mlsl-rand", "neldermead", "subplex", "bobyqa", "cobyla", "praxis", "GN_DIRECT_L",
        "nlopt:GN_CRS2_LM", "NLOPT_LN_BOBYQA", "G_MLSL_LDS"}) {
    const Trace r = drive(name, cube(3, -3, 5), {400, 2, {}}, sphere);
    EXPECT_LE(r.evaluations, 400u) << name;
    EXPECT_LT(r.best.cost, 1.5) << name;  // centre (1, 1, 1): 3
  }
}

TEST(Hybrid, BeatsPsoAloneOnRosenbrock4D) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const tt::Settings s{5000, seed, {}};
    const Trace pso = drive("pso", cube(4, -2, 2), s, rosenbrock);
    tt::HybridTuner h(cube(4, -2, 2), s);
    const Trace hyb = drive(h, rosenbrock);
    EXPECT_EQ(h.psoEvaluations(), 2500u);
    EXPECT_LE(hyb.evaluations, 5000u);
    EXPECT_LT(hyb.best.cost, pso.best.cost) << "seed " << seed;
    EXPECT_LT(hyb.best.cost, 1e-8) << "seed " << seed;
  }
  EXPECT_LT(drive("hybrid:neldermead", cube(4, -2, 2), {5000, 1, {}}, rosenbrock).best.cost, 1e-8);
}

// ---- determinism and resume ------------------------------------------------------------------

const char* const kAll[] = {"pso",   "random", "lhs",  "hybrid",     "direct-l", "crs2",
                            "isres", "esch",   "mlsl", "neldermead", "bobyqa",   "praxis"};

TEST(Determinism, SameSeedSameAsksDifferentSeedDifferent) {
  const auto box = cube(3, -2, 3);
  for (const char* name : kAll) {
    const Trace a = drive(name, box, {600, 7, {}}, rosenbrock);
    const Trace b = drive(name, box, {600, 7, {}}, rosenbrock);
    EXPECT_EQ(a.batches, b.batches) << name;
    const std::string n = name;
    if (n != "direct-l" && n != "neldermead" && n != "bobyqa" && n != "mlsl") {  // not random
      const Trace c = drive(name, box, {600, 8, {}}, rosenbrock);
      EXPECT_NE(a.batches, c.batches) << name;
    }
  }
}

TEST(Determinism, ResumeByReplayingCosts) {
  const auto box = cube(2, -2, 2);
  for (const char* name : kAll) {
    auto a = tt::makeTuner(name, box, {300, 3, {}});
    std::vector<std::vector<double>> journal;
    for (int k = 0; k < 40 && !a->done(); ++k) {
      std::vector<double> c;
      for (const auto& x : a->ask()) c.push_back(rosenbrock(x));
      journal.push_back(c);
      a->tell(c);
    }
    auto b = tt::makeTuner(name, box, {300, 3, {}});  // "restarted process"
    for (const auto& c : journal) {
      b->ask();
      b->tell(c);
    }
    EXPECT_EQ(a->ask(), b->ask()) << name;
    EXPECT_EQ(a->evaluations(), b->evaluations()) << name;
    EXPECT_EQ(a->best().x, b->best().x) << name;
  }
}

TEST(Determinism, InterleavedAndConcurrentNloptTunersDoNotInterfere) {
  // NLopt's generator is per-thread and reseeded before each replay: stochastic NLopt tuners
  // stepped alternately on one thread, or run on two threads, ask what a lone run asks.
  const auto box = cube(3, -2, 3);
  const Trace alone = drive("crs2", box, {300, 11, {}}, rosenbrock);
  auto a = tt::makeTuner("crs2", box, {300, 11, {}});
  auto b = tt::makeTuner("isres", box, {300, 12, {}});
  std::vector<std::vector<tt::Point>> seen;
  while (!a->done()) {
    const auto batch = a->ask();
    seen.push_back(batch);
    a->tell({rosenbrock(batch.front())});
    if (!b->done()) b->tell({rosenbrock(b->ask().front())});
  }
  EXPECT_EQ(seen, alone.batches);
  Trace t1, t2;
  std::thread th1([&] { t1 = drive("crs2", box, {300, 11, {}}, rosenbrock); });
  std::thread th2([&] { t2 = drive("isres", box, {300, 12, {}}, rosenbrock); });
  th1.join();
  th2.join();
  EXPECT_EQ(t1.batches, alone.batches);
}

TEST(Determinism, AskIsIdempotentUntilTell) {
  for (const char* name : kAll) {
    auto t = tt::makeTuner(name, cube(2, -1, 1), {100, 1, {}});
    const auto first = t->ask();
    EXPECT_EQ(t->ask(), first) << name;
    EXPECT_EQ(t->evaluations(), 0u);
  }
}

// ---- budget and failures ---------------------------------------------------------------------

TEST(Budget, NeverExceeded) {
  for (const char* name : kAll)
    for (std::size_t budget : {1u, 7u, 137u}) {
      auto t = tt::makeTuner(name, cube(2, -1, 1), {budget, 1, {}});
      const Trace r = drive(*t, sphere);
      EXPECT_LE(r.evaluations, budget) << name;
      EXPECT_EQ(t->evaluations(), r.evaluations) << name;
      if (std::string(name) == "pso" || std::string(name) == "random") {
        EXPECT_EQ(r.evaluations, budget) << name;
      }
    }
}

TEST(Failures, NonFiniteCostsDoNotCrashOrPropagate) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // Fails in a third of the box (NaN, +inf or -inf), Rosenbrock elsewhere.
  const Fn f = [&](const tt::Point& x) {
    if (x[0] > 1.5) return nan;
    if (x[1] < -1.2) return inf;
    if (x[1] > 2.5) return -inf;
    return rosenbrock(x);
  };
  for (const char* name : kAll) {
    const Trace r = drive(name, cube(2, -2, 3), {500, 1, {}}, f);
    EXPECT_TRUE(std::isfinite(r.best.cost)) << name;
    EXPECT_TRUE(r.best.found()) << name;
    EXPECT_LE(r.best.x[0], 1.5) << name;
  }
  for (const char* name : kAll) {  // every evaluation fails
    const Trace r =
        drive(name, cube(2, -2, 3), {200, 1, {}}, [&](const tt::Point&) { return nan; });
    EXPECT_FALSE(r.best.found()) << name;
    EXPECT_EQ(r.best.cost, inf) << name;
  }
}

TEST(Sampling, LatinHypercubeStratifiesEachBatch) {
  tt::LhsTuner t(cube(3, 0, 10), {100, 5, {{"batch", 20}}});
  for (int b = 0; b < 5; ++b) {
    const auto batch = t.ask();
    ASSERT_EQ(batch.size(), 20u);
    for (std::size_t i = 0; i < 3; ++i) {
      std::vector<int> hits(20, 0);
      for (const auto& x : batch) ++hits[static_cast<std::size_t>(x[i] / 10 * 20)];
      for (int h : hits) EXPECT_EQ(h, 1);
    }
    t.tell(std::vector<double>(20, 1.0));
  }
  EXPECT_TRUE(t.done());
}

// ---- bad input -------------------------------------------------------------------------------

TEST(BadInput, BoxBounds) {
  EXPECT_NE(messageOf([] { tt::Box({0, 3}, {1, 2}, {"q", "r"}); }).find("'r'"), std::string::npos);
  EXPECT_NE(messageOf([] { tt::Box({0, 3}, {1, 2}); }).find("lower bound 3"), std::string::npos);
  EXPECT_NE(messageOf([] { tt::Box({0}, {0}); }).find("below upper"), std::string::npos);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_NE(messageOf([&] { tt::Box({-inf}, {1}, {"q"}); }).find("finite"), std::string::npos);
  EXPECT_NE(messageOf([&] { tt::Box({std::nan("")}, {1}); }).find("'x0'"), std::string::npos);
  EXPECT_NE(messageOf([] { tt::Box({}, {}); }).find("no parameters"), std::string::npos);
  EXPECT_NE(messageOf([] { tt::Box({0, 0}, {1}); }).find("upper bounds"), std::string::npos);
}

TEST(BadInput, NamesBudgetOptions) {
  const auto box = cube(2, -1, 1);
  std::string m = messageOf([&] { tt::makeTuner("genetic", box, {10, 1, {}}); });
  EXPECT_NE(m.find("unknown tuner 'genetic'"), std::string::npos) << m;
  EXPECT_NE(m.find("pso"), std::string::npos) << m;
  EXPECT_NE(m.find("direct-l"), std::string::npos) << m;
  m = messageOf([&] { tt::makeTuner("GN_FOO", box, {10, 1, {}}); });
  EXPECT_NE(m.find("unknown NLopt algorithm 'GN_FOO'"), std::string::npos) << m;
  EXPECT_NE(m.find("GN_DIRECT_L"), std::string::npos) << m;
  m = messageOf([&] { tt::makeTuner("LD_LBFGS", box, {10, 1, {}}); });
  EXPECT_NE(m.find("derivative-free only"), std::string::npos) << m;
  m = messageOf([&] { tt::makeTuner("mlsl:direct", box, {10, 1, {}}); });
  EXPECT_NE(m.find("local"), std::string::npos) << m;
  for (const char* name : {"pso", "random", "lhs", "hybrid", "subplex"}) {
    m = messageOf([&] { tt::makeTuner(name, box, {0, 1, {}}); });
    EXPECT_NE(m.find("budget"), std::string::npos) << name << ": " << m;
  }
  m = messageOf([&] { tt::makeTuner("pso", box, {10, 1, {{"swarmsize", 3}}}); });
  EXPECT_NE(m.find("unknown option 'swarmsize'"), std::string::npos) << m;
  EXPECT_NE(m.find("swarm, iterations"), std::string::npos) << m;
  m = messageOf([&] { tt::makeTuner("pso", box, {10, 1, {{"swarm", 2.5}}}); });
  EXPECT_NE(m.find("'swarm'"), std::string::npos) << m;
  m = messageOf([&] { tt::makeTuner("hybrid", box, {10, 1, {{"pso.bogus", 1}}}); });
  EXPECT_NE(m.find("bogus"), std::string::npos) << m;
  m = messageOf([&] { tt::makeTuner("bobyqa", box, {10, 1, {{"x0.7", 0}}}); });
  EXPECT_NE(m.find("x0.7"), std::string::npos) << m;
  m = messageOf([&] { tt::makeTuner("bobyqa", box, {10, 1, {{"x0.0", 5}}}); });
  EXPECT_NE(m.find("outside"), std::string::npos) << m;
  m = messageOf([&] { tt::makeTuner("pso", box, {10, 1, {{"w", std::nan("")}}}); });
  EXPECT_NE(m.find("finite"), std::string::npos) << m;

  auto t = tt::makeTuner("pso", box, {100, 1, {{"swarm", 4}}});
  EXPECT_THROW(t->tell({1.0}), std::logic_error);  // nothing asked
  t->ask();
  EXPECT_THROW(t->tell({1.0, 2.0}), std::invalid_argument);
}

// ---- constraints (Deb's rules) -----------------------------------------------------------------

namespace {

// min x² + y² subject to x + y ≥ 1: optimum (0.5, 0.5), cost 0.5; the unconstrained optimum
// (0, 0) is infeasible.
double violationOf(const tt::Point& x) {
  return std::max(0.0, 1.0 - x[0] - x[1]);
}

Trace driveConstrained(tt::Tuner& t) {
  Trace r;
  for (int guard = 0; !t.done() && guard < 1000000; ++guard) {
    auto batch = t.ask();
    if (batch.empty()) break;
    std::vector<double> c, v;
    for (const auto& x : batch) c.push_back(sphere(x)), v.push_back(violationOf(x));
    r.evaluations += batch.size();
    r.batches.push_back(std::move(batch));
    t.tell(c, v);
  }
  r.best = t.best();
  return r;
}

}  // namespace

TEST(Constraints, DebRules) {
  EXPECT_TRUE(tt::better(5, 0, 1, 0.1));  // feasible beats infeasible whatever the cost
  EXPECT_FALSE(tt::better(1, 0.1, 5, 0));
  EXPECT_TRUE(tt::better(9, 0.1, 1, 0.2));  // infeasible: smaller violation
  EXPECT_TRUE(tt::better(1, 0.2, 2, 0.2));  // equal violation: cost
  EXPECT_TRUE(tt::better(1, 0, 2, 0));
  EXPECT_FALSE(tt::better(2, 0, 1, 0));
}

TEST(Constraints, ZeroViolationsAreTheUnconstrainedRun) {
  for (const char* name : {"pso", "hybrid", "cobyla", "isres", "lhs"}) {
    auto a = tt::makeTuner(name, cube(2, -2, 2), {300, 3, {}});
    auto b = tt::makeTuner(name, cube(2, -2, 2), {300, 3, {}});
    const Trace ra = drive(*a, sphere);
    Trace rb;
    while (!b->done()) {
      auto batch = b->ask();
      std::vector<double> c;
      for (const auto& x : batch) c.push_back(sphere(x));
      rb.batches.push_back(batch);
      b->tell(c, std::vector<double>(c.size(), 0.0));
    }
    EXPECT_EQ(ra.batches, rb.batches) << name;
    EXPECT_EQ(ra.best.x, b->best().x) << name;
  }
}

TEST(Constraints, PsoAndPopulationTunersReturnTheFeasibleOptimum) {
  for (const char* name : {"pso", "hybrid", "hybrid:cobyla", "random", "lhs"}) {
    auto t = tt::makeTuner(name, cube(2, -2, 2), {2000, 5, {}});
    const Trace r = driveConstrained(*t);
    EXPECT_TRUE(r.best.feasible()) << name;
    EXPECT_EQ(r.best.violation, 0.0) << name;
    EXPECT_GE(r.best.x[0] + r.best.x[1], 1.0) << name;
    EXPECT_NEAR(r.best.cost, 0.5, name[0] == 'r' || name[0] == 'l' ? 0.1 : 0.01) << name;
  }
}

TEST(Constraints, ConstrainedNloptAlgorithms) {
  // Budgets: the global ISRES and AUGLAG around Subplex need more evaluations than COBYLA.
  for (const auto& [name, budget] : std::vector<std::pair<std::string, std::size_t>>{
           {"cobyla", 800}, {"isres", 3000}, {"auglag", 3000}, {"auglag:cobyla", 800}}) {
    tt::Settings s{budget, 2, {}};
    s.constrained = true;
    auto t = tt::makeTuner(name, cube(2, -2, 2), s);
    const Trace r = driveConstrained(*t);
    EXPECT_TRUE(r.best.feasible()) << name;
    EXPECT_NEAR(r.best.cost, 0.5, 0.02) << name;
  }
}

TEST(Constraints, HybridCobylaPolishSeesTheConstraint) {
  // The polish gets Settings::constrained: COBYLA then walks along x + y = 1 from the PSO best
  // and ends at the constrained optimum far tighter than the PSO stage alone (budget 200 + 200).
  tt::Settings s{400, 4, {{"pso.swarm", 20}}};
  s.constrained = true;
  auto hybrid = tt::makeTuner("hybrid:cobyla", cube(2, -2, 2), s);
  const Trace r = driveConstrained(*hybrid);
  EXPECT_TRUE(r.best.feasible());
  EXPECT_NEAR(r.best.cost, 0.5, 1e-6);
  EXPECT_NEAR(r.best.x[0], 0.5, 1e-3);
  EXPECT_NEAR(r.best.x[1], 0.5, 1e-3);
  // The same run unconstrained-polished (BOBYQA sees the cost only) stays feasible by Deb's rules.
  auto plain = tt::makeTuner("hybrid", cube(2, -2, 2), {400, 4, {{"pso.swarm", 20}}, true});
  const Trace p = driveConstrained(*plain);
  EXPECT_TRUE(p.best.feasible());
  EXPECT_GE(p.best.x[0] + p.best.x[1], 1.0);
}

TEST(Constraints, InfeasibleEverywhereKeepsTheLeastViolation) {
  auto t = tt::makeTuner("pso", cube(2, -2, 2), {400, 1, {{"swarm", 20}, {"iterations", 20}}});
  while (!t->done()) {
    auto batch = t->ask();
    std::vector<double> c, v;
    for (const auto& x : batch) c.push_back(-sphere(x)), v.push_back(10.0 - x[0] - x[1]);
    t->tell(c, v);  // x + y ≥ 10 cannot be met in the box: the least violation is at (2, 2)
  }
  EXPECT_FALSE(t->best().feasible());
  EXPECT_NEAR(t->best().violation, 6.0, 0.05);
}
