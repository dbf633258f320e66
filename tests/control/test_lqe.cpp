// Kalman gains (lqe, dlqe / kalman predictor) against Octave.
#include "control/lqe.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <limits>
#include <string>

#include "control/eig.hpp"
#include "oracle.hpp"

namespace tc = tras::control;
namespace orc = tras::control::oracle;
using Eigen::MatrixXd;

TEST(Lqe, ContinuousMatchesOctave) {
  const orc::File& o = orc::riccati();
  const auto names = o.cases("lqe");
  ASSERT_GE(names.size(), 10u);
  double worst = 0.0;
  for (const auto& c : names) {
    SCOPED_TRACE(c);
    const auto r = tc::lqe(o.at(c + "/A"), o.at(c + "/G"), o.at(c + "/C"), o.at(c + "/Qn"),
                           o.at(c + "/Rn"), o.getOr(c + "/N"));
    const double dl = orc::relDiff(r.L, o.at(c + "/L"));
    const double dp = orc::relDiff(r.P, o.at(c + "/P"));
    EXPECT_LE(dl, orc::kTol);
    EXPECT_LE(dp, orc::kTol);
    EXPECT_LE(orc::eigenDiff(r.poles, orc::complexOf(o.at(c + "/e"))), orc::kTol);
    const auto A = o.at(c + "/A"), C = o.at(c + "/C");
    const Eigen::VectorXcd ev = tras::control::eig(A - r.L * C);
    EXPECT_LE(orc::eigenDiff(r.poles, ev), 1e-10);
    for (const auto& z : r.poles) EXPECT_LT(z.real(), 0.0);
    worst = std::max({worst, dl, dp});
  }
  std::cout << "lqe: " << names.size() << " cases, max rel diff " << worst << "\n";
}

TEST(Lqe, DiscreteMatchesOctave) {
  const orc::File& o = orc::riccati();
  const auto names = o.cases("dlqe");
  ASSERT_GE(names.size(), 10u);
  double worst = 0.0;
  for (const auto& c : names) {
    SCOPED_TRACE(c);
    const auto r = tc::dlqe(o.at(c + "/A"), o.at(c + "/G"), o.at(c + "/C"), o.at(c + "/Qn"),
                            o.at(c + "/Rn"), o.getOr(c + "/N"));
    for (const char* k : {"L", "M", "P", "Z"}) {
      const MatrixXd& ours = *k == 'L' ? r.L : *k == 'M' ? r.M : *k == 'P' ? r.P : r.Z;
      const double d = orc::relDiff(ours, o.at(c + "/" + k));
      EXPECT_LE(d, orc::kTol) << k;
      worst = std::max(worst, d);
    }
    EXPECT_LE(orc::eigenDiff(r.poles, orc::complexOf(o.at(c + "/e"))), orc::kTol);
    for (const auto& z : r.poles) EXPECT_LT(std::abs(z), 1.0);
  }
  std::cout << "dlqe: " << names.size() << " cases, max rel diff " << worst << "\n";
}

TEST(Lqe, EmptyGMeansIdentity) {
  const orc::File& o = orc::riccati();
  const MatrixXd A = o.at("lqe/h_statenoise/A"), C = o.at("lqe/h_statenoise/C");
  const MatrixXd Qn = o.at("lqe/h_statenoise/Qn"), Rn = o.at("lqe/h_statenoise/Rn");
  const auto a = tc::lqe(A, MatrixXd(), C, Qn, Rn);
  const auto b = tc::lqe(A, MatrixXd::Identity(3, 3), C, Qn, Rn);
  EXPECT_LE(orc::relDiff(a.L, b.L), 1e-15);
}

TEST(Lqe, Errors) {
  const orc::File& o = orc::riccati();
  const MatrixXd A = o.at("lqe/h_inputnoise/A"), G = o.at("lqe/h_inputnoise/G");
  const MatrixXd C = o.at("lqe/h_inputnoise/C");
  const MatrixXd one = MatrixXd::Ones(1, 1);
  EXPECT_THROW(tc::lqe(A, G, C, MatrixXd::Identity(2, 2), one), tc::DesignError);  // Qn size
  EXPECT_THROW(tc::lqe(A, G, MatrixXd::Ones(1, 2), one, one), tc::DesignError);    // C size
  EXPECT_THROW(tc::lqe(A, G, C, one, MatrixXd::Zero(1, 1)), tc::DesignError);      // Rn singular
  EXPECT_THROW(tc::dlqe(A, G, C, one, -one), tc::DesignError);
  // Undetectable: measuring only the heading rate leaves the integrating angle mode unobservable.
  const MatrixXd Crate = (MatrixXd(1, 3) << 0, 1, 0).finished();
  EXPECT_THROW(tc::lqe(A, G, Crate, one, one), tc::DesignError);
  MatrixXd bad = A;
  bad(0, 0) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(tc::lqe(bad, G, C, one, one), tc::DesignError);
}
