#pragma once
// The body of probe_wN.cpp (see probe.hpp).
#include "lanes/lanes.hpp"
#include "tests/lanes/probe.hpp"

namespace tras::lanes::test {

template <int W, class Model>
void probeModel(const Model& md, const Probe& p) {
  using L = Lanes<W>;
  const auto m = md.template cast<L>();
  for (int g = 0; g < p.count; g += W) {
    alignas(64) double v[W];
    model::State<L> x;
    model::Input<L> u;
    for (int i = 0; i < model::kStates; ++i) {
      for (int l = 0; l < W; ++l) v[l] = p.x[6 * (g + l) + i];
      x[i] = L::load(v);
    }
    for (int j = 0; j < 2; ++j) {
      for (int l = 0; l < W; ++l) v[l] = p.u[2 * (g + l) + j];
      u[j] = L::load(v);
    }
    const model::State<L> dx = m.derivative(x, u);
    model::State<L> xp = x;
    const auto f = m.project(xp);
    for (int i = 0; i < model::kStates; ++i)
      for (int l = 0; l < W; ++l)
        p.dx[6 * (g + l) + i] = dx[i].lane(l), p.xp[6 * (g + l) + i] = xp[i].lane(l);
    const unsigned b[4] = {f.stop_h.toBits(), f.stop_v.toBits(), f.rotor_h.toBits(),
                           f.rotor_v.toBits()};
    for (int l = 0; l < W; ++l) {
      unsigned bits = 0;
      for (int k = 0; k < 4; ++k) bits |= ((b[k] >> l) & 1u) << k;
      p.flags[g + l] = bits;
    }
    const L a = L::load(p.a + g);
    L s, c;
    sinCos(a, s, c);
    s.store(p.s + g), c.store(p.c + g);
    round(a).store(p.r + g);
  }
}

template <int W>
void probe(const Probe& p) {
  if (p.paper)
    probeModel<W>(*p.paper, p);
  else
    probeModel<W>(*p.inteco, p);
}

}  // namespace tras::lanes::test
