// Loader and comparison helpers for the GNU Octave oracle vectors under tests/oracle/
// (gen_riccati.m, gen_place_c2d.m, gen_closed_loop.m, gen_margin.m, ...).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <complex>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace tras::control::oracle {

using Vectors = std::map<std::string, Eigen::MatrixXd>;

/// Parses blocks "name rows cols" followed by rows*cols values (row-major); '#' lines are
/// comments. Values are read with strtod, so Octave's Inf and NaN load as such.
inline Vectors load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open oracle file " + path);
  Vectors v;
  std::string tok;
  while (in >> tok) {
    if (tok[0] == '#') {
      std::getline(in, tok);
      continue;
    }
    const std::string name = tok;
    Eigen::Index r = 0, c = 0;
    if (!(in >> r >> c)) throw std::runtime_error("bad header for " + name + " in " + path);
    Eigen::MatrixXd M(r, c);
    for (Eigen::Index i = 0; i < r; ++i)
      for (Eigen::Index j = 0; j < c; ++j) {
        char* end = nullptr;
        if (!(in >> tok) || (M(i, j) = std::strtod(tok.c_str(), &end), *end != '\0'))
          throw std::runtime_error("bad values for " + name + " in " + path);
      }
    v[name] = M;
  }
  return v;
}

/// One oracle file with lookups by name.
class File {
 public:
  explicit File(const std::string& path) : v_(load(path)) {}

  const Vectors& vectors() const { return v_; }
  bool has(const std::string& name) const { return v_.count(name) != 0; }

  const Eigen::MatrixXd& at(const std::string& name) const {
    const auto it = v_.find(name);
    if (it == v_.end()) throw std::runtime_error("missing oracle vector " + name);
    return it->second;
  }
  /// Matrix `name` or an empty matrix if absent.
  Eigen::MatrixXd getOr(const std::string& name) const {
    return has(name) ? at(name) : Eigen::MatrixXd();
  }
  double scalar(const std::string& name) const { return at(name)(0, 0); }
  int count(const std::string& name) const { return static_cast<int>(scalar(name)); }
  /// `name`_re + i `name`_im.
  Eigen::MatrixXcd cplx(const std::string& name) const {
    using cd = std::complex<double>;
    return at(name + "_re").cast<cd>() + cd(0.0, 1.0) * at(name + "_im").cast<cd>();
  }

  /// Case prefixes "<kind>/<case>" for which "<kind>/<case>/<key>" exists.
  std::vector<std::string> cases(const std::string& kind, const std::string& key = "A") const {
    std::set<std::string> out;
    const std::string head = kind + "/", tail = "/" + key;
    for (const auto& [name, m] : v_) {
      if (name.rfind(head, 0) == 0 && name.size() > tail.size() &&
          name.compare(name.size() - tail.size(), tail.size(), tail) == 0)
        out.insert(name.substr(0, name.size() - tail.size()));
    }
    return {out.begin(), out.end()};
  }

 private:
  Vectors v_;
};

/// The files, each loaded once per process.
inline const File& riccati() {
  static const File f(TRAS_SOURCE_DIR "/tests/oracle/riccati_vectors.txt");
  return f;
}
inline const File& placeC2d() {
  static const File f(TRAS_SOURCE_DIR "/tests/oracle/place_c2d_vectors.txt");
  return f;
}
inline const File& margins() {
  static const File f(TRAS_SOURCE_DIR "/tests/oracle/margin_vectors.txt");
  return f;
}
inline const File& closedLoop() {
  static const File f(TRAS_SOURCE_DIR "/tests/oracle/closed_loop_vectors.txt");
  return f;
}

/// ||a - b||_F / ||b||_F (absolute if b == 0).
inline double relDiff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return std::numeric_limits<double>::infinity();
  const double nb = b.norm();
  return nb > 0.0 ? (a - b).norm() / nb : (a - b).norm();
}

/// k x 2 [re im] block to a complex vector.
inline Eigen::VectorXcd complexOf(const Eigen::MatrixXd& e) {
  Eigen::VectorXcd z(e.rows());
  for (Eigen::Index i = 0; i < e.rows(); ++i) z(i) = {e(i, 0), e.cols() > 1 ? e(i, 1) : 0.0};
  return z;
}

/// Greedy one-to-one matching of eigenvalue sets; max |a - b| / max(1, |b|) (inf on size mismatch).
inline double eigenDiff(const Eigen::VectorXcd& ours, const Eigen::VectorXcd& ref) {
  if (ours.size() != ref.size()) return std::numeric_limits<double>::infinity();
  std::vector<bool> used(ours.size(), false);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < ref.size(); ++i) {
    Eigen::Index best = -1;
    double bd = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < ours.size(); ++j) {
      const double d = std::abs(ours(j) - ref(i));
      if (!used[j] && d < bd) bd = d, best = j;
    }
    used[best] = true;
    worst = std::max(worst, bd / std::max(1.0, std::abs(ref(i))));
  }
  return worst;
}

/// Tolerance for all comparisons against Octave (brief: relative difference <= 1e-8).
inline constexpr double kTol = 1e-8;

}  // namespace tras::control::oracle
