#include "engine/loop_analysis.hpp"

#include <Eigen/Core>
#include <algorithm>

#include "control/analysis.hpp"
#include "control/c2d.hpp"
#include "control/eig.hpp"
#include "model/linear.hpp"
#include "model/trim.hpp"

namespace tras::engine {
namespace {

std::vector<std::complex<double>> eigs(const Eigen::MatrixXd& A) {
  const Eigen::VectorXcd e = control::eig(A);
  return {e.data(), e.data() + e.size()};
}

double spectralRadius(const std::vector<std::complex<double>>& z) {
  double r = 0;
  for (const auto& v : z) r = std::max(r, std::abs(v));
  return r;
}

LoopAnalysis loop(const std::string& name, const Eigen::MatrixXd& continuous,
                  const Eigen::MatrixXd& sampled) {
  LoopAnalysis a;
  a.name = name;
  a.eig_continuous = eigs(continuous);
  a.eig_sampled = eigs(sampled);
  a.spectral_radius = spectralRadius(a.eig_sampled);
  return a;
}

}  // namespace

std::vector<LoopAnalysis> analyzeLoops(const BuiltController& b) {
  std::vector<LoopAnalysis> out;
  if (b.coupled) out.push_back(loop("coupled", b.coupled->closed_loop.A, b.coupled->sampled.A));
  for (std::size_t p = 0; p < b.designs.size(); ++p) {
    const control::PlaneDesign& pd = b.designs[p];
    LoopAnalysis a = loop(p == 0 ? "horizontal" : "vertical", pd.closed_loop.A, pd.sampled.A);
    const control::PlaneAnalysis pa = control::analyzePlane(pd);
    a.has_margins = true;
    a.gain_margin_db = pa.margins_sampled.gain_margin_db;
    a.gm_frequency = pa.margins_sampled.gm_frequency;
    a.phase_margin_deg = pa.margins_sampled.phase_margin_deg;
    a.pm_frequency = pa.margins_sampled.pm_frequency;
    a.gain_margin_db_continuous = pa.margins.gain_margin_db;
    a.phase_margin_deg_continuous = pa.margins.phase_margin_deg;
    out.push_back(std::move(a));
  }
  return out;
}

std::vector<LoopAnalysis> analyzeSampledLoops(const BuiltController& b, const std::string& only) {
  std::vector<LoopAnalysis> out;
  if (b.coupled) {
    LoopAnalysis a;
    a.name = "coupled";
    a.eig_sampled = eigs(b.coupled->sampled.A);
    a.spectral_radius = spectralRadius(a.eig_sampled);
    out.push_back(std::move(a));
  }
  for (std::size_t p = 0; p < b.designs.size(); ++p) {
    const control::PlaneDesign& pd = b.designs[p];
    LoopAnalysis a;
    a.name = p == 0 ? "horizontal" : "vertical";
    if (!only.empty() && a.name != only) continue;
    a.eig_sampled = eigs(pd.sampled.A);
    a.spectral_radius = spectralRadius(a.eig_sampled);
    const control::Margins m =
        control::margin(pd.sampled_loop.A, pd.sampled_loop.B, pd.sampled_loop.C, pd.sampled_loop.D,
                        pd.sampled_loop.Ts);
    a.has_margins = true;
    a.gain_margin_db = m.gain_margin_db, a.gm_frequency = m.gm_frequency;
    a.phase_margin_deg = m.phase_margin_deg, a.pm_frequency = m.pm_frequency;
    out.push_back(std::move(a));
  }
  return out;
}

Eigen::MatrixXd ccpidcClosedLoop(const runtime::CcpidcGains& g, const Eigen::MatrixXd& Ad,
                                 const Eigen::MatrixXd& Bd, const Eigen::MatrixXd& C) {
  const runtime::PidTerm* terms[4] = {&g.h_to_uh, &g.v_to_uv, &g.h_to_uv, &g.v_to_uh};
  constexpr int in[4] = {0, 1, 0, 1}, to[4] = {0, 1, 1, 0};
  const int nx = static_cast<int>(Ad.rows());
  const int n = nx + 8;
  Eigen::MatrixXd M(n, n);
  for (int col = 0; col < n; ++col) {
    const Eigen::VectorXd z = Eigen::VectorXd::Unit(n, col);
    const Eigen::VectorXd x = z.head(nx);
    const Eigen::Vector2d y = C * x;
    const Eigen::Vector2d e = -y, xd = -y;  // r = 0: error and -measurement coincide
    Eigen::Vector2d u = z.segment(nx, 2), integrand = Eigen::Vector2d::Zero();
    Eigen::VectorXd next(n);
    for (int p = 0; p < 4; ++p) {
      const runtime::PidTerm& t = *terms[p];
      const double dn =
          (t.tf * z[nx + 2 + p] + t.kd * (xd[in[p]] - z[nx + 6 + in[p]])) / (t.tf + g.Ts);
      next[nx + 2 + p] = dn;
      u[to[p]] += t.kp * e[in[p]] + dn;
      integrand[to[p]] += t.ki * e[in[p]];
    }
    next.head(nx) = Ad * x + Bd * u;
    next.segment(nx, 2) = z.segment(nx, 2) + g.Ts * integrand;
    next.segment(nx + 6, 2) = xd;
    M.col(col) = next;
  }
  return M;
}

LoopAnalysis analyzeCcpidc(const runtime::CcpidcGains& g, const config::AnyModel& model) {
  Eigen::MatrixXd A, B, C;
  std::visit(
      [&](const auto& m) {
        const model::TrimPoint t = model::trim(m, 0.0, 0.0);
        const model::Linearization L = model::linearize(m, t.x, t.u);
        A = L.A, B = L.B, C = L.C.topRows(2);
      },
      model);
  const control::DiscreteStateSpace d =
      control::c2d(A, B, C, Eigen::MatrixXd::Zero(2, 2), g.Ts, control::Method::Zoh);
  LoopAnalysis a;
  a.name = "ccpidc";
  a.eig_sampled = eigs(ccpidcClosedLoop(g, d.A, d.B, C));
  a.spectral_radius = spectralRadius(a.eig_sampled);
  return a;
}

}  // namespace tras::engine
