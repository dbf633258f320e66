#pragma once
// The values of the committed .mat fixtures (tests/identify/fixtures/): written by
// make_mat_fixtures.cpp, checked by test_series.cpp.
#include <cmath>

namespace tras::test {

/// Signal s (0..5: u_h, u_v, alpha_h, alpha_v, w_h, w_v) at sample k.
inline double fixtureValue(int s, int k) {
  switch (s) {
    case 0:
      return 0.1 * std::sin(0.2 * k);
    case 1:
      return 0.3 + 0.05 * std::cos(k / 7.0);
    case 2:
      return 0.01 * k;
    case 3:
      return -0.4 + 0.002 * k;
    case 4:
      return 20.0 * k;
    default:
      return 1000.0 + 5.0 * k;
  }
}

}  // namespace tras::test
