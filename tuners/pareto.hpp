#pragma once
// Pareto fronts of minimised objective vectors: dominance, the non-dominated subset, a pick
// rule, and the inverted generational distance (IGD) used to test a front against a true one.
#include <cstddef>
#include <vector>

namespace tras::tuners {

using Objectives = std::vector<double>;

/// a dominates b: no objective worse, at least one better.
bool dominates(const Objectives& a, const Objectives& b);

/// Indices of the non-dominated vectors among those with every entry finite, sorted by the
/// vectors lexicographically (equal vectors: the first index only).
std::vector<std::size_t> nonDominated(const std::vector<Objectives>& f);

/// The knee: the point nearest (Euclidean) to the utopia point once every objective is
/// normalised to [0, 1] over the front (an objective constant over the front counts 0).
/// weights non-empty: the point minimising Σ w_k·normalised f_k instead. Ties: the lowest
/// index. Empty front: 0. weights of the wrong length: std::invalid_argument.
std::size_t pickPoint(const std::vector<Objectives>& front,
                      const std::vector<double>& weights = {});

/// IGD: the mean over `reference` of the distance to the nearest point of `front` (∞ if empty).
double igd(const std::vector<Objectives>& front, const std::vector<Objectives>& reference);

}  // namespace tras::tuners
