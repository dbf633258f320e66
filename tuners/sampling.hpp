#pragma once
// Baselines: uniform random search and Latin-hypercube sampling. Each batch holds `batch`
// points (option, default 50; the last batch is cut to the budget). For "lhs" every batch is a
// Latin hypercube of its own size: per dimension the range is cut into m equal strata, each
// stratum holds exactly one point (random position inside it), strata matched at random across
// dimensions. Both run until the budget is spent.
//
// Options: batch (50).
#include "tuners/detail.hpp"
#include "tuners/tuner.hpp"

namespace tras::tuners {

class RandomTuner : public Tuner {
 public:
  RandomTuner(const Box& box, const Settings& settings);
  std::string name() const override { return "random"; }

 protected:
  std::vector<Point> propose(std::size_t limit) override;
  void observe(const std::vector<Point>&, const std::vector<double>&,
               const std::vector<double>&) override {}
  bool finished() const override { return false; }

 private:
  detail::Rng rng_;
  std::size_t batch_;
};

class LhsTuner : public Tuner {
 public:
  LhsTuner(const Box& box, const Settings& settings);
  std::string name() const override { return "lhs"; }

 protected:
  std::vector<Point> propose(std::size_t limit) override;
  void observe(const std::vector<Point>&, const std::vector<double>&,
               const std::vector<double>&) override {}
  bool finished() const override { return false; }

 private:
  detail::Rng rng_;
  std::size_t batch_;
};

}  // namespace tras::tuners
