// pagmo2's algorithms as batch tuners: convergence, the same determinism and resume-by-replay
// rules as PSO, thread independence, constraints, and NSGA-II / MOEA/D fronts on ZDT1.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>

#include "tuners/pagmo_multi.hpp"
#include "tuners/pagmo_replay.hpp"
#include "tuners/pagmo_tuner.hpp"
#include "tuners/pareto.hpp"
#include "tuners/tuner.hpp"

namespace tt = tras::tuners;
using Fn = std::function<double(const tt::Point&)>;

namespace {

double sphere(const tt::Point& x) {
  double s = 0;
  for (double v : x) s += (v - 0.3) * (v - 0.3);
  return s;
}

double rosenbrock(const tt::Point& x) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
  return s;
}

tt::Box cube(std::size_t n, double lo, double hi) {
  return tt::Box(std::vector<double>(n, lo), std::vector<double>(n, hi));
}

struct Trace {
  tt::Best best;
  std::vector<std::vector<tt::Point>> batches;
  std::vector<std::vector<double>> costs;
};

Trace drive(const std::string& name, const tt::Box& box, const tt::Settings& s, const Fn& f) {
  auto t = tt::makeTuner(name, box, s);
  Trace r;
  while (!t->done()) {
    auto batch = t->ask();
    std::vector<double> c;
    for (const auto& x : batch) c.push_back(f(x));
    r.batches.push_back(std::move(batch));
    r.costs.push_back(c);
    t->tell(c);
  }
  EXPECT_LE(t->evaluations(), s.budget) << name;
  EXPECT_TRUE(t->ask().empty()) << name;
  r.best = t->best();
  return r;
}

const std::vector<std::string> kSingle = tt::PagmoTuner::algorithms();

// ZDT1 (n variables in [0, 1]): f1 = x1, g = 1 + 9·mean(x2..xn), f2 = g·(1 − √(f1/g)); the
// true front is g = 1: f2 = 1 − √f1.
tt::Objectives zdt1(const tt::Point& x) {
  double s = 0;
  for (std::size_t i = 1; i < x.size(); ++i) s += x[i];
  const double g = 1 + 9 * s / static_cast<double>(x.size() - 1);
  return {x[0], g * (1 - std::sqrt(x[0] / g))};
}

std::vector<tt::Objectives> zdt1Front(int n) {
  std::vector<tt::Objectives> r;
  for (int i = 0; i < n; ++i) {
    const double f1 = static_cast<double>(i) / (n - 1);
    r.push_back({f1, 1 - std::sqrt(f1)});
  }
  return r;
}

struct MultiTrace {
  std::vector<std::vector<tt::Point>> batches;
  std::vector<tt::Objectives> front;
};

MultiTrace driveMulti(tt::PagmoMultiTuner& t) {
  MultiTrace r;
  while (!t.done()) {
    auto batch = t.ask();
    std::vector<tt::Objectives> f;
    for (const auto& x : batch) f.push_back(zdt1(x));
    r.batches.push_back(std::move(batch));
    t.tell(f);
  }
  for (std::size_t i : t.front()) r.front.push_back(t.values()[i]);
  return r;
}

}  // namespace

TEST(Pagmo, EveryAlgorithmFindsTheSphereMinimum) {
  for (const auto& name : kSingle) {
    const Trace t = drive(name, cube(3, -2, 2), {3000, 1, {}}, sphere);
    ASSERT_TRUE(t.best.found()) << name;
    EXPECT_LT(t.best.cost, 1e-3) << name;
    for (double v : t.best.x) EXPECT_NEAR(v, 0.3, 0.04) << name;
    // One batch = the population (20), then one generation each (the last one cut to the budget).
    EXPECT_EQ(t.batches.front().size(), 20u) << name;
  }
}

TEST(Pagmo, CmaesAndDeSolveRosenbrock2D) {
  for (const char* name : {"pagmo:cmaes", "pagmo:sade", "pagmo:de1220"}) {
    const Trace t = drive(name, cube(2, -2, 2), {4000, 2, {}}, rosenbrock);
    EXPECT_LT(t.best.cost, 1e-3) << name;
    EXPECT_NEAR(t.best.x[0], 1.0, 0.05) << name;
  }
}

TEST(Pagmo, SameSeedSameAsksDifferentSeedDifferent) {
  const auto box = cube(3, -2, 3);
  for (const auto& name : kSingle) {
    const Trace a = drive(name, box, {400, 7, {}}, rosenbrock);
    const Trace b = drive(name, box, {400, 7, {}}, rosenbrock);
    EXPECT_EQ(a.batches, b.batches) << name;
    const Trace c = drive(name, box, {400, 8, {}}, rosenbrock);
    EXPECT_NE(a.batches, c.batches) << name;
  }
}

TEST(Pagmo, ResumeByReplayingCosts) {
  const auto box = cube(2, -2, 2);
  for (const auto& name : kSingle) {
    const Trace whole = drive(name, box, {300, 3, {}}, rosenbrock);
    auto b = tt::makeTuner(name, box, {300, 3, {}});  // "restarted process": replay 6 batches
    for (std::size_t k = 0; k < 6 && k < whole.costs.size(); ++k) {
      EXPECT_EQ(b->ask(), whole.batches[k]) << name;
      b->tell(whole.costs[k]);
    }
    for (std::size_t k = 6; k < whole.batches.size(); ++k) {
      const auto batch = b->ask();
      ASSERT_EQ(batch, whole.batches[k]) << name << " batch " << k;
      std::vector<double> c;
      for (const auto& x : batch) c.push_back(rosenbrock(x));
      b->tell(c);
    }
    EXPECT_TRUE(b->done()) << name;
    EXPECT_EQ(b->best().x, whole.best.x) << name;
  }
}

TEST(Pagmo, ConcurrentTunersAskWhatALoneRunAsks) {
  const auto box = cube(3, -2, 3);
  const Trace alone1 = drive("pagmo:cmaes", box, {400, 11, {}}, rosenbrock);
  const Trace alone2 = drive("pagmo:de", box, {400, 12, {}}, rosenbrock);
  Trace t1, t2;
  std::thread th1([&] { t1 = drive("pagmo:cmaes", box, {400, 11, {}}, rosenbrock); });
  std::thread th2([&] { t2 = drive("pagmo:de", box, {400, 12, {}}, rosenbrock); });
  th1.join();
  th2.join();
  EXPECT_EQ(t1.batches, alone1.batches);
  EXPECT_EQ(t2.batches, alone2.batches);
}

TEST(Pagmo, AskIsIdempotentUntilTell) {
  for (const auto& name : kSingle) {
    auto t = tt::makeTuner(name, cube(2, -1, 1), {100, 1, {}});
    const auto first = t->ask();
    EXPECT_EQ(t->ask(), first) << name;
    EXPECT_EQ(t->evaluations(), 0u);
  }
}

TEST(Pagmo, FailedEvaluationsAreTheWorstAndNeverTheBest) {
  const Fn f = [](const tt::Point& x) {
    return x[0] < 0 ? std::numeric_limits<double>::quiet_NaN() : sphere(x);
  };
  for (const auto& name : kSingle) {
    const Trace t = drive(name, cube(2, -2, 2), {600, 1, {}}, f);
    ASSERT_TRUE(t.best.found()) << name;
    EXPECT_TRUE(std::isfinite(t.best.cost)) << name;
    EXPECT_GE(t.best.x[0], 0.0) << name;
  }
}

TEST(Pagmo, DebRulesFindTheFeasibleOptimum) {
  // min x² + y² s.t. x + y ≥ 1: optimum (0.5, 0.5), cost 0.5; (0, 0) is infeasible.
  for (const char* name : {"pagmo:cmaes", "pagmo:sade", "pagmo:pso_gen"}) {
    auto t = tt::makeTuner(name, cube(2, -2, 2), {3000, 1, {}, true});
    while (!t->done()) {
      std::vector<double> c, v;
      for (const auto& x : t->ask())
        c.push_back(x[0] * x[0] + x[1] * x[1]), v.push_back(std::max(0.0, 1.0 - x[0] - x[1]));
      t->tell(c, v);
    }
    ASSERT_TRUE(t->best().feasible()) << name;
    EXPECT_NEAR(t->best().cost, 0.5, 0.01) << name;
  }
  EXPECT_EQ(tt::detail::pagmoFitness(3, 0, 1e30), 3);
  EXPECT_LT(tt::detail::pagmoFitness(1e29, 0, 1e30), tt::detail::pagmoFitness(0, 1e-9, 1e30));
  EXPECT_LT(tt::detail::pagmoFitness(0, 0.1, 1e30), tt::detail::pagmoFitness(0, 0.2, 1e30));
  EXPECT_LT(tt::detail::pagmoFitness(0, 1e9, 1e30), tt::detail::pagmoFitness(NAN, 0, 1e30));
}

TEST(Pagmo, BadInput) {
  const auto box = cube(2, 0, 1);
  const auto msg = [&](const std::string& name, tt::Settings s) {
    try {
      (void)tt::makeTuner(name, box, s);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("<no exception>");
  };
  EXPECT_NE(msg("pagmo:nope", {10, 1, {}}).find("pagmo:cmaes"), std::string::npos);
  EXPECT_NE(msg("pagmo:de", {10, 1, {{"Fx", 1}}}).find("unknown option 'Fx'"), std::string::npos);
  EXPECT_NE(msg("pagmo:de", {10, 1, {{"F", 2}}}).find("'F'"), std::string::npos);
  EXPECT_NE(msg("pagmo:sade", {10, 1, {{"population", 5}}}).find("pagmo:sade"),
            std::string::npos);  // pagmo's own check, passed on
  EXPECT_NE(msg("nsga2", {10, 1, {}}).find("multi-objective"), std::string::npos);
  EXPECT_THROW(tt::PagmoMultiTuner("nsga2", box, 1, {10, 1, {}}), std::invalid_argument);
  EXPECT_THROW(tt::PagmoMultiTuner("pagmo:cmaes", box, 2, {10, 1, {}}), std::invalid_argument);
  EXPECT_THROW(tt::PagmoMultiTuner("nsga2", box, 2, {10, 1, {{"population", 42}}}),
               std::invalid_argument);  // NSGA-II: a multiple of 4
}

// ---- fronts ----------------------------------------------------------------------------------

TEST(Pareto, NonDominatedAndPick) {
  const std::vector<tt::Objectives> f = {{1, 5}, {2, 2}, {3, 3}, {5, 1}, {2, 2}, {0, NAN}, {4, 1}};
  EXPECT_EQ(tt::nonDominated(f), (std::vector<std::size_t>{0, 1, 6}));
  EXPECT_TRUE(tt::dominates({1, 1}, {1, 2}));
  EXPECT_FALSE(tt::dominates({1, 2}, {1, 2}));
  const std::vector<tt::Objectives> front = {{0, 1}, {0.2, 0.3}, {0.5, 0.1}, {1, 0}};
  EXPECT_EQ(tt::pickPoint(front), 1u);  // nearest to (0, 0) after normalising
  EXPECT_EQ(tt::pickPoint(front, {1, 0}), 0u);
  EXPECT_EQ(tt::pickPoint(front, {0, 1}), 3u);
  EXPECT_EQ(tt::pickPoint(front, {1, 3}), 2u);  // 0.5 + 0.3 < 0.2 + 0.9
  EXPECT_THROW(tt::pickPoint(front, {1}), std::invalid_argument);
  EXPECT_NEAR(tt::igd({{0, 1}, {1, 0}}, {{0, 1}, {1, 0}}), 0, 1e-15);
}

TEST(Pareto, Nsga2OnZdt1IsWithinIgd002OfTheTrueFront) {
  // ZDT1 with 10 variables; NSGA-II, population 40, 6000 evaluations (150 generations).
  tt::PagmoMultiTuner t("nsga2", cube(10, 0, 1), 2, {6000, 1, {}});
  const MultiTrace r = driveMulti(t);
  EXPECT_EQ(t.evaluations(), 6000u);
  EXPECT_EQ(r.batches.front().size(), 40u);
  const double d = tt::igd(r.front, zdt1Front(500));
  EXPECT_LE(d, 0.02) << "front of " << r.front.size();
  EXPECT_GE(r.front.size(), 30u);
  for (std::size_t i = 1; i < r.front.size(); ++i) {  // sorted, mutually non-dominated
    EXPECT_LT(r.front[i - 1][0], r.front[i][0]);
    EXPECT_GT(r.front[i - 1][1], r.front[i][1]);
  }
}

TEST(Pareto, MoeadOnZdt1AndResume) {
  // MOEA/D on ZDT1 with 4 variables, population 20, 600 evaluations (batches of one after
  // the first: a replay each, O(N²)): a coarser front than NSGA-II's above.
  const tt::Settings s{600, 2, {{"population", 20}, {"neighbours", 10}}};
  tt::PagmoMultiTuner a("moead", cube(4, 0, 1), 2, s);
  const MultiTrace r = driveMulti(a);
  EXPECT_EQ(r.batches.front().size(), 20u);
  EXPECT_EQ(r.batches[1].size(), 1u);
  EXPECT_LE(tt::igd(r.front, zdt1Front(500)), 0.1) << "front of " << r.front.size();
  // Resume: replay the first 300 evaluations' objectives into a new tuner.
  tt::PagmoMultiTuner b("pagmo:moead", cube(4, 0, 1), 2, s);
  while (b.evaluations() < 300) {
    const auto batch = b.ask();
    std::vector<tt::Objectives> f;
    for (std::size_t k = 0; k < batch.size(); ++k) f.push_back(a.values()[b.evaluations() + k]);
    b.tell(f);
  }
  const MultiTrace rest = driveMulti(b);
  EXPECT_EQ(b.points(), a.points());
  EXPECT_EQ(rest.front, r.front);
}

TEST(Pareto, Nsga2DeterministicAndConstrained) {
  const tt::Settings s{800, 5, {}};
  tt::PagmoMultiTuner a("nsga2", cube(4, 0, 1), 2, s), b("nsga2", cube(4, 0, 1), 2, s);
  EXPECT_EQ(driveMulti(a).batches, driveMulti(b).batches);
  // Feasible only where x1 ≥ 0.5: the front is the true one's f1 ≥ 0.5 part.
  tt::PagmoMultiTuner c("nsga2", cube(4, 0, 1), 2, {2000, 1, {}});
  while (!c.done()) {
    std::vector<tt::Objectives> f;
    std::vector<double> v;
    for (const auto& x : c.ask()) f.push_back(zdt1(x)), v.push_back(std::max(0.0, 0.5 - x[0]));
    c.tell(f, v);
  }
  const auto front = c.front();
  ASSERT_FALSE(front.empty());
  for (std::size_t i : front) {
    EXPECT_EQ(c.violations()[i], 0.0);
    EXPECT_GE(c.values()[i][0], 0.5);
  }
}
