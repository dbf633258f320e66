// Pole placement and observer gains against GNU Octave (tests/oracle/gen_place_c2d.m).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <string>

#include "control/eig.hpp"
#include "control/place.hpp"
#include "oracle.hpp"

namespace {

namespace orc = tras::control::oracle;

using cd = std::complex<double>;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using tras::control::DesignError;

double relDiff(const MatrixXd& a, const MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), std::numeric_limits<double>::min());
}

/// max_i min_j |a_i − b_j| / |b_j| over a greedy one-to-one matching.
double poleSetError(const VectorXcd& a, const VectorXcd& b) {
  std::vector<bool> used(b.size(), false);
  double e = 0.0;
  for (int i = 0; i < a.size(); ++i) {
    int best = -1;
    double bd = std::numeric_limits<double>::infinity();
    for (int j = 0; j < b.size(); ++j) {
      if (used[j]) continue;
      const double d = std::abs(a[i] - b[j]);
      if (d < bd) {
        bd = d;
        best = j;
      }
    }
    used[best] = true;
    e = std::max(e, bd / std::max(std::abs(b[best]), 1e-300));
  }
  return e;
}

VectorXcd col(const Eigen::MatrixXcd& M) {
  return Eigen::Map<const VectorXcd>(M.data(), M.size());
}

const MatrixXd kAh = (MatrixXd(3, 3) << 0, 37.27, 0, 0, -0.22, 0.195, 0, 0, -5.68).finished();
const MatrixXd kBp = (MatrixXd(3, 1) << 0, 0, 1).finished();
const MatrixXd kCp = (MatrixXd(1, 3) << 1, 0, 0).finished();

TEST(Place, PaperPlanesMatchOctave) {
  const orc::File& o = orc::placeC2d();
  double worst = 0.0;
  for (int i = 0; i < o.count("paper_place_count"); ++i) {
    const std::string pre = "paper_place_" + std::to_string(i) + "_";
    const auto r = tras::control::place(o.at(pre + "A"), o.at(pre + "B"), col(o.cplx(pre + "p")));
    const double e = relDiff(r.K, o.at(pre + "K"));
    worst = std::max(worst, e);
    EXPECT_LE(e, 1e-8) << pre;
    EXPECT_LE(r.max_rel_pole_error, 1e-9) << pre;
  }
  std::cout << "[oracle] paper planes: max rel K error " << worst << "\n";
}

TEST(Place, PaperObserversMatchOctave) {
  const orc::File& o = orc::placeC2d();
  double worst = 0.0;
  for (int i = 0; i < o.count("paper_obs_count"); ++i) {
    const std::string pre = "paper_obs_" + std::to_string(i) + "_";
    const MatrixXd& A = o.at(pre + "A");
    const MatrixXd& C = o.at(pre + "C");
    const VectorXcd p =
        tras::control::scaledEigenvalues(A - kBp * o.at(pre + "Kc"), o.at(pre + "factor")(0, 0));
    EXPECT_LE(poleSetError(p, col(o.cplx(pre + "p"))), 1e-12) << pre;
    const auto r = tras::control::observerGain(A, C, p);
    const double e = relDiff(r.L, o.at(pre + "L"));
    worst = std::max(worst, e);
    EXPECT_LE(e, 1e-8) << pre;
    EXPECT_LE(r.max_rel_pole_error, 1e-10) << pre;
    EXPECT_EQ(r.L.rows(), 3);
    EXPECT_EQ(r.L.cols(), 1);
  }
  std::cout << "[oracle] paper observers: max rel L error " << worst << "\n";
}

TEST(Place, RandomSystemsMatchOctave) {
  const orc::File& o = orc::placeC2d();
  double worst_k = 0.0, worst_p = 0.0, worst_p_octave = 0.0;
  int single = 0, multi = 0;
  for (int i = 0; i < o.count("rand_place_count"); ++i) {
    const std::string pre = "rand_place_" + std::to_string(i) + "_";
    const MatrixXd& A = o.at(pre + "A");
    const MatrixXd& B = o.at(pre + "B");
    const VectorXcd p = col(o.cplx(pre + "p"));
    const auto r = tras::control::place(A, B, p);
    // Closed-loop poles recomputed independently of the routine's own report.
    const double ep = poleSetError(tras::control::eig(A - B * r.K), p);
    const double ep_octave = poleSetError(col(o.cplx(pre + "eig")), p);
    worst_p = std::max(worst_p, ep);
    worst_p_octave = std::max(worst_p_octave, ep_octave);
    EXPECT_NEAR(r.max_rel_pole_error, ep, 1e-9) << pre;
    if (B.cols() == 1) {
      // The gain is unique; the achievable pole accuracy is set by the problem's conditioning.
      EXPECT_LE(ep, std::max(1e-8, 10.0 * ep_octave)) << pre;
      ++single;
      const double ek = relDiff(r.K, o.at(pre + "K"));
      worst_k = std::max(worst_k, ek);
      EXPECT_LE(ek, 1e-8) << pre;
    } else {
      ++multi;
      EXPECT_LE(ep, 1e-8) << pre;  // KNV: well-conditioned eigenvectors
    }
  }
  EXPECT_GE(single + multi, 20);
  EXPECT_GT(multi, 0);
  std::cout << "[oracle] random: " << single << " single-input (max rel K error " << worst_k
            << "), " << multi << " two-input; max rel pole error " << worst_p << " (Octave's own "
            << worst_p_octave << ")\n";
}

TEST(Place, RepeatedPoleWithTwoInputs) {
  MatrixXd A(4, 4);
  A << 0, 1, 0, 0, -2, -0.3, 1, 0, 0, 0, 0, 1, 0.5, 0, -3, -0.1;
  MatrixXd B(4, 2);
  B << 0, 0, 1, 0, 0, 0, 0, 1;
  VectorXcd p(4);
  p << -2.0, -2.0, cd(-1, 1), cd(-1, -1);
  const auto r = tras::control::place(A, B, p);
  EXPECT_LE(r.max_rel_pole_error, 1e-8);
  VectorXcd p3(4);
  p3 << -2.0, -2.0, -2.0, -1.0;
  EXPECT_THROW(tras::control::place(A, B, p3), DesignError);
}

TEST(Place, FullInputMatrixAndLargerSystem) {
  MatrixXd A(3, 3);
  A << 1, 2, 0, 0, 3, 1, -1, 0, 2;
  VectorXcd p(3);
  p << cd(-1, 2), cd(-1, -2), -4.0;
  const auto r = tras::control::place(A, MatrixXd::Identity(3, 3), p);
  EXPECT_LE(r.max_rel_pole_error, 1e-12);

  // 16 states, 2 inputs (the largest design size expected here).
  std::srand(7);
  MatrixXd A16 = MatrixXd::Random(16, 16);
  MatrixXd B16 = MatrixXd::Random(16, 2);
  VectorXcd p16(16);
  for (int k = 0; k < 8; ++k) {
    p16[2 * k] = cd(-1.0 - 0.25 * k, 0.5 + 0.2 * k);
    p16[2 * k + 1] = std::conj(p16[2 * k]);
  }
  const auto r16 = tras::control::place(A16, B16, p16);
  EXPECT_LE(r16.max_rel_pole_error, 1e-6);
}

TEST(Place, ScaledPoles) {
  const MatrixXd K = (MatrixXd(1, 3) << 23.9444, 329.3318, 6.9968).finished();
  const VectorXcd p = tras::control::scaledEigenvalues(kAh - kBp * K, 5.0);
  ASSERT_EQ(p.size(), 3);
  int complex_count = 0;
  for (int i = 0; i < 3; ++i) {
    if (p[i].imag() == 0.0) continue;
    ++complex_count;
    bool has_exact_conj = false;
    for (int j = 0; j < 3; ++j) has_exact_conj |= (p[j] == std::conj(p[i]));
    EXPECT_TRUE(has_exact_conj);
  }
  EXPECT_EQ(complex_count, 2);
  VectorXcd e(2);
  e << cd(-1, 2), cd(-1, -2);
  const VectorXcd s = tras::control::scaledPoles(e, 0.25);
  EXPECT_EQ(s[0], cd(-0.25, 0.5));
  EXPECT_EQ(s[1], cd(-0.25, -0.5));
  EXPECT_THROW(tras::control::scaledPoles(e, 0.0), DesignError);
  EXPECT_THROW(tras::control::scaledPoles(e, std::nan("")), DesignError);
}

TEST(Place, NumericallyRepeatedScaledPoles) {
  // Companion matrix of (s+2)²(s+3): eig() splits the double root into a ~1e-7 complex pair.
  MatrixXd M(3, 3);
  M << 0, 1, 0, 0, 0, 1, -12, -16, -7;
  for (const double f : {5.0, 0.25, 1.0}) {
    const VectorXcd p = tras::control::scaledEigenvalues(M, f);
    const auto r = tras::control::observerGain(kAh, kCp, p);
    // Characteristic polynomial of A − L C must be (s + 2f)²(s + 3f).
    const MatrixXd F = kAh - r.L * kCp;
    const double c2 = -F.trace();
    const double c1 = F(0, 0) * F(1, 1) - F(0, 1) * F(1, 0) + F(0, 0) * F(2, 2) -
                      F(0, 2) * F(2, 0) + F(1, 1) * F(2, 2) - F(1, 2) * F(2, 1);
    const double c0 = -F.determinant();
    EXPECT_NEAR(c2, 7.0 * f, 1e-8 * 7.0 * f) << f;
    EXPECT_NEAR(c1, 16.0 * f * f, 1e-8 * 16.0 * f * f) << f;
    EXPECT_NEAR(c0, 12.0 * f * f * f, 1e-8 * 12.0 * f * f * f) << f;
    EXPECT_LE(r.max_rel_pole_error, 1e-5) << f;
  }
}

TEST(Place, Refusals) {
  using tras::control::observerGain;
  using tras::control::place;
  VectorXcd p(3);
  p << -1.0, -2.0, -3.0;
  MatrixXd bad = kAh;
  bad(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(place(bad, kBp, p), DesignError);  // non-finite
  MatrixXd Binf = kBp;
  Binf(2, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(place(kAh, Binf, p), DesignError);
  EXPECT_THROW(place(MatrixXd::Ones(3, 2), kBp, p), DesignError);            // non-square A
  EXPECT_THROW(place(kAh, MatrixXd::Ones(2, 1), p), DesignError);            // B rows != n
  EXPECT_THROW(place(kAh, kBp, VectorXcd::Constant(2, -1.0)), DesignError);  // pole count
  VectorXcd unpaired(3);
  unpaired << cd(-1, 1), cd(-1, -1.5), -3.0;
  EXPECT_THROW(place(kAh, kBp, unpaired), DesignError);  // not conjugate pairs
  VectorXcd repeated(3);
  repeated << -2.0, -2.0, -3.0;
  EXPECT_THROW(place(kAh, kBp, repeated), DesignError);  // multiplicity 2 > rank(B) = 1
  VectorXcd nonfinite_pole(3);
  nonfinite_pole << -2.0, std::numeric_limits<double>::infinity(), -3.0;
  EXPECT_THROW(place(kAh, kBp, nonfinite_pole), DesignError);
  const MatrixXd Au = Eigen::Vector3d(-1.0, -2.0, -3.0).asDiagonal();
  const MatrixXd Bu = (MatrixXd(3, 1) << 1, 1, 0).finished();
  EXPECT_THROW(place(Au, Bu, p), DesignError);  // uncontrollable
  const MatrixXd Brank = (MatrixXd(3, 2) << 0, 0, 1, 2, 1, 2).finished();
  EXPECT_THROW(place(kAh, Brank, p), DesignError);  // B without full column rank
  // Observer side: unobservable pair, mismatched C.
  const MatrixXd Cu = (MatrixXd(1, 3) << 1, 1, 0).finished();
  EXPECT_THROW(observerGain(Au, Cu, p), DesignError);
  EXPECT_THROW(observerGain(kAh, MatrixXd::Ones(1, 2), p), DesignError);
  try {
    place(Au, Bu, p);
  } catch (const DesignError& e) {
    EXPECT_NE(std::string(e.what()).find("not controllable"), std::string::npos) << e.what();
  }
  try {
    observerGain(Au, Cu, p);
  } catch (const DesignError& e) {
    EXPECT_NE(std::string(e.what()).find("not observable"), std::string::npos) << e.what();
  }
  // The paper's horizontal plane is observable from the azimuth.
  EXPECT_NO_THROW(observerGain(kAh, kCp, p));
}

}  // namespace
