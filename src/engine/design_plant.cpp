#include "engine/design_plant.hpp"

#include "control/design_error.hpp"
#include "model/linear.hpp"
#include "model/trim.hpp"
#include "util/error.hpp"

namespace tras::engine {
namespace {

struct Trimmed {
  model::TrimPoint t;
  model::Linearization lin;
  model::Output<double> y;  ///< outputs at the trim
};

Trimmed trimmed(const config::PlantSource& s) {
  Trimmed r;
  std::visit(
      [&](const auto& m) {
        try {
          r.t = model::trim(m, s.trim[0], s.trim[1]);
        } catch (const ModelError& e) {
          const std::string line =
              s.trim_line > 0 ? " (line " + std::to_string(s.trim_line) + ")" : "";
          throw InputError(s.file, s.trim_key, e.what() + line);
        }
        r.lin = model::linearize(m, r.t.x, r.t.u);
        r.y = m.output(r.t.x);
      },
      s.model->model);
  return r;
}

void resolve(config::PlaneDesignEntry& e) {
  if (e.plant.kind != config::PlantSource::Kind::Model) return;
  const Trimmed tm = trimmed(e.plant);
  const model::StateSpace s = model::planeModel(tm.lin, e.plane, e.plant.speed);
  e.spec.A = s.A, e.spec.B = s.B, e.spec.C = s.C, e.spec.D = s.D;
  const bool h = e.plane == model::Plane::Horizontal;
  const int o = h ? 0 : 3, j = h ? 0 : 1;
  e.x0 = tm.t.x.segment(o, 3);
  e.u0 = tm.t.u[j];
  e.y0 = Eigen::VectorXd::Constant(e.plant.speed ? 2 : 1, tm.y[j]);
  if (e.plant.speed) e.y0[1] = tm.y[2 + j];
}

void resolve(config::CoupledDesignEntry& e) {
  const Trimmed tm = trimmed(e.plant);
  const int p = e.plant.speed ? 4 : 2;
  e.spec.A = tm.lin.A;
  e.spec.B = tm.lin.B;
  e.spec.C = tm.lin.C.topRows(p);
  e.x0 = tm.t.x;
  e.u0 = tm.t.u;
  e.y0 = tm.y.head(p);
}

}  // namespace

void resolveDesign(config::DesignFile& d) {
  for (config::PlaneDesignEntry& e : d.planes) resolve(e);
  if (d.coupled) resolve(*d.coupled);
}

config::DesignFile resolvedDesign(config::DesignFile d) {
  resolveDesign(d);
  return d;
}

std::vector<control::PlaneDesign> designPlanes(const config::DesignFile& file) {
  const config::DesignFile d = resolvedDesign(file);
  std::vector<control::PlaneDesign> out;
  for (const config::PlaneDesignEntry& e : d.planes) {
    try {
      out.push_back(control::designPlane(e.spec));
    } catch (const control::DesignError& err) {
      throw InputError(d.file, e.key, std::string("design failed: ") + err.what());
    }
  }
  return out;
}

}  // namespace tras::engine
