// The C runtime's eigenvalue routine (balancing, Hessenberg, Francis QR) against Eigen and
// against matrices with known eigenvalues; the closed-loop matrix against a direct simulation.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "control/eig.hpp"
#include "runtime_c/tras_runtime.h"

namespace {

double eigenRadius(const Eigen::MatrixXd& a) {
  return tras::control::eig(a).cwiseAbs().maxCoeff();
}

double cRadius(const Eigen::MatrixXd& a, int* status = nullptr) {
  const int n = static_cast<int>(a.rows());
  std::vector<double> rm(static_cast<std::size_t>(n * n));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) rm[static_cast<std::size_t>(i * n + j)] = a(i, j);
  double rho = -1;
  const int s = tras_spectral_radius(n, rm.data(), &rho, nullptr, nullptr);
  if (status) *status = s;
  return s == TRAS_OK ? rho : NAN;
}

TEST(SpectralRadius, MatchesEigenOnRandomMatrices) {
  std::mt19937 rng(12345);
  std::normal_distribution<double> nd;
  double worst = 0, worst_kind[4] = {0, 0, 0, 0};
  int count = 0;
  for (int n = 1; n <= TRAS_EIG_MAX; ++n)
    for (int trial = 0; trial < 40; ++trial) {
      Eigen::MatrixXd a(n, n);
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) a(i, j) = nd(rng);
      if (trial % 4 == 1) a *= 1e6;  // scale does not matter
      if (trial % 4 == 3)            // upper Hessenberg already
        for (int i = 0; i < n; ++i)
          for (int j = 0; j + 1 < i; ++j) a(i, j) = 0;
      // The reference before the diagonal similarity below: Eigen does not balance, so on the
      // badly scaled matrix its own error grows (~1e-9), the balanced C routine's does not.
      const double ref = eigenRadius(a);
      if (trial % 4 == 2)  // badly scaled: balancing's job
        for (int i = 0; i < n; ++i) {
          a.row(i) *= std::pow(10.0, i % 5);
          a.col(i) /= std::pow(10.0, i % 5);
        }
      const double got = cRadius(a);
      ASSERT_TRUE(std::isfinite(got)) << "n = " << n << " trial " << trial;
      worst = std::max(worst, std::abs(got - ref) / ref);
      worst_kind[trial % 4] = std::max(worst_kind[trial % 4], std::abs(got - ref) / ref);
      ++count;
    }
  std::printf("[ eig ] %d random matrices n = 1..16: max relative |rho_C - rho_Eigen| = %.3g\n",
              count, worst);
  std::printf("[ eig ] by kind (plain, x1e6, badly scaled, Hessenberg): %.3g %.3g %.3g %.3g\n",
              worst_kind[0], worst_kind[1], worst_kind[2], worst_kind[3]);
  EXPECT_LT(worst, 1e-10);
}

TEST(SpectralRadius, KnownEigenvalues) {
  // Rotation by 0.3 rad scaled by 0.97: |z| = 0.97, a complex pair.
  Eigen::MatrixXd r(2, 2);
  r << std::cos(0.3), -std::sin(0.3), std::sin(0.3), std::cos(0.3);
  EXPECT_NEAR(cRadius(0.97 * r), 0.97, 1e-15);
  // Similarity of diag(0.999, -0.5, 0.2 ± 0.9i, 0, 1e-3) by a random well-conditioned matrix.
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(6, 6);
  d(0, 0) = 0.999, d(1, 1) = -0.5, d(2, 2) = 0.2, d(2, 3) = 0.9, d(3, 2) = -0.9, d(3, 3) = 0.2;
  d(5, 5) = 1e-3;
  Eigen::MatrixXd t = Eigen::MatrixXd::Identity(6, 6);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ud(-0.3, 0.3);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) t(i, j) += ud(rng);
  const Eigen::MatrixXd a = t * d * t.inverse();
  EXPECT_NEAR(cRadius(a), 0.999, 1e-12);
  d(0, 0) = 0.5;
  EXPECT_NEAR(cRadius(t * d * t.inverse()), std::hypot(0.2, 0.9), 1e-12);
  // Companion matrix of (z - 0.9)(z - 0.5)(z + 0.7)(z - 1.001): radius 1.001 (unstable).
  const double c[4] = {
      -(0.9 + 0.5 - 0.7 + 1.001),
      0.9 * 0.5 - 0.9 * 0.7 + 0.9 * 1.001 - 0.5 * 0.7 + 0.5 * 1.001 - 0.7 * 1.001,
      -(0.9 * 0.5 * -0.7 + 0.9 * 0.5 * 1.001 - 0.9 * 0.7 * 1.001 - 0.5 * 0.7 * 1.001),
      0.9 * 0.5 * -0.7 * 1.001};
  Eigen::MatrixXd comp = Eigen::MatrixXd::Zero(4, 4);
  for (int j = 0; j < 4; ++j) comp(0, j) = -c[j];
  for (int i = 1; i < 4; ++i) comp(i, i - 1) = 1;
  EXPECT_NEAR(cRadius(comp), 1.001, 1e-12);
  // A defective eigenvalue 0.5 of multiplicity 4 (Jordan block): radius to ~eps^(1/4).
  Eigen::MatrixXd j = 0.5 * Eigen::MatrixXd::Identity(4, 4);
  for (int i = 0; i + 1 < 4; ++i) j(i, i + 1) = 1;
  EXPECT_NEAR(cRadius(t.topLeftCorner(4, 4) * j * t.topLeftCorner(4, 4).inverse()), 0.5, 1e-3);
  // Zero, identity, triangular.
  EXPECT_EQ(cRadius(Eigen::MatrixXd::Zero(5, 5)), 0.0);
  EXPECT_NEAR(cRadius(Eigen::MatrixXd::Identity(16, 16)), 1.0, 1e-15);
  Eigen::MatrixXd up = Eigen::MatrixXd::Zero(3, 3);
  up << 0.1, 5, 7, 0, -0.95, 3, 0, 0, 0.3;
  EXPECT_NEAR(cRadius(up), 0.95, 1e-14);
}

TEST(SpectralRadius, RefusesWhatItCannotJudge) {
  int s = 0;
  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(3, 3);
  a(1, 2) = NAN;
  EXPECT_TRUE(std::isnan(cRadius(a, &s)));
  EXPECT_EQ(s, TRAS_E_NONFINITE);
  double rho = 0, m[1] = {1};
  EXPECT_EQ(tras_spectral_radius(0, m, &rho, nullptr, nullptr), TRAS_E_SIZE);
  EXPECT_EQ(tras_spectral_radius(TRAS_EIG_MAX + 1, m, &rho, nullptr, nullptr), TRAS_E_SIZE);
}

// The closed-loop matrix is what the linear, unsaturated step does on the design model.
TEST(ClosedLoop, MatrixMatchesTheStepOnTheDesignModel) {
  tras_dilqrc_gains g;
  std::memset(&g, 0, sizeof g);
  g.nx = 3, g.nu = 1, g.ny = 2;
  const double Ad[3][3] = {{1, 0.01, 0}, {-0.02, 0.97, 0.05}, {0, 0, 0.9}};
  const double Bd[3] = {0.0, 0.001, 0.08};
  const double Cd[2][3] = {{1, 0, 0}, {0, 0, 1}};
  const double K[3] = {2.0, 0.5, 0.1}, F[3][3] = {{0.8, 0.01, 0}, {-0.1, 0.9, 0.04}, {0, 0, 0.7}};
  const double Gu[3] = {0.0, 0.001, 0.07}, Gy[3][2] = {{0.2, 0}, {0.3, 0.01}, {0, 0.2}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) g.Ad[i][j] = Ad[i][j], g.F[i][j] = F[i][j];
    g.Bd[i][0] = Bd[i], g.Gu[i][0] = Gu[i], g.K[0][i] = K[i];
    for (int k = 0; k < 2; ++k) g.Gy[i][k] = Gy[i][k], g.Cd[k][i] = Cd[k][i];
  }
  g.Ke[0][0] = 1.5, g.Kb = 1, g.Ts = 0.01, g.u_min[0] = -1e9, g.u_max[0] = 1e9;
  g.tracked[0] = 0;
  double m[TRAS_EIG_MAX * TRAS_EIG_MAX];
  int n = 0;
  tras_dilqrc_closed_loop(&g, m, &n);
  ASSERT_EQ(n, 7);
  tras_dilqrc c;
  ASSERT_EQ(tras_dilqrc_init(&c, &g), TRAS_OK);
  double x[3] = {0.1, -0.2, 0.05}, z[7] = {0.1, -0.2, 0.05, 0, 0, 0, 0};
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    double y[2], r[1] = {0}, xn[3], zn[7];
    for (int i = 0; i < 2; ++i) y[i] = Cd[i][0] * x[0] + Cd[i][1] * x[1] + Cd[i][2] * x[2];
    tras_dilqrc_output o;
    ASSERT_EQ(tras_dilqrc_step(&c, y, r, &o), TRAS_OK);
    for (int i = 0; i < 3; ++i)
      xn[i] = Ad[i][0] * x[0] + Ad[i][1] * x[1] + Ad[i][2] * x[2] + Bd[i] * o.u_sat[0];
    for (int i = 0; i < 7; ++i) {
      zn[i] = 0;
      for (int j = 0; j < 7; ++j) zn[i] += m[i * 7 + j] * z[j];
    }
    std::memcpy(x, xn, sizeof x);
    std::memcpy(z, zn, sizeof z);
    for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(x[i] - z[i]));
    worst = std::max(worst, std::abs(c.xa[0] - z[3]));
    for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(c.xhat[i] - z[4 + i]));
  }
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
