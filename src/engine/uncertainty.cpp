#include "engine/uncertainty.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include "config/uncertainty_file.hpp"
#include "control/eig.hpp"
#include "util/error.hpp"

namespace tras::engine {
namespace {

/// splitmix64: a small portable stream (std:: distributions differ between libraries).
class Stream {
 public:
  Stream(std::uint64_t seed, std::uint64_t m) : s_(seed * 0x9e3779b97f4a7c15ULL ^ (m + 1)) {
    for (int i = 0; i < 4; ++i) next();
  }
  std::uint64_t next() {
    std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  ///< [0, 1)
  double normal() {
    const double u1 = 1.0 - uniform(), u2 = uniform();  // u1 in (0, 1]
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t s_;
};

/// Draws model m: the values to set, per scenario model (relative ones need its nominal).
struct RawDraw {
  std::vector<double> uniform01;  ///< per uniform parameter
  std::vector<double> z;          ///< standard normal, per normal parameter
};

RawDraw raw(const config::Uncertainty& u, std::size_t m) {
  Stream st(u.seed, m);
  RawDraw r;
  for (std::size_t i = 0; i < u.parameters.size(); ++i) r.uniform01.push_back(st.uniform());
  for (std::size_t i = 0; i < u.normal.names.size(); ++i) r.z.push_back(st.normal());
  return r;
}

Eigen::MatrixXd cholesky(const config::CampaignFile& c) {
  const auto& cov = c.uncertainty.normal.covariance;
  const auto k = static_cast<Eigen::Index>(cov.size());
  Eigen::MatrixXd S(k, k);
  for (Eigen::Index i = 0; i < k; ++i)
    for (Eigen::Index j = 0; j < k; ++j) S(i, j) = cov[i][j];
  const Eigen::LLT<Eigen::MatrixXd> llt(S);
  if (llt.info() == Eigen::Success) return llt.matrixL();
  if (c.uncertainty.normal.file.empty())
    throw InputError(c.file, "uncertainty.normal.covariance",
                     "expected a positive definite matrix");
  // An uncertainty file's covariance may be only semi-definite (its reader checked that): a
  // square-root factor from the symmetric eigendecomposition, V·sqrt(max(Λ, 0)).
  const control::SymmetricEigen es = control::eigSymmetricFull(S);
  return es.vectors * es.values.cwiseMax(0.0).cwiseSqrt().asDiagonal();
}

/// The values of draw m on one scenario's model.
std::vector<std::pair<std::string, double>> valuesOn(const config::CampaignFile& c,
                                                     const config::Scenario& s, const RawDraw& d,
                                                     const Eigen::MatrixXd& L) {
  const config::Uncertainty& u = c.uncertainty;
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t i = 0; i < u.parameters.size(); ++i) {
    const config::UncertainParameter& p = u.parameters[i];
    if (p.name == "delay_samples") {
      const double n = p.upper - p.lower + 1;
      out.emplace_back(p.name, p.lower + std::min(std::floor(d.uniform01[i] * n), n - 1));
      continue;
    }
    const double f = p.lower + (p.upper - p.lower) * d.uniform01[i];
    out.emplace_back(p.name, p.relative ? f * config::parameterValue(s.model.model, p.name) : f);
  }
  const auto k = static_cast<Eigen::Index>(u.normal.names.size());
  if (k > 0) {
    Eigen::VectorXd z(k), mean(k);
    for (Eigen::Index i = 0; i < k; ++i) {
      z[i] = d.z[static_cast<std::size_t>(i)];
      const std::string& name = u.normal.names[static_cast<std::size_t>(i)];
      mean[i] = u.normal.mean.empty() ? config::parameterValue(s.model.model, name)
                                      : u.normal.mean[static_cast<std::size_t>(i)];
    }
    const Eigen::VectorXd x = mean + L * z;
    for (Eigen::Index i = 0; i < k; ++i)
      out.emplace_back(u.normal.names[static_cast<std::size_t>(i)], x[i]);
  }
  return out;
}

}  // namespace

std::vector<ModelDraw> drawModels(const config::CampaignFile& c) {
  const Eigen::MatrixXd L = c.uncertainty.normal.names.empty() ? Eigen::MatrixXd() : cholesky(c);
  std::vector<ModelDraw> out;
  for (std::size_t m = 0; m < c.uncertainty.models; ++m) {
    ModelDraw d;
    d.values = valuesOn(c, c.scenarios.front().scenario, raw(c.uncertainty, m), L);
    for (std::size_t i = 0; i < c.uncertainty.parameters.size(); ++i)
      if (c.uncertainty.parameters[i].relative)
        d.values[i].second /=
            config::parameterValue(c.scenarios.front().scenario.model.model, d.values[i].first);
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<config::Scenario> sampledScenarios(const config::CampaignFile& c, std::size_t m) {
  const Eigen::MatrixXd L = c.uncertainty.normal.names.empty() ? Eigen::MatrixXd() : cholesky(c);
  const RawDraw d = raw(c.uncertainty, m);
  std::vector<config::Scenario> out;
  for (const auto& cs : c.scenarios) {
    config::Scenario s = cs.scenario;
    config::UncertaintyFile maps;  // rotor speed maps (from an uncertainty file)
    std::vector<double> map_values;
    for (const auto& [name, v] : valuesOn(c, cs.scenario, d, L)) {
      if (name == "delay_samples")
        s.closed.delay_samples = static_cast<int>(v);
      else if (config::isSpeedMap(name))
        maps.parameters.push_back(name), map_values.push_back(v);
      else
        config::setParameterValue(s.model.model, name, v);
    }
    if (!maps.parameters.empty()) {
      maps.model_path = c.uncertainty.normal.file;
      s.model.model = config::sampledModel(s.model.model, maps, map_values);
    }
    out.push_back(std::move(s));
  }
  return out;
}

double aggregateModels(std::vector<double> costs, config::Uncertainty::Aggregate a, double level) {
  if (costs.empty()) return 0;
  switch (a) {
    case config::Uncertainty::Aggregate::Mean: {
      double s = 0;
      for (double v : costs) s += v;
      return s / static_cast<double>(costs.size());
    }
    case config::Uncertainty::Aggregate::Worst:
      return *std::max_element(costs.begin(), costs.end());
    default: {
      const auto n = static_cast<double>(costs.size());
      const auto k =
          static_cast<std::size_t>(std::clamp(std::ceil((1.0 - level) * n - 1e-9), 1.0, n));
      std::sort(costs.begin(), costs.end(), std::greater<>());
      double s = 0;
      for (std::size_t i = 0; i < k; ++i) s += costs[i];
      return s / static_cast<double>(k);
    }
  }
}

}  // namespace tras::engine
