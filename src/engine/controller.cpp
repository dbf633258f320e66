#include "engine/controller.hpp"

#include <array>

#include "control/c2d.hpp"
#include "control/design_error.hpp"
#include "engine/shared_designs.hpp"
#include "util/error.hpp"

namespace tras::engine {
namespace {

template <int NX, int NU, int NY>
runtime::DilqrcBlock toBlock(const std::string& name, const runtime::DilqrcGains<NX, NU, NY>& g) {
  runtime::DilqrcBlock b;
  b.name = name;
  b.nx = NX, b.nu = NU, b.ny = NY;
  for (const auto& row : g.K) b.K.insert(b.K.end(), row.begin(), row.end());
  for (const auto& row : g.Ke) b.Ke.insert(b.Ke.end(), row.begin(), row.end());
  for (const auto& row : g.F) b.F.insert(b.F.end(), row.begin(), row.end());
  for (const auto& row : g.Gu) b.Gu.insert(b.Gu.end(), row.begin(), row.end());
  for (const auto& row : g.Gy) b.Gy.insert(b.Gy.end(), row.begin(), row.end());
  b.u0.assign(g.u0.begin(), g.u0.end());
  b.y0.assign(g.y0.begin(), g.y0.end());
  b.x0.assign(g.x0.begin(), g.x0.end());
  b.u_min.assign(g.u_min.begin(), g.u_min.end());
  b.u_max.assign(g.u_max.begin(), g.u_max.end());
  b.tracked.assign(g.tracked.begin(), g.tracked.end());
  b.Kb = g.Kb;
  b.Ts = g.Ts;
  return b;
}

/// The design model (A, B, C of the design spec, deviation coordinates) sampled at Ts by ZOH, as
/// the sampled-loop analysis does: what the gain-file loader judges the block's stability on.
void addDesignModel(runtime::DilqrcBlock& b, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                    const Eigen::MatrixXd& C, double Ts) {
  const control::DiscreteStateSpace d = control::c2d(A, B, C, Eigen::MatrixXd(), Ts);
  auto rows = [](const Eigen::MatrixXd& m) {
    std::vector<double> v;
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j) v.push_back(m(i, j));
    return v;
  };
  b.Ad = rows(d.A);
  b.Bd = rows(d.B);
  b.Cd = rows(C);
}

/// The gains of one plane, and its block when asked for.
template <int NY>
runtime::DilqrcGains<3, 1, NY> planeGains(const control::PlaneDesign& d, const PlaneSpec& p,
                                          double Ts, BuiltController& out, bool with_blocks) {
  runtime::DilqrcGains<3, 1, NY> g = runtimeGains<NY>(d, p.trim, p.runtime, Ts);
  if (with_blocks) {
    out.blocks.push_back(toBlock(p.key, g));
    addDesignModel(out.blocks.back(), d.spec.A, d.spec.B, d.spec.C, Ts);
  }
  return g;
}

void buildCoupled(const ControllerSpec& s, BuiltController& out, bool with_blocks) {
  try {
    out.coupled = control::designCoupled(s.coupled->design);
  } catch (const control::DesignError& e) {
    throw BuildError("coupled", std::string("design failed: ") + e.what());
  }
  const control::CoupledDesign& d = *out.coupled;
  const CoupledSpec& c = *s.coupled;
  if (d.spec.C.rows() == 2) {
    const auto g = runtimeGainsCoupled<2>(d, c.trim, c.runtime, s.Ts);
    if (with_blocks) {
      out.blocks.push_back(toBlock("coupled", g));
      addDesignModel(out.blocks.back(), d.spec.A, d.spec.B, d.spec.C, s.Ts);
    }
    out.controller = sim::CoupledDilqrc<2>(g);
  } else if (d.spec.C.rows() == 4) {
    const auto g = runtimeGainsCoupled<4>(d, c.trim, c.runtime, s.Ts);
    if (with_blocks) {
      out.blocks.push_back(toBlock("coupled", g));
      addDesignModel(out.blocks.back(), d.spec.A, d.spec.B, d.spec.C, s.Ts);
    }
    out.controller = sim::CoupledDilqrc<4>(g);
  } else {
    throw BuildError("design", "expected 2 or 4 measured outputs for a coupled design");
  }
}

void buildDecoupled(const ControllerSpec& s, BuiltController& out, bool with_blocks,
                    const SharedDesigns* shared, control::DesignParts parts) {
  if (s.planes.size() != 2)
    throw BuildError("design", "expected a horizontal and a vertical plane");
  std::array<const control::PlaneDesign*, 2> d{};
  out.designs.reserve(2);  // d points into it
  for (std::size_t j = 0; j < s.planes.size(); ++j) {
    const PlaneSpec& p = s.planes[j];
    if (const control::PlaneDesign* sd = shared ? shared->plane(s, j) : nullptr) {
      if (parts == control::DesignParts::Gains) {
        d[j] = sd;
        continue;
      }
      out.designs.push_back(*sd);
    } else {
      try {
        out.designs.push_back(control::designPlane(p.design, parts));
      } catch (const control::DesignError& e) {
        throw BuildError(p.key, std::string("design failed: ") + e.what());
      }
    }
    d[j] = &out.designs.back();
  }
  const int nyh = static_cast<int>(d[0]->spec.C.rows()),
            nyv = static_cast<int>(d[1]->spec.C.rows());
  if ((nyh != 1 && nyh != 2) || (nyv != 1 && nyv != 2))
    throw BuildError("design", "expected 1 or 2 measured outputs per plane");
  const PlaneSpec &h = s.planes[0], &v = s.planes[1];
  // Horizontal first, then vertical (the order of the blocks).
  const auto both = [&]<int NYH, int NYV>() {
    const auto gh = planeGains<NYH>(*d[0], h, s.Ts, out, with_blocks);
    const auto gv = planeGains<NYV>(*d[1], v, s.Ts, out, with_blocks);
    out.controller = sim::DecoupledDilqrc<NYH, NYV>(gh, gv);
  };
  if (nyh == 1 && nyv == 1)
    both.template operator()<1, 1>();
  else if (nyh == 1)
    both.template operator()<1, 2>();
  else if (nyv == 1)
    both.template operator()<2, 1>();
  else
    both.template operator()<2, 2>();
}

}  // namespace

BuiltController buildController(const ControllerSpec& s, bool with_blocks,
                                const SharedDesigns* shared, control::DesignParts parts) {
  BuiltController out{sim::CcpidcController(s.ccpidc), {}, std::nullopt, {}};
  if (s.kind == ControllerSpec::Kind::Ccpidc) return out;
  if (s.coupled)
    buildCoupled(s, out, with_blocks);
  else
    buildDecoupled(s, out, with_blocks, shared, parts);
  return out;
}

BuiltController buildController(const config::ControllerFile& c, bool with_blocks) {
  try {
    return buildController(controllerSpec(c), with_blocks);
  } catch (const BuildError& e) {
    if (e.key() == "design") throw InputError(c.file, "design", e.what());
    throw InputError(c.dilqrc.design.file, e.key(), e.what());
  }
}

}  // namespace tras::engine
