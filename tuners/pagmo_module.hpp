#pragma once
// Internal: the one entry point of the pagmo module (libtras_pagmo.so, the only code that links
// libpagmo). pagmo_replay.cpp loads it (dlopen) when a pagmo tuner is first made, so a process
// that uses no pagmo tuner never loads libpagmo, whose static initialisers cost ~0.1 s per
// process. The module is found at $TRAS_PAGMO_MODULE, next to the executable, in ../lib/tras
// from it (installed), or at its build-tree path.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "tuners/tuner.hpp"

namespace tras::tuners::detail {

/// One pagmo algorithm as PagmoReplay configured it (pagmo_replay.hpp).
struct PagmoSetup {
  std::string algorithm;
  std::vector<double> lo, hi;
  std::size_t nobj = 1, pop = 0;
  unsigned pop_seed = 0, algo_seed = 0;
  std::map<std::string, double> o;  ///< every option of the algorithm (validated)
};

/// One run from scratch over `generations`: replays (xs, fs) (null: none) and records up to
/// `want` new points into `out`. Throws what pagmo throws, std::logic_error on a replay mismatch.
using PagmoRunFn = void (*)(const PagmoSetup& s, const std::vector<Point>* xs,
                            const std::vector<std::vector<double>>* fs, std::size_t want,
                            unsigned generations, std::vector<Point>& out);
/// The module's exported name of its PagmoRunFn.
inline constexpr const char* kPagmoRunSymbol = "tras_pagmo_run";

}  // namespace tras::tuners::detail
