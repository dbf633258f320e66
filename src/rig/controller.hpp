#pragma once
// The controller `tras rig` runs: a gain file loaded and validated by the runtime's loader
// (runtime/gain_file.hpp: refuses forged, inconsistent or unstable files), stepped through the
// same plant-facing adapters the engine simulates (sim/controllers.hpp). No heap in step().
#include <array>
#include <string>
#include <variant>

#include "model/types.hpp"
#include "runtime/gain_file.hpp"
#include "sim/controllers.hpp"

namespace tras::rig {

class GainController {
 public:
  /// Loads `path` (expected_Ts > 0: must match). InputError naming the file and the field.
  GainController(const std::string& path, double expected_Ts);

  sim::Command step(const model::Output<double>& y, double r_h, double r_v) {
    return std::visit([&](auto& c) { return c.step(y, r_h, r_v); }, c_);
  }
  sim::Estimates estimates() const {
    return std::visit([](const auto& c) { return c.estimates(); }, c_);
  }

  const std::string& kind() const { return kind_; }  ///< "dilqrc" | "ccpidc"
  double Ts() const { return Ts_; }
  /// The command limits of the file (per channel u_h, u_v).
  const std::array<double, 2>& uMin() const { return u_min_; }
  const std::array<double, 2>& uMax() const { return u_max_; }

 private:
  using Any =
      std::variant<sim::CcpidcController, sim::DecoupledDilqrc<1, 1>, sim::DecoupledDilqrc<1, 2>,
                   sim::DecoupledDilqrc<2, 1>, sim::DecoupledDilqrc<2, 2>, sim::CoupledDilqrc<2>,
                   sim::CoupledDilqrc<4>>;
  GainController(const runtime::GainFile& f, const std::string& path);
  static Any build(const runtime::GainFile& f, const std::string& path);
  std::string kind_;
  double Ts_ = 0;
  std::array<double, 2> u_min_{-1, -1}, u_max_{1, 1};
  Any c_;
};

}  // namespace tras::rig
