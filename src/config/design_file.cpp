// Design files: parsing and validation (see design_file.hpp).
#include "config/design_file.hpp"

#include <yaml-cpp/yaml.h>
#include <algorithm>

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <filesystem>
#include <sstream>

#include "config/model_file.hpp"
#include "config/node.hpp"
#include "control/eig.hpp"
#include "model/linear.hpp"
#include "util/error.hpp"

namespace tras::config {
namespace {

using Eigen::MatrixXd;

std::string dims(Eigen::Index r, Eigen::Index c) {
  return std::to_string(r) + " x " + std::to_string(c);
}

/// A matrix written as a nested list of rows (all rows equally long, finite entries).
MatrixXd matrix(const Node& n) {
  if (!n.isSequence() || n.size() == 0) n.fail("expected a matrix as a nested list of rows");
  const std::size_t rows = n.size();
  std::size_t cols = 0;
  std::vector<std::vector<double>> v;
  for (std::size_t r = 0; r < rows; ++r) {
    const Node row = n.at(r);
    if (!row.isSequence()) row.fail("expected a matrix row (a list of numbers)");
    v.push_back(row.numbers());
    if (r == 0) cols = v[0].size();
    if (v[r].size() != cols || cols == 0)
      row.fail("expected " + std::to_string(cols) + " entries like the first row");
  }
  MatrixXd M(rows, cols);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) M(r, c) = v[r][c];
  return M;
}

/// A square weight: a list (the diagonal) or a nested list (the full matrix), n x n,
/// symmetric, positive semidefinite (definite when `definite`).
MatrixXd weight(const Node& n, Eigen::Index size, bool definite) {
  MatrixXd W;
  if (n.isScalar()) {
    W = MatrixXd::Constant(1, 1, n.number());
  } else if (n.isSequence() && n.size() > 0 && n.at(0).isScalar()) {
    const std::vector<double> d = n.numbers();
    W = Eigen::Map<const Eigen::VectorXd>(d.data(), static_cast<Eigen::Index>(d.size()))
            .asDiagonal();
  } else {
    W = matrix(n);
  }
  if (W.rows() != size || W.cols() != size)
    n.fail("expected " + dims(size, size) + " (a diagonal list or a full matrix), got " +
           dims(W.rows(), W.cols()));
  if ((W - W.transpose()).norm() > 1e-12 * (1.0 + W.norm())) n.fail("expected a symmetric matrix");
  const double lo = control::eigSymmetric(W).minCoeff();
  const double tol = 1e-12 * (1.0 + W.norm());
  // Definite (R): relative to the weight's own size, with the absolute floor 1e-16 the Riccati
  // solvers are checked to (R = 1e-12, a cheap-control design, is accepted).
  const double floor_definite = std::max(1e-16, 1e-12 * W.norm());
  if (definite && !(lo > floor_definite))
    n.fail(
        "expected a positive definite weight (smallest eigenvalue above 1e-16 and 1e-12 of "
        "its norm)");
  if (!definite && lo < -tol) n.fail("expected a positive semidefinite weight");
  return W;
}

/// Poles: each a number (real) or [re, im]; complex ones in conjugate pairs.
Eigen::VectorXcd poles(const Node& n, Eigen::Index count) {
  if (!n.isSequence()) n.fail("expected a list of poles (numbers or [re, im] pairs)");
  if (static_cast<Eigen::Index>(n.size()) != count)
    n.fail("expected " + std::to_string(count) + " poles (one per state)");
  Eigen::VectorXcd p(count);
  for (std::size_t i = 0; i < n.size(); ++i) {
    const Node e = n.at(i);
    if (e.isScalar()) {
      p[i] = e.number();
    } else {
      const std::vector<double> v = e.numbers();
      if (v.size() != 2) e.fail("expected a number or a pair [re, im]");
      p[i] = {v[0], v[1]};
    }
  }
  std::vector<bool> used(count, false);
  for (Eigen::Index i = 0; i < count; ++i) {
    if (p[i].imag() == 0.0 || used[i]) continue;
    bool found = false;
    for (Eigen::Index j = 0; j < count && !found; ++j)
      if (j != i && !used[j] && p[j] == std::conj(p[i])) used[i] = used[j] = found = true;
    if (!found)
      n.fail("expected complex poles in conjugate pairs (no partner for pole " + std::to_string(i) +
             ")");
  }
  return p;
}

/// `observer:` — exactly one of {factor}, {poles}, {kalman: {Qn, Rn}} for N states, p outputs.
control::ObserverSpec observerSpec(const Node& ob, Eigen::Index N, Eigen::Index p) {
  control::ObserverSpec o;
  if (!ob.isMap() || ob.size() != 1)
    ob.fail("expected exactly one of {factor: F}, {poles: [...]}, {kalman: {Qn, Rn}}");
  ob.allowOnly({"factor", "poles", "kalman"});
  if (ob.has("factor")) {
    o.kind = control::ObserverSpec::Kind::Factor;
    o.factor = ob["factor"].number();
    if (!(o.factor > 0.0)) ob["factor"].fail("expected a positive factor");
  } else if (ob.has("poles")) {
    o.kind = control::ObserverSpec::Kind::Poles;
    o.poles = poles(ob["poles"], N);
  } else {
    const Node k = ob["kalman"];
    k.allowOnly({"Qn", "Rn"});
    o.kind = control::ObserverSpec::Kind::Kalman;
    o.Qn = weight(k["Qn"], N, false);
    o.Rn = weight(k["Rn"], p, true);
  }
  return o;
}

// `{model: FILE, trim: [a_h, a_v], <speed_key>: BOOL}`: the model file to be trimmed at the
// angles and linearised there (engine::resolveDesign); shared by per-plane and coupled plants.
PlantSource modelSource(const Node& n, const char* speed_key, std::string& text) {
  n.allowOnly({"model", "trim", speed_key});
  PlantSource s;
  s.kind = PlantSource::Kind::Model;
  s.model_ref = n["model"].string();
  s.model_file = resolvePath(n.file(), s.model_ref);
  const Node trim = n["trim"];
  const std::vector<double> at = trim.numbers();
  if (at.size() != 2) trim.fail("expected two trim angles [alpha_h, alpha_v] in rad");
  s.trim = {at[0], at[1]};
  s.speed = n.has(speed_key) && n[speed_key].boolean();
  s.model = std::make_shared<const LoadedModel>(loadModelFile(s.model_file));
  s.file = n.file();
  s.trim_key = trim.path();
  s.trim_line = trim.line();
  std::ostringstream t;
  t << "model " << s.model_ref << " (" << s.model->kind() << ") trim [" << at[0] << ", " << at[1]
    << "]";
  text = t.str();
  return s;
}

/// The plane's plant: printed and explicit ones complete; a model one as its source (3 states,
/// 1 or 2 outputs; A, B, C, D left empty for engine::resolveDesign).
model::StateSpace plant(const Node& n, PlaneDesignEntry& e) {
  std::string& source = e.plant_source;
  if (!n.isMap())
    n.fail("expected {printed: eq11|eq12}, {model: FILE, trim: [a_h, a_v]} or {A, B, C, D}");
  if (n.has("printed")) {
    n.allowOnly({"printed"});
    const std::string which = n["printed"].choice({"eq11", "eq12"});
    source = "printed " + which + " (paper, as printed)";
    e.plant.kind = PlantSource::Kind::Printed;
    e.plant.printed = which;
    return model::printedModelByName(which);
  }
  if (n.has("model")) {
    e.plant = modelSource(n, "speed_output", source);
    if (e.plant.speed) source += ", speed measured";
    return {};
  }
  n.allowOnly({"A", "B", "C", "D"});
  model::StateSpace s;
  s.name = "explicit";
  source = "explicit A, B, C, D";
  s.A = matrix(n["A"]);
  if (s.A.rows() != s.A.cols())
    n["A"].fail("expected a square matrix, got " + dims(s.A.rows(), s.A.cols()));
  const auto N = s.A.rows();
  s.B = matrix(n["B"]);
  if (s.B.rows() != N || s.B.cols() != 1)
    n["B"].fail("expected " + dims(N, 1) + " (rows of A, one input), got " +
                dims(s.B.rows(), s.B.cols()));
  s.C = matrix(n["C"]);
  if (s.C.cols() != N || s.C.rows() < 1 || s.C.rows() > 2)
    n["C"].fail("expected 1 x " + std::to_string(N) + " or 2 x " + std::to_string(N) +
                " (angle first, optionally rotor speed), got " + dims(s.C.rows(), s.C.cols()));
  s.D = MatrixXd::Zero(s.C.rows(), 1);
  if (n.has("D")) {
    const MatrixXd D = matrix(n["D"]);
    if (D.rows() != s.C.rows() || D.cols() != 1)
      n["D"].fail("expected " + dims(s.C.rows(), 1) + ", got " + dims(D.rows(), D.cols()));
    if (!D.isZero(0.0)) n["D"].fail("expected zeros (no feedthrough is supported)");
  }
  return s;
}

PlaneDesignEntry planeEntry(const Node& n, model::Plane plane, const std::string& key) {
  n.allowOnly({"plant", "Q", "R", "integral", "observer", "Ts"});
  PlaneDesignEntry e;
  e.plane = plane;
  e.key = key;
  const model::StateSpace s = plant(n["plant"], e);
  control::PlaneDesignSpec& d = e.spec;
  d.plane = key;
  d.A = s.A, d.B = s.B, d.C = s.C, d.D = s.D;
  const bool from_model = e.plant.kind == PlantSource::Kind::Model;
  const Eigen::Index N = from_model ? 3 : s.A.rows();
  const Eigen::Index p = from_model ? (e.plant.speed ? 2 : 1) : s.C.rows();
  d.Q = weight(n["Q"], N, false);
  d.R = weight(n["R"], 1, true)(0, 0);
  const Node in = n["integral"];
  in.allowOnly({"convention", "q_i"});
  if (in["convention"].choice({"paper", "explicit"}) == "paper") {
    d.integral = control::IntegralWeight::Paper;
    if (in.has("q_i")) in["q_i"].fail("q_i is only used with convention: explicit");
  } else {
    d.integral = control::IntegralWeight::Explicit;
    d.q_i = in["q_i"].number();
    if (!(d.q_i > 0.0)) in["q_i"].fail("expected a positive integrator weight");
  }
  d.observer = observerSpec(n["observer"], N, p);
  d.Ts = n["Ts"].number();
  if (!(d.Ts > 0.0)) n["Ts"].fail("expected a positive sample time in s");
  return e;
}

/// `coupled:` — the full model linearised at a trim point, both planes in one design.
CoupledDesignEntry coupledEntry(const Node& n) {
  n.allowOnly({"plant", "Q", "R", "integral", "observer", "Ts"});
  CoupledDesignEntry e;
  const Node pl = n["plant"];
  if (!pl.isMap()) pl.fail("expected {model: FILE, trim: [a_h, a_v], speed_outputs: BOOL}");
  e.plant = modelSource(pl, "speed_outputs", e.plant_source);
  e.plant_source += std::string(", 6 states") + (e.plant.speed ? ", rotor speeds measured" : "");
  const int p = e.plant.speed ? 4 : 2;
  control::CoupledDesignSpec& d = e.spec;
  const Eigen::Index N = 6;
  d.Q = weight(n["Q"], N, false);
  d.R = weight(n["R"], 2, true);
  const Node in = n["integral"];
  in.allowOnly({"convention", "q_i"});
  if (in["convention"].choice({"paper", "explicit"}) == "paper") {
    d.integral = control::IntegralWeight::Paper;
    if (in.has("q_i")) in["q_i"].fail("q_i is only used with convention: explicit");
  } else {
    d.integral = control::IntegralWeight::Explicit;
    const std::vector<double> q = in["q_i"].numbers();
    if (q.size() != 2 || !(q[0] > 0.0) || !(q[1] > 0.0))
      in["q_i"].fail("expected two positive integrator weights [q_h, q_v]");
    d.q_i = Eigen::Vector2d(q[0], q[1]);
  }
  d.observer = observerSpec(n["observer"], N, p);
  d.Ts = n["Ts"].number();
  if (!(d.Ts > 0.0)) n["Ts"].fail("expected a positive sample time in s");
  return e;
}

DesignFile parse(const Node& root, const std::string& file) {
  root.expectFormat("tras-design/1");
  root.allowOnly({"format", "name", "description", "horizontal", "vertical", "coupled"});
  if (root["format"].string() != "tras-design/1") root["format"].fail("expected tras-design/1");
  DesignFile d;
  d.file = file;
  d.name = root.has("name") ? root["name"].string() : std::filesystem::path(file).stem().string();
  if (d.name.empty() || d.name.find('/') != std::string::npos)
    root["name"].fail("expected a non-empty name without '/'");
  if (root.has("description")) d.description = root["description"].string();
  if (root.has("horizontal"))
    d.planes.push_back(planeEntry(root["horizontal"], model::Plane::Horizontal, "horizontal"));
  if (root.has("vertical"))
    d.planes.push_back(planeEntry(root["vertical"], model::Plane::Vertical, "vertical"));
  if (root.has("coupled")) {
    if (!d.planes.empty())
      root["coupled"].fail("expected either 'coupled' or per-plane sections, not both");
    d.coupled = coupledEntry(root["coupled"]);
  }
  if (d.planes.empty() && !d.coupled)
    root.fail("expected 'coupled' or at least one of 'horizontal', 'vertical'");
  return d;
}

}  // namespace

DesignFile loadDesignFile(const std::string& file) {
  return parse(Node::loadFile(file), file);
}

DesignFile loadDesignString(const std::string& text, const std::string& file) {
  return parse(Node::loadString(text, file), file);
}

namespace {

YAML::Node flow(YAML::Node n) {
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

YAML::Node matrixNode(const MatrixXd& M) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    YAML::Node row(YAML::NodeType::Sequence);
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    n.push_back(flow(row));
  }
  return n;
}

/// A weight as the reader takes it: a diagonal list when diagonal, else the full matrix.
YAML::Node weightNode(const MatrixXd& W) {
  if (!W.isDiagonal(0.0)) return matrixNode(W);
  YAML::Node n(YAML::NodeType::Sequence);
  for (Eigen::Index i = 0; i < W.rows(); ++i) n.push_back(W(i, i));
  return flow(n);
}

YAML::Node observerNode(const control::ObserverSpec& o) {
  YAML::Node n;
  switch (o.kind) {
    case control::ObserverSpec::Kind::Factor:
      n["factor"] = o.factor;
      return flow(n);
    case control::ObserverSpec::Kind::Poles: {
      YAML::Node p(YAML::NodeType::Sequence);
      for (Eigen::Index i = 0; i < o.poles.size(); ++i) {
        if (o.poles[i].imag() == 0.0) {
          p.push_back(o.poles[i].real());
        } else {
          YAML::Node c(YAML::NodeType::Sequence);
          c.push_back(o.poles[i].real());
          c.push_back(o.poles[i].imag());
          p.push_back(flow(c));
        }
      }
      n["poles"] = flow(p);
      return n;
    }
    case control::ObserverSpec::Kind::Kalman:
      n["kalman"]["Qn"] = weightNode(o.Qn);
      n["kalman"]["Rn"] = weightNode(o.Rn);
      return n;
  }
  return n;
}

YAML::Node modelPlantNode(const PlantSource& s, const char* speed_key,
                          const std::filesystem::path& base) {
  YAML::Node n;
  const std::filesystem::path abs = std::filesystem::absolute(s.model_file).lexically_normal();
  n["model"] = base.empty()
                   ? abs.string()
                   : abs.lexically_relative(std::filesystem::absolute(base).lexically_normal())
                         .generic_string();
  YAML::Node t(YAML::NodeType::Sequence);
  t.push_back(s.trim[0]);
  t.push_back(s.trim[1]);
  n["trim"] = flow(t);
  if (s.speed) n[speed_key] = true;
  return n;
}

YAML::Node planeNode(const PlaneDesignEntry& e, const std::filesystem::path& base) {
  YAML::Node n;
  const control::PlaneDesignSpec& d = e.spec;
  switch (e.plant.kind) {
    case PlantSource::Kind::Printed:
      n["plant"]["printed"] = e.plant.printed;
      break;
    case PlantSource::Kind::Model:
      n["plant"] = modelPlantNode(e.plant, "speed_output", base);
      break;
    case PlantSource::Kind::Explicit:
      n["plant"]["A"] = matrixNode(d.A);
      n["plant"]["B"] = matrixNode(d.B);
      n["plant"]["C"] = matrixNode(d.C);
      break;
  }
  n["Q"] = weightNode(d.Q);
  n["R"] = d.R;
  YAML::Node in;
  in["convention"] = d.integral == control::IntegralWeight::Paper ? "paper" : "explicit";
  if (d.integral == control::IntegralWeight::Explicit) in["q_i"] = d.q_i;
  n["integral"] = flow(in);
  n["observer"] = observerNode(d.observer);
  n["Ts"] = d.Ts;
  return n;
}

YAML::Node coupledNode(const CoupledDesignEntry& e, const std::filesystem::path& base) {
  YAML::Node n;
  const control::CoupledDesignSpec& d = e.spec;
  n["plant"] = modelPlantNode(e.plant, "speed_outputs", base);
  n["Q"] = weightNode(d.Q);
  n["R"] = weightNode(d.R);
  YAML::Node in;
  in["convention"] = d.integral == control::IntegralWeight::Paper ? "paper" : "explicit";
  if (d.integral == control::IntegralWeight::Explicit) {
    YAML::Node q(YAML::NodeType::Sequence);
    q.push_back(d.q_i[0]);
    q.push_back(d.q_i[1]);
    in["q_i"] = flow(q);
  }
  n["integral"] = flow(in);
  n["observer"] = observerNode(d.observer);
  n["Ts"] = d.Ts;
  return n;
}

}  // namespace

std::string designFileYaml(const DesignFile& d, const std::string& comment,
                           const std::filesystem::path& relative_to) {
  YAML::Node root;
  root["format"] = "tras-design/1";
  root["name"] = d.name;
  if (!d.description.empty()) root["description"] = d.description;
  for (const PlaneDesignEntry& e : d.planes) root[e.key] = planeNode(e, relative_to);
  if (d.coupled) root["coupled"] = coupledNode(*d.coupled, relative_to);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return "# " + comment + "\n" + out.c_str() + "\n";
}

}  // namespace tras::config
