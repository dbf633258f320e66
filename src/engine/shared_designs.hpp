#pragma once
// Designs a batch of candidates shares: a plane whose design spec is the same in every candidate
// (the fixed plane of a decoupled tuning phase) is designed once per batch, not once per
// candidate. The design is a pure function of its spec, so the controllers are the same.
#include <array>
#include <optional>
#include <vector>

#include "control/closed_loop.hpp"
#include "engine/controller_spec.hpp"

namespace tras::engine {

/// Exact equality of two plane design specs (every field, matrices element by element).
bool samePlaneDesign(const control::PlaneDesignSpec& a, const control::PlaneDesignSpec& b);

class SharedDesigns {
 public:
  SharedDesigns() = default;
  /// Designs the planes (decoupled DILQRC, 0 horizontal, 1 vertical) that all candidates share;
  /// a shared design that fails is not kept (each candidate then fails on its own, as before).
  explicit SharedDesigns(const std::vector<ControllerSpec>& candidates);
  /// The shared design of plane j of `c`, or nullptr.
  const control::PlaneDesign* plane(const ControllerSpec& c, std::size_t j) const;

 private:
  std::array<std::optional<control::PlaneDesignSpec>, 2> spec_;  ///< as the candidates give it
  std::array<std::optional<control::PlaneDesign>, 2> design_;
};

}  // namespace tras::engine
