// The bytes of a cluster (cluster/wire.hpp) and the batch split they carry (engine/batch.hpp):
// specs and scores survive the trip bit for bit, a short message is refused, and any partition
// of a batch's runs assembled in order scores exactly as one evaluateBatch.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "cluster/session.hpp"
#include "cluster/wire.hpp"
#include "engine/batch.hpp"
#include "engine/campaign.hpp"
#include "tests/engine/batch_slices.hpp"

namespace {
using namespace tras;
const std::string kSrc = TRAS_SOURCE_DIR;

engine::ControllerSpec spec(const std::string& name) {
  return engine::controllerSpec(
      config::loadControllerFile(kSrc + "/scenarios/controllers/" + name));
}

std::vector<char> bytesOf(const engine::ControllerSpec& c) {
  cluster::Writer w;
  cluster::write(w, c);
  return w.bytes();
}

TEST(Wire, ControllerSpecsRoundTripBitForBit) {
  for (const char* f : {"dilqrc_paper.yaml", "dilqrc_coupled.yaml", "ccpidc_manual.yaml",
                        "dilqrc_paper_qi_explicit.yaml"}) {
    const engine::ControllerSpec a = spec(f);
    const std::vector<char> bytes = bytesOf(a);
    cluster::Reader r(bytes.data(), bytes.size());
    const engine::ControllerSpec b = cluster::readControllerSpec(r);
    EXPECT_TRUE(r.done()) << f;
    EXPECT_EQ(bytesOf(b), bytes) << f;  // every field carried is read back the same
    ASSERT_EQ(b.planes.size(), a.planes.size()) << f;
    EXPECT_EQ(b.kind, a.kind) << f;
    EXPECT_EQ(b.Ts, a.Ts) << f;
    for (std::size_t j = 0; j < a.planes.size(); ++j) {
      EXPECT_EQ(b.planes[j].key, a.planes[j].key);
      EXPECT_TRUE((b.planes[j].design.A.array() == a.planes[j].design.A.array()).all());
      EXPECT_TRUE((b.planes[j].design.Q.array() == a.planes[j].design.Q.array()).all());
      EXPECT_EQ(b.planes[j].design.R, a.planes[j].design.R);
      EXPECT_EQ(b.planes[j].trim.u0, a.planes[j].trim.u0);
      EXPECT_EQ(b.planes[j].runtime.Kb, a.planes[j].runtime.Kb);
    }
    EXPECT_EQ(b.coupled.has_value(), a.coupled.has_value()) << f;
    if (a.coupled) {
      EXPECT_TRUE((b.coupled->design.R.array() == a.coupled->design.R.array()).all());
    }
    EXPECT_EQ(b.ccpidc.h_to_uh.kp, a.ccpidc.h_to_uh.kp) << f;
  }
}

TEST(Wire, ScenarioScoreRoundTripAndShortMessageRefused) {
  engine::ScenarioScore s;
  s.status = engine::CandidateStatus::RunFailed;
  s.failure = "end stop at t = 3.2 s";
  s.horizontal = {1.25, 3.5, 0.125, 7.0};
  s.vertical.st = std::numeric_limits<double>::infinity();
  s.cost = 0.1 + 0.2;
  s.requirements.amount[1] = 2.5e-17;
  cluster::Writer w;
  cluster::write(w, s);
  cluster::Reader r(w.bytes().data(), w.bytes().size());
  const engine::ScenarioScore t = cluster::readScenarioScore(r);
  EXPECT_TRUE(r.done());
  EXPECT_EQ(t.status, s.status);
  EXPECT_EQ(t.failure, s.failure);
  EXPECT_EQ(t.horizontal.iae, 0.125);
  EXPECT_EQ(t.vertical.st, s.vertical.st);
  EXPECT_EQ(t.cost, s.cost);
  EXPECT_EQ(t.requirements.amount[1], 2.5e-17);
  for (std::size_t n = 0; n < w.bytes().size(); ++n) {
    cluster::Reader shortr(w.bytes().data(), n);
    EXPECT_THROW(cluster::readScenarioScore(shortr), std::runtime_error) << n << " bytes";
  }
}

TEST(BatchSlices, PartsCoverInOrder) {
  for (std::size_t total : {0u, 1u, 5u, 48u, 97u})
    for (std::size_t parts : {1u, 2u, 3u, 7u}) {
      std::size_t next = 0, lo = total, hi = 0;
      for (std::size_t r = 0; r < parts; ++r) {
        const auto [b, e] = engine::slicePart(total, parts, r);
        EXPECT_EQ(b, next);
        lo = std::min(lo, e - b), hi = std::max(hi, e - b);
        next = e;
      }
      EXPECT_EQ(next, total);
      EXPECT_LE(hi - lo, 1u);
    }
}

// A robust context (3 sampled models: 3 runs per candidate) and a batch with a design failure:
// every partition, each slice evaluated on its own candidates as a worker does, gives the
// scores of evaluateBatch bit for bit.
TEST(BatchSlices, AnyPartitionScoresAsOneBatch) {
  config::CampaignFile c = engine::loadCampaign(kSrc + "/scenarios/campaigns/paper_robust.yaml");
  c.uncertainty.models = 3;
  const engine::CampaignContext ctx = engine::prepareContext(c);
  const std::size_t s = ctx.scenarios.size();
  ASSERT_EQ(s, 3u);
  const engine::ControllerSpec base = engine::controllerSpec(c.base);
  const std::vector<config::SearchParameter> ps{c.search[0], c.search[1]};
  std::vector<engine::ControllerSpec> batch;
  for (int i = 0; i < 5; ++i)
    batch.push_back(engine::applyParameters(
        base, ps, std::vector<double>{c.search[0].lower * std::pow(4.0, i), 0.2 + 0.5 * i}));
  batch[2].planes[0].design.R = -1;  // no Riccati solution: a design failure
  const auto whole = engine::evaluateBatch(batch, ctx, engine::Phase::Horizontal, 2);
  ASSERT_EQ(whole[2].status, engine::CandidateStatus::DesignFailed);
  for (std::size_t parts : {2u, 3u, 4u, 15u}) {
    const auto got = test::evaluateBySlices(batch, ctx, engine::Phase::Horizontal, parts, 1);
    ASSERT_EQ(got.size(), whole.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i].cost, whole[i].cost) << parts << " parts, candidate " << i;
      EXPECT_EQ(got[i].violation, whole[i].violation);
      EXPECT_EQ(got[i].status, whole[i].status);
      EXPECT_EQ(got[i].model_costs, whole[i].model_costs);
      for (std::size_t j = 0; j < s; ++j)
        EXPECT_EQ(got[i].scenarios[j].horizontal.iae, whole[i].scenarios[j].horizontal.iae);
    }
  }
}

TEST(BatchSlices, DispatcherReceivesTheBatch) {
  std::size_t seen = 0;
  engine::setBatchDispatch([&seen](const auto& cands, const auto&, auto, int) {
    seen = cands.size();
    return std::vector<engine::CandidateScore>(cands.size());
  });
  const config::CampaignFile c = engine::loadCampaign(kSrc + "/scenarios/campaigns/paper.yaml");
  const engine::CampaignContext ctx = engine::prepareContext(c);
  EXPECT_EQ(ctx.source, c.file);
  const auto got =
      engine::evaluateBatch({engine::controllerSpec(c.base)}, ctx, engine::Phase::Joint, 1);
  engine::setBatchDispatch({});
  EXPECT_EQ(seen, 1u);
  EXPECT_EQ(got.size(), 1u);
}

}  // namespace
