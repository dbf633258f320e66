#include "rig/controller.hpp"

#include "util/error.hpp"

namespace tras::rig {
namespace rt = tras::runtime;

namespace {
rt::GainFile load(const std::string& path, double expected_Ts) {
  rt::LoadOptions o;
  o.expected_Ts = expected_Ts;
  rt::LoadResult r = rt::loadGainFile(path, o);
  if (!r.status.ok)
    throw InputError(path, r.status.field, r.status.reason + " (the gain file was refused)");
  return std::move(r.file);
}

template <class T>
T need(const rt::GainFile& f, const std::string& path) {
  T g;
  const rt::Status s = rt::extract(f, g);
  if (!s.ok) throw InputError(path, s.field, s.reason);
  return g;
}
}  // namespace

GainController::Any GainController::build(const rt::GainFile& f, const std::string& path) {
  if (f.controller == "ccpidc") return sim::CcpidcController(need<rt::CcpidcGains>(f, path));
  if (f.structure == "coupled") {
    if (!f.blocks.empty() && f.blocks[0].ny == 4) {
      const auto g = need<rt::DilqrcGains<6, 2, 4>>(f, path);
      return sim::CoupledDilqrc<4>(g);
    }
    const auto g = need<rt::DilqrcGains<6, 2, 2>>(f, path);
    return sim::CoupledDilqrc<2>(g);
  }
  if (f.blocks.size() != 2)
    throw InputError(path, "blocks", "two blocks (horizontal, vertical) for a decoupled DILQRC");
  const int h = f.blocks[0].ny, v = f.blocks[1].ny;
  if (h == 1 && v == 1) {
    const auto g = need<rt::DecoupledDilqrcGains<1, 1>>(f, path);
    return sim::DecoupledDilqrc<1, 1>(g.h, g.v);
  }
  if (h == 1 && v == 2) {
    const auto g = need<rt::DecoupledDilqrcGains<1, 2>>(f, path);
    return sim::DecoupledDilqrc<1, 2>(g.h, g.v);
  }
  if (h == 2 && v == 1) {
    const auto g = need<rt::DecoupledDilqrcGains<2, 1>>(f, path);
    return sim::DecoupledDilqrc<2, 1>(g.h, g.v);
  }
  if (h == 2 && v == 2) {
    const auto g = need<rt::DecoupledDilqrcGains<2, 2>>(f, path);
    return sim::DecoupledDilqrc<2, 2>(g.h, g.v);
  }
  throw InputError(path, "blocks", "1 or 2 measured outputs per plane");
}

GainController::GainController(const std::string& path, double expected_Ts)
    : GainController(load(path, expected_Ts), path) {}

GainController::GainController(const rt::GainFile& f, const std::string& path)
    : kind_(f.controller), Ts_(f.Ts), c_(build(f, path)) {
  if (f.controller == "ccpidc") {
    u_min_ = f.ccpidc.u_min, u_max_ = f.ccpidc.u_max;
  } else if (f.blocks.size() == 1) {
    u_min_ = {f.blocks[0].u_min.at(0), f.blocks[0].u_min.at(1)};
    u_max_ = {f.blocks[0].u_max.at(0), f.blocks[0].u_max.at(1)};
  } else {
    u_min_ = {f.blocks[0].u_min.at(0), f.blocks[1].u_min.at(0)};
    u_max_ = {f.blocks[0].u_max.at(0), f.blocks[1].u_max.at(0)};
  }
}

}  // namespace tras::rig
