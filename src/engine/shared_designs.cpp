#include "engine/shared_designs.hpp"

namespace tras::engine {
namespace {

bool same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.array() == b.array()).all();
}
bool same(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
  return a.size() == b.size() && (a.array() == b.array()).all();
}

bool decoupledDilqrc(const ControllerSpec& c) {
  return c.kind == ControllerSpec::Kind::Dilqrc && !c.coupled && c.planes.size() == 2;
}

}  // namespace

bool samePlaneDesign(const control::PlaneDesignSpec& a, const control::PlaneDesignSpec& b) {
  const control::ObserverSpec &oa = a.observer, &ob = b.observer;
  return a.plane == b.plane && same(a.A, b.A) && same(a.B, b.B) && same(a.C, b.C) &&
         same(a.D, b.D) && same(a.Q, b.Q) && a.R == b.R && a.integral == b.integral &&
         a.q_i == b.q_i && a.Ts == b.Ts && oa.kind == ob.kind && oa.factor == ob.factor &&
         same(oa.poles, ob.poles) && same(oa.Qn, ob.Qn) && same(oa.Rn, ob.Rn);
}

SharedDesigns::SharedDesigns(const std::vector<ControllerSpec>& candidates) {
  if (candidates.size() < 2) return;
  for (const ControllerSpec& c : candidates)
    if (!decoupledDilqrc(c)) return;
  const ControllerSpec& first = candidates.front();
  for (std::size_t j = 0; j < 2; ++j) {
    bool shared = true;
    for (const ControllerSpec& c : candidates)
      shared = shared && samePlaneDesign(c.planes[j].design, first.planes[j].design);
    if (!shared) continue;
    try {
      design_[j] = control::designPlane(first.planes[j].design);
      spec_[j] = first.planes[j].design;
    } catch (...) {
      design_[j].reset();  // every candidate designs (and fails) on its own
    }
  }
}

const control::PlaneDesign* SharedDesigns::plane(const ControllerSpec& c, std::size_t j) const {
  if (j >= design_.size() || !design_[j] || !decoupledDilqrc(c)) return nullptr;
  return samePlaneDesign(c.planes[j].design, *spec_[j]) ? &*design_[j] : nullptr;
}

}  // namespace tras::engine
