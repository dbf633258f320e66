#pragma once
// The model code on lanes of width W for the tests: derivative, projection and sinCos of
// `count` points, W at a time, into plain arrays. Compiled once per width (probe_wN.cpp, each
// with its instruction set); no test framework code in those units (it stays baseline).
#include "model/inteco.hpp"
#include "model/paper.hpp"

namespace tras::lanes::test {

struct Probe {
  const model::PaperModel<double>* paper = nullptr;  ///< exactly one model set
  const model::IntecoModel<double>* inteco = nullptr;
  int count = 0;              ///< points (a multiple of 8)
  const double* x = nullptr;  ///< 6 per point
  const double* u = nullptr;  ///< 2 per point
  double* dx = nullptr;       ///< derivative, 6 per point
  double* xp = nullptr;       ///< projected x, 6 per point
  unsigned* flags = nullptr;  ///< the projection's LimitFlag bits per point
  const double* a = nullptr;  ///< sinCos arguments, one per point
  double* s = nullptr;
  double* c = nullptr;
  double* r = nullptr;  ///< round(a) per point (the quantisation's rounding)
};

void probe2(const Probe& p);
void probe4(const Probe& p);
void probe8(const Probe& p);

}  // namespace tras::lanes::test
