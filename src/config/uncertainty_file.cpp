#include "config/uncertainty_file.hpp"

#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "config/node.hpp"
#include "control/eig.hpp"
#include "util/error.hpp"
#include "util/format.hpp"

namespace tras::config {
namespace {

constexpr const char* kFormat = "tras-uncertainty/1";

/// The characteristic maps a file may name: rotor (0 tail, 1 main), scale (true) or offset.
struct MapName {
  const char* name;
  int rotor;
  bool scale;
};
constexpr MapName kMaps[] = {{"tail.speed_scale", 0, true},
                             {"tail.speed_offset", 0, false},
                             {"main.speed_scale", 1, true},
                             {"main.speed_offset", 1, false}};

const MapName* findMap(const std::string& name) {
  for (const auto& m : kMaps)
    if (name == m.name) return &m;
  return nullptr;
}

bool isModelKey(const std::string& kind, const std::string& name) {
  for (const auto& p : parameterInfo(kind))
    if (name == p.key) return true;
  return false;
}

std::string g17(double v) {
  return util::format("%.17g", v);
}

std::string row(const double* v, std::size_t n) {
  std::string s = "[";
  for (std::size_t i = 0; i < n; ++i) s += (i ? ", " : "") + g17(v[i]);
  return s + "]";
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '\n') {
      out += "\\n";
      continue;
    }
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}

std::vector<double> numbersOfLength(const Node& n, std::size_t len, const char* what) {
  const std::vector<double> v = n.numbers();
  if (v.size() != len)
    n.fail("expected " + std::to_string(len) + " " + what + " (one per parameter), got " +
           std::to_string(v.size()));
  return v;
}

UncertaintyFile load(const Node& root) {
  root.allowOnly({"format", "model", "method", "description", "parameters", "nominal", "covariance",
                  "samples"});
  const std::string fmt = root["format"].string();
  if (fmt != kFormat)
    root["format"].fail(std::string("expected '") + kFormat + "', got '" + fmt + "'");
  UncertaintyFile u;
  u.model = root["model"].string();
  if (u.model.empty()) root["model"].fail("expected the nominal model file's path");
  u.model_path = resolvePath(root.file(), u.model);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(u.model_path, ec))
    root["model"].fail("expected an existing model file, '" + u.model_path + "' is not one");
  const LoadedModel nominal_model = loadModelFile(u.model_path);
  u.method = root["method"].string();
  if (u.method.empty()) root["method"].fail("expected how the spread was estimated");
  if (root.has("description")) u.description = root["description"].string();

  const Node params = root["parameters"];
  if (!params.isSequence() || params.size() == 0)
    params.fail("expected a non-empty sequence of parameter names");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < params.size(); ++i) {
    const Node p = params.at(i);
    const std::string name = p.string();
    if (!isModelKey(nominal_model.kind(), name) && !findMap(name))
      p.fail("expected a parameter of the " + std::string(nominal_model.kind()) +
             " model file or a characteristic map (tail.speed_scale, tail.speed_offset, "
             "main.speed_scale, main.speed_offset), got '" +
             name + "'");
    if (!seen.insert(name).second) p.fail("expected each parameter once, '" + name + "' repeats");
    u.parameters.push_back(name);
  }
  const std::size_t n = u.parameters.size();

  u.nominal = numbersOfLength(root["nominal"], n, "values");
  for (std::size_t i = 0; i < n; ++i) {
    const MapName* m = findMap(u.parameters[i]);
    const double want =
        m ? (m->scale ? 1.0 : 0.0) : parameterValue(nominal_model.model, u.parameters[i]);
    if (!(std::abs(u.nominal[i] - want) <= 1e-9 * std::max(1e-12, std::abs(want))))
      root["nominal"].at(i).fail(
          "expected the nominal model's value of " + u.parameters[i] + " (" +
          util::messageNumber(want) +
          (m ? ", a map is relative to the model's characteristic" : ", from " + u.model_path) +
          "), got " + util::messageNumber(u.nominal[i]));
  }

  const Node cov = root["covariance"];
  if (!cov.isSequence() || cov.size() != n)
    cov.fail("expected " + std::to_string(n) + " rows of " + std::to_string(n) +
             " numbers (parameter order)");
  u.covariance.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<double> r = numbersOfLength(cov.at(i), n, "numbers");
    for (std::size_t j = 0; j < n; ++j)
      u.covariance(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = r[j];
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto ii = static_cast<Eigen::Index>(i);
    if (!(u.covariance(ii, ii) >= 0))
      cov.at(i).at(i).fail("expected a variance >= 0, got " +
                           util::messageNumber(u.covariance(ii, ii)));
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const auto ii = static_cast<Eigen::Index>(i), jj = static_cast<Eigen::Index>(j);
      const double a = u.covariance(ii, jj), b = u.covariance(jj, ii);
      const double tol = 1e-9 * std::sqrt(u.covariance(ii, ii) * u.covariance(jj, jj)) + 1e-300;
      if (!(std::abs(a - b) <= tol))
        cov.at(j).at(i).fail("expected a symmetric matrix: (" + std::to_string(j) + ", " +
                             std::to_string(i) + ") = " + util::messageNumber(b) + " but (" +
                             std::to_string(i) + ", " + std::to_string(j) +
                             ") = " + util::messageNumber(a));
    }
  // PSD, judged on the correlation-scaled matrix so parameters of any unit weigh alike.
  Eigen::VectorXd d = u.covariance.diagonal().cwiseSqrt();
  for (Eigen::Index i = 0; i < d.size(); ++i) d[i] = d[i] > 0 ? 1.0 / d[i] : 0.0;
  const Eigen::MatrixXd R = d.asDiagonal() * u.covariance * d.asDiagonal();
  const control::SymmetricEigen es = control::eigSymmetricFull(R, false);
  if (!es.ok || es.values.minCoeff() < -1e-9)
    cov.fail("expected a positive semi-definite matrix; the correlation matrix has eigenvalue " +
             util::messageNumber(es.values.minCoeff()));

  if (const auto s = root.optional("samples")) {
    if (!s->isSequence()) s->fail("expected a sequence of rows (one per re-fit)");
    for (std::size_t k = 0; k < s->size(); ++k) {
      std::vector<double> r = numbersOfLength(s->at(k), n, "values");
      for (std::size_t i = 0; i < n; ++i) {
        const MapName* m = findMap(u.parameters[i]);
        if (m && m->scale && !(r[i] > 0))
          s->at(k).at(i).fail("expected a speed scale > 0, got " + util::messageNumber(r[i]));
      }
      u.samples.push_back(std::move(r));
    }
  }
  return u;
}

template <class P>
void applyMap(P& p, const MapName& m, double scale, double offset) {
  auto& c = m.rotor == 0 ? p.tail : p.main;
  c = c.mappedSpeed(scale, offset);
}

}  // namespace

UncertaintyFile loadUncertaintyFile(const std::string& file) {
  return load(Node::loadFile(file));
}

UncertaintyFile loadUncertaintyString(const std::string& text, const std::string& file) {
  return load(Node::loadString(text, file));
}

std::string uncertaintyFileYaml(const UncertaintyFile& u) {
  const std::size_t n = u.parameters.size();
  std::ostringstream f;
  f << "# Parameter uncertainty of an identified model (tras identify); a campaign samples plant\n"
       "# models from it. covariance: rows in parameter order; samples: one row per re-fit.\n"
    << "format: " << kFormat << "\nmodel: " << quoted(u.model) << "\nmethod: " << quoted(u.method)
    << "\n";
  if (!u.description.empty()) f << "description: " << quoted(u.description) << "\n";
  f << "parameters: [";
  for (std::size_t i = 0; i < n; ++i) f << (i ? ", " : "") << quoted(u.parameters[i]);
  f << "]\nnominal: " << row(u.nominal.data(), u.nominal.size()) << "\ncovariance:\n";
  for (Eigen::Index i = 0; i < u.covariance.rows(); ++i) {
    const Eigen::VectorXd r = u.covariance.row(i).transpose();
    f << "  - " << row(r.data(), static_cast<std::size_t>(r.size())) << "\n";
  }
  if (!u.samples.empty()) {
    f << "samples:\n";
    for (const auto& s : u.samples) f << "  - " << row(s.data(), s.size()) << "\n";
  }
  return f.str();
}

bool isSpeedMap(const std::string& name) {
  return findMap(name) != nullptr;
}

AnyModel sampledModel(const AnyModel& nominal, const UncertaintyFile& u,
                      const std::vector<double>& values) {
  if (values.size() != u.parameters.size())
    throw InputError(u.model_path, "samples",
                     "expected " + std::to_string(u.parameters.size()) + " values, got " +
                         std::to_string(values.size()));
  AnyModel m = nominal;
  double scale[2] = {1.0, 1.0}, offset[2] = {0.0, 0.0};
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (const MapName* mp = findMap(u.parameters[i])) {
      (mp->scale ? scale : offset)[mp->rotor] = values[i];
    } else {
      setParameterValue(m, u.parameters[i], values[i]);
    }
  }
  for (int r = 0; r < 2; ++r) {
    if (!(scale[r] > 0))
      throw InputError(u.model_path, r == 0 ? "tail.speed_scale" : "main.speed_scale",
                       "expected a speed scale > 0, got " + util::messageNumber(scale[r]));
    if (scale[r] == 1.0 && offset[r] == 0.0) continue;
    std::visit(
        [&](auto& mod) {
          auto p = mod.params();  // rebuilt: a model may keep values derived from its parameters
          applyMap(p, kMaps[2 * r], scale[r], offset[r]);
          mod = std::decay_t<decltype(mod)>(p);
        },
        m);
  }
  return m;
}

}  // namespace tras::config
