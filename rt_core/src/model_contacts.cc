#include "liftsim/rt_core/model_contacts.h"

#include <cmath>

namespace liftsim {

contact::ContactGeometry MakeModelContacts(const Model& model, const ContactMaterial& material,
                                           bool seabed, const std::vector<GroundBox>& ground) {
  contact::ContactGeometry g;
  std::vector<int> payload_shapes, other_shapes;
  for (std::size_t j = 0; j < model.payloads.size() && j < kMaxPayloads; ++j) {
    const PayloadModel& p = model.payloads[j];
    contact::ShapeDesc s;
    s.name = "payload:" + p.id;
    s.kind = contact::ShapeKind::kBox;
    s.body = PayloadContactBody(static_cast<int>(j));
    s.half_extents_m = 0.5 * p.size_m;
    payload_shapes.push_back(static_cast<int>(g.shapes.size()));
    g.shapes.push_back(s);
  }
  for (std::size_t k = 0; k < model.vessels.size() && k < kMaxVessels; ++k) {
    const BoxHull& hull = model.vessels[k].hull;
    if (!(hull.length_m > 0.0 && hull.beam_m > 0.0 && hull.depth_m > 0.0)) continue;
    contact::ShapeDesc s;
    s.name = "vessel:" + model.vessels[k].id;
    s.kind = contact::ShapeKind::kBox;
    s.body = VesselContactBody(static_cast<int>(k));
    // V's origin is at the waterline: the keel at -draft, the deck at depth - draft.
    s.X_BS.p_AB = Vec3(0.0, 0.0, 0.5 * hull.depth_m - hull.draft_m);
    s.half_extents_m = 0.5 * Vec3(hull.length_m, hull.beam_m, hull.depth_m);
    other_shapes.push_back(static_cast<int>(g.shapes.size()));
    g.shapes.push_back(s);
  }
  if (seabed && std::isfinite(model.sea.water_depth_m)) {
    contact::ShapeDesc s;
    s.name = "seabed";
    s.kind = contact::ShapeKind::kPlane;
    s.body = kWorldContactBody;
    s.plane_normal_S = Vec3::UnitZ();
    s.plane_offset_m = -model.sea.water_depth_m;
    other_shapes.push_back(static_cast<int>(g.shapes.size()));
    g.shapes.push_back(s);
  }
  for (const GroundBox& box : ground) {
    contact::ShapeDesc s;
    s.name = "ground:" + box.id;
    s.kind = contact::ShapeKind::kBox;
    s.body = kWorldContactBody;
    s.X_BS = box.X_WS;
    s.half_extents_m = 0.5 * box.size_m;
    other_shapes.push_back(static_cast<int>(g.shapes.size()));
    g.shapes.push_back(s);
  }
  for (std::size_t a = 0; a < payload_shapes.size(); ++a) {
    for (int b : other_shapes)
      g.pairs.push_back({payload_shapes[a], b, material.restitution, material.friction});
    for (std::size_t c = a + 1; c < payload_shapes.size(); ++c)
      g.pairs.push_back(
          {payload_shapes[a], payload_shapes[c], material.restitution, material.friction});
  }
  return g;
}

}  // namespace liftsim
