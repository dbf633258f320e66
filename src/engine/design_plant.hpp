#pragma once
// The numerics a design file's plants need (config only reads them): a model plant is trimmed at
// its angles (model/trim) and linearised there (model/linear) — the plane block, or the full
// 6-state model for a coupled design — which fills the entry's A, B, C, D and its operating point
// (x0, u0, y0). Printed and explicit plants are complete already and stay as they are.
#include <vector>

#include "config/design_file.hpp"
#include "control/closed_loop.hpp"

namespace tras::engine {

/// Resolves every model plant of `d` in place. A trim point that does not exist is an
/// InputError at the entry's plant.trim key (file, key and line).
void resolveDesign(config::DesignFile& d);
/// A resolved copy.
config::DesignFile resolvedDesign(config::DesignFile d);

/// control::designPlane for every plane of a design file (resolved here if needed). A design
/// without solution is an InputError naming the file and the plane key ("design failed: ...").
/// Empty for a coupled file.
std::vector<control::PlaneDesign> designPlanes(const config::DesignFile& d);

}  // namespace tras::engine
