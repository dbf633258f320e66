#pragma once
// The lane closed loop's plain-data interface: up to W decoupled-DILQRC candidates on one
// closed-loop scenario (paper or inteco model, RK4 or DP5), run in lockstep by the kernel of
// one width (kernel_w2.cpp: SSE2; kernel_w4.cpp: AVX2; kernel_w8.cpp: AVX-512F, each its own
// translation unit), chosen at run time. Each lane does what sim::runClosedLoop does with
// sim::DecoupledDilqrc and record_full = false, bit for bit; the outputs are raw arrays so the
// wide translation units instantiate no container code.
#include <array>
#include <optional>

#include "model/inteco.hpp"
#include "model/paper.hpp"
#include "sim/closed_loop.hpp"
#include "sim/integrators.hpp"

namespace tras::lanes {

inline constexpr int kMaxWidth = 8;

// The wide units are compiled with other instruction sets: the double types they share with
// the rest of the program must keep the baseline's layout (see CMakeLists.txt).
static_assert(alignof(model::State<double>) == 16 && sizeof(model::State<double>) == 48);
static_assert(alignof(model::Output<double>) == 16 && alignof(model::Input<double>) == 16);

/// One plane of a decoupled DILQRC (runtime::Dilqrc<3, 1, NY>): its gains, the tabulated
/// Gamma of both saturation patterns and its state at the start.
struct PlaneLane {
  double K[3], Ke, F[3][3], Gu[3], Gy[3][2], u0, y0[2], u_min, u_max, Kb;
  double gamma_free, gamma_sat;  ///< Gamma of pattern 0 (Ts) and 1 (saturated)
  double xhat[3], xa;            ///< observer (deviation) and integrator state
  int tracked;                   ///< the output row the plane tracks (0 or 1)
};
/// The decoupled controller of one lane.
struct LaneController {
  PlaneLane h, v;
};
/// From a valid runtime::Dilqrc<3, 1, NY> (NY = 1 or 2); false if it is not valid().
template <class Dilqrc>
bool toPlaneLane(const Dilqrc& c, PlaneLane& p);

/// One lane's results: y_seen, u, u_sat as 2 doubles per sample (room for N + 1 samples,
/// written by the kernel), the number recorded, limit counts and the failure.
struct LaneResult {
  double* y_seen = nullptr;
  double* u = nullptr;
  double* u_sat = nullptr;
  int samples = 0;
  std::array<int, 4> samples_at_limit{0, 0, 0, 0};
  std::optional<sim::RunFailure> failure;  ///< why the run stopped early (none: it did not)
  double fail_time = 0;
};

/// A lane job: one model (exactly one pointer set), the integrator, the scenario's inputs and
/// options (record_full ignored), the initial state and n controllers (1 <= n <= width).
struct LaneJob {
  const model::PaperModel<double>* paper = nullptr;
  const model::IntecoModel<double>* inteco = nullptr;
  sim::Method method = sim::Method::Dp5;  ///< Rk4 or Dp5
  int substeps = 1;
  const sim::ClosedLoopInputs* inputs = nullptr;
  const sim::ClosedLoopOptions* options = nullptr;
  model::State<double> x0;
  int ny_h = 1, ny_v = 1;  ///< outputs per plane (1: angle; 2: angle and rotor speed)
  int n = 0;
  const LaneController* controllers = nullptr;
  LaneResult* results = nullptr;
};

/// The kernels (runLanes<W> for the widths of this build; call only where widthRuns(W)).
void runLanes2(const LaneJob& job);
void runLanes4(const LaneJob& job);
void runLanes8(const LaneJob& job);

/// Whether this build and this CPU run width W (2: x86-64; 4: AVX2; 8: AVX-512F).
bool widthRuns(int w);

template <class Dilqrc>
bool toPlaneLane(const Dilqrc& c, PlaneLane& p) {
  if (!c.valid()) return false;
  const auto& g = c.gains();
  const int ny = static_cast<int>(g.y0.size());
  for (int i = 0; i < 3; ++i) {
    p.K[i] = g.K[0][i], p.Gu[i] = g.Gu[i][0];
    for (int j = 0; j < 3; ++j) p.F[i][j] = g.F[i][j];
    for (int j = 0; j < 2; ++j) p.Gy[i][j] = j < ny ? g.Gy[i][j] : 0.0;
    p.xhat[i] = c.x_hat()[i];
  }
  p.Ke = g.Ke[0][0], p.u0 = g.u0[0], p.u_min = g.u_min[0], p.u_max = g.u_max[0], p.Kb = g.Kb;
  for (int j = 0; j < 2; ++j) p.y0[j] = j < ny ? g.y0[j] : 0.0;
  p.gamma_free = c.gamma(0)[0][0], p.gamma_sat = c.gamma(1)[0][0];
  p.xa = c.x_a()[0];
  p.tracked = g.tracked[0];
  return true;
}

}  // namespace tras::lanes
