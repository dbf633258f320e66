// Static fits of the measured rotor tables against plain least squares: GNU Octave's polyfit
// (values from gen_static_reference.m) and an Eigen QR solve; robust and monotone options.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "config/csv.hpp"
#include "identify/static_fit.hpp"

using namespace tras;
using namespace tras::identify;

namespace {

struct Table {
  std::vector<double> u, w, F;
};
Table table(const char* rotor) {
  const auto t = config::readCsv(std::string(TRAS_SOURCE_DIR) + "/scenarios/data/tras_static_" +
                                 rotor + "_rotor.csv");
  return {t.column("control"), t.column("speed_rpm"), t.column("thrust_N")};
}

// Octave 7 polyfit(x, y, 5) with centring/scaling: RMS and fitted values at points 1, 21, 41,
// 61, 81.
struct Ref {
  const char* rotor;
  int pair;  // 0 control_to_speed, 1 speed_to_thrust, 2 speed_to_control
  double rms;
  double fit[5];
};
const Ref kOctave[] = {
    {"tail",
     0,
     41.2292448181,
     {-7418.78774558, -4372.72768076, -9.20385213109, 4484.20276229, 7659.70562221}},
    {"tail",
     1,
     0.00922379711661,
     {-1.13052944605, -0.424988558191, 0.00892501038532, 0.209247571582, 0.620653862351}},
    {"tail",
     2,
     0.00253548606224,
     {-0.997353393034, -0.49974471549, 0.00110663317366, 0.499341090426, 0.989949993442}},
    {"main",
     0,
     80.5325236891,
     {-4012.15187451, -2726.11521268, -8.36739625849, 2717.63343312, 3982.42496141}},
    {"main",
     1,
     0.010078912496,
     {-0.707864143239, -0.328087320227, -0.0145649859219, 0.517436630302, 1.04887345068}},
    {"main",
     2,
     0.00464110014517,
     {-1.02569257274, -0.501841579681, 0.000305761354019, 0.499322230909, 0.997606031454}},
};

}  // namespace

TEST(IdentifyStatic, MatchesOctavePolyfitOnTheMeasuredTables) {
  for (const Ref& r : kOctave) {
    const Table t = table(r.rotor);
    const std::vector<double>& x = r.pair == 0 ? t.u : t.w;
    const std::vector<double>& y = r.pair == 0 ? t.w : r.pair == 1 ? t.F : t.u;
    const PolyFit f = fitPolynomial(x, y, {});
    EXPECT_NEAR(f.rms, r.rms, 1e-7 * r.rms + 1e-12) << r.rotor << " " << r.pair;
    const int idx[5] = {0, 20, 40, 60, 80};
    double span = 0;
    for (double v : y) span = std::max(span, std::abs(v));
    for (int i = 0; i < 5; ++i)
      EXPECT_NEAR(f.yfit[idx[i]], r.fit[i], 1e-8 * span) << r.rotor << " " << r.pair << " " << i;
  }
}

TEST(IdentifyStatic, MatchesAnEigenQrLeastSquaresSolve) {
  const Table t = table("tail");
  for (int deg : {3, 5, 7}) {
    StaticFitOptions o;
    o.degree = deg;
    const PolyFit f = fitPolynomial(t.w, t.u, o);
    // Reference: QR on the Vandermonde matrix of w / max|w|.
    double s = 0;
    for (double v : t.w) s = std::max(s, std::abs(v));
    Eigen::MatrixXd V(t.w.size(), deg + 1);
    Eigen::VectorXd b(t.w.size());
    for (std::size_t i = 0; i < t.w.size(); ++i) {
      for (int k = 0; k <= deg; ++k) V(i, k) = std::pow(t.w[i] / s, deg - k);
      b[i] = t.u[i];
    }
    const Eigen::VectorXd c = V.householderQr().solve(b);
    for (int k = 0; k <= deg; ++k)
      EXPECT_NEAR(f.coeffs[k] * std::pow(s, deg - k), c[k], 1e-8 * (1 + std::abs(c[k])))
          << deg << " " << k;
  }
}

TEST(IdentifyStatic, RobustLossResistsAnOutlierAndMonotoneHolds) {
  Table t = table("main");
  const PolyFit clean = fitPolynomial(t.w, t.F, {});
  t.F[30] += 0.5;  // one gross outlier
  StaticFitOptions plain, huber;
  huber.loss = "huber";
  const PolyFit a = fitPolynomial(t.w, t.F, plain), b = fitPolynomial(t.w, t.F, huber);
  double ea = 0, eb = 0;
  for (std::size_t i = 0; i < t.w.size(); ++i)
    ea = std::max(ea, std::abs(a.yfit[i] - clean.yfit[i])),
    eb = std::max(eb, std::abs(b.yfit[i] - clean.yfit[i]));
  EXPECT_LT(eb, 0.2 * ea);
  // Degree 7 speed -> control on the tail table: monotone when asked.
  const Table tt = table("tail");
  StaticFitOptions m;
  m.degree = 7;
  m.monotone = true;
  const PolyFit f = fitPolynomial(tt.w, tt.u, m);
  EXPECT_TRUE(f.monotone);
  EXPECT_TRUE(increasing(f.coeffs, tt.w.front(), tt.w.back()));
  EXPECT_LT(f.rms, 0.01);
}
