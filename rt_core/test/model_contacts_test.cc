#include "liftsim/rt_core/model_contacts.h"

#include <gtest/gtest.h>

#include "test_models.h"

namespace liftsim {
namespace {

TEST(ModelContacts, PayloadBoxesHullBoxesAndTheSeabed) {
  Model m = testing::FloatingCraneModel();
  m.payloads.push_back(MakeBoxPayload("second", Vec3(2, 2, 2), 5e3));
  SeaEnvironment env;
  env.water_depth_m = 80.0;
  m.sea = MakeCalmSea(env);
  const contact::ContactGeometry g = MakeModelContacts(m, {0.3, 0.4});
  ASSERT_EQ(g.shapes.size(), 4u);  // 2 payloads, the hull, the seabed
  EXPECT_EQ(g.shapes[0].name, "payload:box");
  EXPECT_EQ(g.shapes[0].body, PayloadContactBody(0));
  EXPECT_TRUE(g.shapes[0].half_extents_m.isApprox(Vec3(2, 2, 1)));
  EXPECT_EQ(g.shapes[2].name, "vessel:osv");
  EXPECT_EQ(g.shapes[2].body, VesselContactBody(0));
  const BoxHull& hull = m.vessels[0].hull;
  // The box spans keel (-draft) to deck (depth - draft) in V.
  EXPECT_DOUBLE_EQ(g.shapes[2].X_BS.p_AB.z() + g.shapes[2].half_extents_m.z(),
                   hull.depth_m - hull.draft_m);
  EXPECT_DOUBLE_EQ(g.shapes[2].X_BS.p_AB.z() - g.shapes[2].half_extents_m.z(), -hull.draft_m);
  EXPECT_EQ(g.shapes[3].kind, contact::ShapeKind::kPlane);
  EXPECT_DOUBLE_EQ(g.shapes[3].plane_offset_m, -80.0);
  // Each payload with the hull and the seabed, and the payloads with each other.
  ASSERT_EQ(g.pairs.size(), 5u);
  for (const contact::PairDesc& p : g.pairs) {
    EXPECT_DOUBLE_EQ(p.restitution, 0.3);
    EXPECT_DOUBLE_EQ(p.friction, 0.4);
  }
  EXPECT_EQ(contact::ValidateContactGeometry(g), "");
  m.contacts = g;
  EXPECT_EQ(FinalizeModel(&m), "");
}

TEST(ModelContacts, DeepWaterHasNoSeabed) {
  const Model m = testing::FloatingCraneModel();
  const contact::ContactGeometry g = MakeModelContacts(m, {});
  ASSERT_EQ(g.shapes.size(), 2u);
  EXPECT_EQ(g.pairs.size(), 1u);
}

TEST(ModelContacts, ShapeOnAMissingBodyIsAnError) {
  Model m = testing::FixedCraneModel();
  m.contacts = MakeModelContacts(testing::FloatingCraneModel(), {});  // has a vessel shape
  const std::string e = FinalizeModel(&m);
  EXPECT_NE(e.find("vessel:osv"), std::string::npos) << e;
}

// Ground boxes (a quay) are world shapes paired with every payload.
TEST(ModelContacts, GroundBoxesAreWorldShapesPairedWithThePayloads) {
  Model m = testing::FixedCraneModel();
  GroundBox quay;
  quay.id = "quay";
  quay.X_WS.p_AB = Vec3(10.0, 0.0, -1.0);
  quay.size_m = Vec3(40.0, 30.0, 6.0);
  const contact::ContactGeometry g = MakeModelContacts(m, {0.2, 0.5}, true, {quay});
  ASSERT_EQ(g.shapes.size(), 2u);  // the payload and the quay (calm deep sea: no seabed)
  EXPECT_EQ(g.shapes[1].name, "ground:quay");
  EXPECT_EQ(g.shapes[1].body, kWorldContactBody);
  EXPECT_EQ(g.shapes[1].kind, contact::ShapeKind::kBox);
  EXPECT_TRUE(g.shapes[1].X_BS.p_AB.isApprox(Vec3(10.0, 0.0, -1.0)));
  EXPECT_TRUE(g.shapes[1].half_extents_m.isApprox(Vec3(20.0, 15.0, 3.0)));
  ASSERT_EQ(g.pairs.size(), 1u);
  EXPECT_EQ(g.pairs[0].shape_a, 0);
  EXPECT_EQ(g.pairs[0].shape_b, 1);
  EXPECT_DOUBLE_EQ(g.pairs[0].friction, 0.5);
  EXPECT_EQ(contact::ValidateContactGeometry(g), "");
}

}  // namespace
}  // namespace liftsim
