#pragma once
// The contact geometry a scenario gets by default from its bodies' main dimensions: each payload
// its box, each vessel the box of its hull from keel to deck (its deck and sides), the seabed a
// plane at the sea's depth, and the ground boxes given (quays, a yard); pairs: every payload with
// every vessel, the seabed and every other payload. Build-time.

#include <string>
#include <vector>

#include "liftsim/rt_core/contact/contact_geometry.h"
#include "liftsim/rt_core/model.h"

namespace liftsim {

struct ContactMaterial {
  double restitution = 0.2;  // e of the papers' impact law (steel on a timber-covered deck: low)
  double friction = 0.3;     // Coulomb mu, steel on wood or steel, dry
};

// A fixed solid box of the world: a quay, a yard's ground, a dock wall (pose of its centre in W,
// edge lengths along its axes).
struct GroundBox {
  std::string id;
  RigidTransform X_WS;
  Vec3 size_m = Vec3::Zero();
};

// Names: "payload:<id>", "vessel:<id>", "seabed", "ground:<id>". A vessel without main dimensions
// (hull length 0) gets no shape; the seabed only where model.sea has a finite depth (and
// `seabed` is set). Ground boxes are on the world body and pair with every payload, as the
// seabed does.
contact::ContactGeometry MakeModelContacts(const Model& model, const ContactMaterial& material,
                                           bool seabed = true,
                                           const std::vector<GroundBox>& ground = {});

}  // namespace liftsim
