// The model code on SIMD lanes against the double code, bit for bit, at every width this CPU
// runs: the derivative (gates included), the projection (states and LimitFlag bits) and
// sinCos and round, on random states including states at and beyond the end stops and rotor
// bounds, table breakpoints and their neighbours, NaN and arguments beyond the reduced range;
// tables through the direct lookup and through the walk (a table too fine for its buckets).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "config/model_file.hpp"
#include "lanes/kernel.hpp"
#include "lanes/lanes.hpp"
#include "model/trig.hpp"
#include "tests/lanes/probe.hpp"

namespace {
using namespace tras;
const std::string kSrc = TRAS_SOURCE_DIR;

bool sameBits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// Random points of a model: angles over and at the stops, momenta of both signs, rotor states
/// over, at and beyond their bounds (table breakpoints for tables), inputs beyond +-1.
template <class Model>
void points(const Model& m, int n, std::vector<double>& x, std::vector<double>& u,
            std::vector<double>& a) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const auto& L = m.params().limits;
  const auto& tail = m.params().tail;
  const auto& main = m.params().main;
  const model::State<double> one = m.stateFrom(0, 1, 1, 0, 1, 1);  // rotor state per rpm
  auto rotor = [&](const model::Characteristic<double>& c, double scale, int k) {
    if (c.kind() == model::Characteristic<double>::Kind::Table) {
      const auto& w = c.speeds();
      if (k % 3 == 0) {  // a breakpoint or one of its neighbours
        const double b = w[static_cast<std::size_t>(rng() % w.size())];
        const double inf = std::numeric_limits<double>::infinity();
        const int side = static_cast<int>(rng() % 3);
        return scale * (side == 0 ? b : std::nextafter(b, side == 1 ? -inf : inf));
      }
      return scale * (w.front() + (w.back() - w.front()) * (1.3 * U(rng)));
    }
    if (k % 4 == 0) return scale * c.speedMin();
    if (k % 4 == 1) return scale * c.speedMax();
    return scale * (c.speedMin() + (c.speedMax() - c.speedMin()) * (0.5 + 0.6 * U(rng)));
  };
  auto angle = [&](double lo, double hi, int k) {
    if (k % 5 == 0) return hi;
    if (k % 5 == 1) return lo;
    return 1.2 * hi * U(rng);
  };
  x.resize(6 * n), u.resize(2 * n), a.resize(n);
  for (int k = 0; k < n; ++k) {
    double* p = &x[6 * k];
    p[0] = angle(L.alpha_h_min, L.alpha_h_max, k);
    p[1] = 0.05 * U(rng);
    p[2] = rotor(tail, one[2], k + 1);
    p[3] = angle(L.alpha_v_min, L.alpha_v_max, k + 2);
    p[4] = 0.05 * U(rng);
    p[5] = rotor(main, one[5], k + 3);
    u[2 * k] = 1.2 * U(rng), u[2 * k + 1] = 1.2 * U(rng);
    a[k] = k % 7 == 0 ? (k / 7) * 0.7853981633974483 : 10.0 * U(rng);
    if (k % 11 == 0) a[k] = 0.5 * (k / 11) - 12.0;  // halves: round's ties, +-0.5, -0.0
    if (k % 13 == 0) a[k] = std::nextafter(0.5 * (k / 13) - 9.0, k % 2 ? -1e300 : 1e300);
  }
  // Specials: NaN and inf in states and arguments, arguments beyond the reduced range.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  x[6 * 3 + 3] = nan, x[6 * 4 + 2] = inf, x[6 * 5 + 1] = -inf;
  a[1] = nan, a[2] = inf, a[3] = 2.0e5, a[4] = -3.0e7, a[5] = 1.0e5, a[6] = -0.0;
}

template <class Model>
void checkModel(const Model& m, const char* what) {
  constexpr int n = 512;
  std::vector<double> x, u, a;
  points(m, n, x, u, a);
  // The double reference.
  std::vector<double> dx(6 * n), xp(6 * n), s(n), c(n), r(n);
  std::vector<unsigned> flags(n);
  for (int k = 0; k < n; ++k) {
    model::State<double> xs;
    for (int i = 0; i < 6; ++i) xs[i] = x[6 * k + i];
    const model::Input<double> us(u[2 * k], u[2 * k + 1]);
    const model::State<double> d = m.derivative(xs, us);
    flags[k] = m.project(xs);
    for (int i = 0; i < 6; ++i) dx[6 * k + i] = d[i], xp[6 * k + i] = xs[i];
    model::sinCos(a[k], s[k], c[k]);
    r[k] = std::round(a[k]);
  }
  int widths = 0;
  for (int w : {2, 4, 8}) {
    if (!lanes::widthRuns(w)) continue;
    ++widths;
    std::vector<double> ldx(6 * n), lxp(6 * n), ls(n), lc(n), lr(n);
    std::vector<unsigned> lflags(n);
    lanes::test::Probe p;
    if constexpr (std::is_same_v<Model, model::PaperModel<double>>)
      p.paper = &m;
    else
      p.inteco = &m;
    p.count = n, p.x = x.data(), p.u = u.data(), p.dx = ldx.data(), p.xp = lxp.data();
    p.flags = lflags.data(), p.a = a.data(), p.s = ls.data(), p.c = lc.data();
    p.r = lr.data();
    if (w == 2) lanes::test::probe2(p);
    if (w == 4) lanes::test::probe4(p);
    if (w == 8) lanes::test::probe8(p);
    int bad = 0;
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < 6; ++i) {
        if (!sameBits(ldx[6 * k + i], dx[6 * k + i]) && bad++ < 5)
          ADD_FAILURE() << what << " W=" << w << " point " << k << " dx[" << i
                        << "]: " << ldx[6 * k + i] << " vs " << dx[6 * k + i];
        if (!sameBits(lxp[6 * k + i], xp[6 * k + i]) && bad++ < 5)
          ADD_FAILURE() << what << " W=" << w << " point " << k << " projected x[" << i << "]";
      }
      if (lflags[k] != flags[k] && bad++ < 5)
        ADD_FAILURE() << what << " W=" << w << " point " << k << " flags " << lflags[k] << " vs "
                      << flags[k];
      if ((!sameBits(ls[k], s[k]) || !sameBits(lc[k], c[k])) && bad++ < 5)
        ADD_FAILURE() << what << " W=" << w << " sinCos(" << a[k] << ")";
      if (!sameBits(lr[k], r[k]) && bad++ < 5)
        ADD_FAILURE() << what << " W=" << w << " round(" << a[k] << "): " << lr[k];
    }
    EXPECT_EQ(bad, 0) << what << " W=" << w;
  }
  EXPECT_GE(widths, 1) << "x86-64 always runs 2 lanes";
}

TEST(ModelLanes, PaperPolynomialsBitIdentical) {
  const auto lm = config::loadModelFile(kSrc + "/scenarios/models/paper.yaml");
  const auto& m = std::get<model::PaperModel<double>>(lm.model);
  checkModel(m, "paper");
  model::PaperParams<double> p = m.params();
  p.limits.end_stop = model::EndStop::Inelastic;
  checkModel(model::PaperModel<double>(p), "paper inelastic");
}

TEST(ModelLanes, IntecoTablesAndPolynomialsBitIdentical) {
  for (const char* f : {"inteco.yaml", "inteco_poly.yaml"}) {
    const auto lm = config::loadModelFile(kSrc + "/scenarios/models/" + f);
    model::IntecoModel<double> m = std::get<model::IntecoModel<double>>(lm.model);
    checkModel(m, f);
    m.params().limits.end_stop = model::EndStop::Inelastic;
    checkModel(m, (std::string(f) + " inelastic").c_str());
  }
}

/// A table from speeds, with smooth made-up control and thrust values.
model::Characteristic<double> madeTable(std::vector<double> w) {
  std::vector<double> c, t;
  for (double x : w) c.push_back(1e-4 * x + 1e-9 * x * std::abs(x)), t.push_back(2e-5 * x * x);
  return model::Characteristic<double>::table(std::move(w), std::move(c), std::move(t));
}

TEST(ModelLanes, IntecoOddTablesBitIdentical) {
  const auto lm = config::loadModelFile(kSrc + "/scenarios/models/inteco.yaml");
  const auto& base = std::get<model::IntecoModel<double>>(lm.model);
  // Two breakpoints 1e-9 rpm apart: no bucket size up to the limit separates them (the walk).
  model::IntecoParams<double> p = base.params();
  p.tail = madeTable({-6000, -2500, -1e-9, 0, 1200, 4000, 7000});
  // One segment only, and three unevenly spaced breakpoints.
  p.main = madeTable({-3000, 3500});
  using L2 = lanes::Lanes<2>;
  EXPECT_FALSE(p.tail.cast<L2>().directLookup());
  EXPECT_TRUE(p.main.cast<L2>().directLookup());
  checkModel(model::IntecoModel<double>(p), "walk / one segment");
  p.tail = madeTable({-7000, 6999, 7000});
  p.main = madeTable({-4000, -3990, 100, 3900});
  EXPECT_TRUE(p.tail.cast<L2>().directLookup() && p.main.cast<L2>().directLookup());
  EXPECT_TRUE(base.params().tail.cast<L2>().directLookup());
  EXPECT_TRUE(base.params().main.cast<L2>().directLookup());
  checkModel(model::IntecoModel<double>(p), "uneven");
}

}  // namespace
