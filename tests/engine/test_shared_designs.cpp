// The plane every candidate of a batch shares is designed once (engine/shared_designs): the
// batch's scores are those of the serial scorer, bit for bit, and only that plane is shared.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/batch.hpp"
#include "engine/campaign.hpp"
#include "engine/shared_designs.hpp"

namespace {
using namespace tras;
const std::string kSrc = TRAS_SOURCE_DIR;

TEST(SharedDesigns, FixedPlaneSharedAndScoresBitIdentical) {
  const config::CampaignFile c = engine::loadCampaign(kSrc + "/scenarios/campaigns/paper.yaml");
  const engine::CampaignContext ctx = engine::prepareContext(c);
  const engine::ControllerSpec base = engine::controllerSpec(c.base);
  const std::vector<config::SearchParameter> ps{c.search[0], c.search[1]};  // horizontal Q11, R
  std::vector<engine::ControllerSpec> batch;
  for (int i = 0; i < 6; ++i) {
    const std::vector<double> v{c.search[0].lower * std::pow(3.0, i), c.search[1].lower * (1 + i)};
    batch.push_back(engine::applyParameters(base, ps, v));
  }
  const engine::SharedDesigns shared(batch);
  EXPECT_EQ(shared.plane(batch[0], 0), nullptr);  // the tuned plane differs per candidate
  const control::PlaneDesign* v = shared.plane(batch[3], 1);
  ASSERT_NE(v, nullptr);
  const control::PlaneDesign fresh = control::designPlane(batch[3].planes[1].design);
  EXPECT_EQ(v->Ke, fresh.Ke);
  EXPECT_TRUE((v->K.array() == fresh.K.array()).all());
  EXPECT_TRUE((v->L.array() == fresh.L.array()).all());

  const auto scores = engine::evaluateBatch(batch, ctx, engine::Phase::Horizontal, 2);
  ASSERT_EQ(scores.size(), batch.size());
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const auto serial = engine::scoreCandidate(batch[i], ctx, engine::Phase::Horizontal);
    EXPECT_EQ(scores[i].cost, serial.cost) << "candidate " << i;
    EXPECT_EQ(scores[i].scenarios[0].horizontal.iae, serial.scenarios[0].horizontal.iae);
    EXPECT_EQ(scores[i].scenarios[0].vertical.st, serial.scenarios[0].vertical.st);
  }
  // A candidate whose vertical plane differs is not served the shared design.
  engine::ControllerSpec other = batch[0];
  other.planes[1].design.R *= 2;
  EXPECT_EQ(shared.plane(other, 1), nullptr);
}

}  // namespace
