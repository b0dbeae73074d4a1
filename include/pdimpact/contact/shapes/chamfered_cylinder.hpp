#pragma once
// Impactor shape: a flat-ended cylinder whose face edge is cut by a 45-degree chamfer of leg c
// (the fragment-simulating projectiles of STANAG 2920 / MIL-DTL-46593 are chamfered cylinders);
// Position is the centre of the face. In the (t, r) half-plane the solid is the convex polygon
// -L <= t <= 0, r <= R, r + t <= R - c, so a point's depth is its least distance to those four
// sides, each with its own outward normal.
#include "pdimpact/contact/impactor_shape.hpp"
#include "pdimpact/contact/shapes/profile.hpp"
#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"

namespace pdimpact {

struct ChamferedCylinderShape {
  static const char* name() { return "Chamfered Cylinder"; }
  static input::SchemaPtr schema() {
    auto s = std::make_shared<input::Schema>(
        "A cylinder with a flat face whose edge is cut by a 45-degree chamfer (a fragment-"
        "simulating projectile); Position is the centre of the face.");
    s->quantity("Length", units::kLength, "Cylinder length behind the face", "", input::positive(),
                true)
        .quantity("Chamfer", units::kLength,
                  "Leg of the 45-degree chamfer, along the axis and radially", "",
                  input::positive(), true);
    return s;
  }
  static void read(const input::Section& in, ImpactorShape& s) {
    s.length = in.quantity("Length", units::kLength);
    s.edge = in.quantity("Chamfer", units::kLength);
    if (!(s.edge < s.radius) || s.edge > s.length) {
      in.fail("Chamfer", "must be less than the Radius and at most the Length");
    }
  }
  static double volume(const ImpactorShape& s) {
    // Pappus: the chamfer removes a right triangle of legs c, its centroid at R - c/3.
    const double r = s.radius, c = s.edge;
    return impactor_geometry::kPi * r * r * s.length -
           2 * impactor_geometry::kPi * (r - c / 3) * 0.5 * c * c;
  }
  static double rear(const ImpactorShape& s) { return s.length; }
  static ImpactorProfile profile(const ImpactorShape& s) {
    return {
        {0, 0}, {0, s.radius - s.edge}, {-s.edge, s.radius}, {-s.length, s.radius}, {-s.length, 0}};
  }
  KOKKOS_INLINE_FUNCTION static double penetration(const ImpactorShape& s, const double p[3],
                                                   const double a[3], double n[3]) {
    using namespace impactor_geometry;
    const AxialPoint q = axial_point(p, a);
    constexpr double kHalfRoot2 = 0.70710678118654752440;
    // The four sides: face (t = 0), side (r = R), rear (t = -L), chamfer (r + t = R - c).
    const double depth[4] = {-q.t, s.radius - q.r, q.t + s.length,
                             kHalfRoot2 * (s.radius - s.edge - q.r - q.t)};
    int k = 0;
    for (int j = 1; j < 4; ++j) k = depth[j] < depth[k] ? j : k;
    for (int d = 0; d < 3; ++d) {
      n[d] = k == 0   ? a[d]
             : k == 1 ? q.radial[d]
             : k == 2 ? -a[d]
                      : kHalfRoot2 * (a[d] + q.radial[d]);
    }
    return depth[k];
  }
};

}  // namespace pdimpact
