#pragma once
// Impactor shape: a cylinder with a flat face and a rounded edge; Position is the centre of the
// face.
#include "pdimpact/contact/impactor_shape.hpp"
#include "pdimpact/contact/shapes/profile.hpp"
#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"

namespace pdimpact {

struct FlatCylinderShape {
  static const char* name() { return "Flat Cylinder"; }
  static input::SchemaPtr schema() {
    auto s = std::make_shared<input::Schema>(
        "A cylinder with a flat face and a rounded edge; Position is the centre of the face.");
    s->quantity("Length", units::kLength, "Cylinder length behind the face", "", input::positive(),
                true)
        .quantity("Edge Radius", units::kLength, "Fillet radius of the face's edge", "0 m",
                  input::non_negative());
    return s;
  }
  static void read(const input::Section& in, ImpactorShape& s) {
    s.length = in.quantity("Length", units::kLength);
    s.edge = in.quantity("Edge Radius", units::kLength);
    if (s.edge > s.radius || s.edge > s.length) {
      in.fail("Edge Radius", "must not exceed the Radius or the Length");
    }
  }
  static double volume(const ImpactorShape& s) {
    // Pappus: the fillet removes a spandrel of area (1 - pi/4) e^2 whose centroid lies
    // e (10 - 3 pi) / (12 - 3 pi) inside the cylinder's edge.
    const double r = s.radius, e = s.edge;
    const double centroid =
        r - e * (10 - 3 * impactor_geometry::kPi) / (12 - 3 * impactor_geometry::kPi);
    return impactor_geometry::kPi * r * r * s.length -
           2 * impactor_geometry::kPi * centroid * (1 - impactor_geometry::kPi / 4) * e * e;
  }
  static double rear(const ImpactorShape& s) { return s.length; }
  static ImpactorProfile profile(const ImpactorShape& s) {
    ImpactorProfile p;
    p.emplace_back(0, 0);
    impactor_geometry::add_arc(p, -s.edge, s.radius - s.edge, s.edge, 0, impactor_geometry::kPi / 2,
                               s.edge > 0 ? impactor_geometry::kArcSegments : 0);
    p.emplace_back(-s.length, s.radius);
    p.emplace_back(-s.length, 0);
    return p;
  }
  KOKKOS_INLINE_FUNCTION static double penetration(const ImpactorShape& s, const double p[3],
                                                   const double a[3], double n[3]) {
    using namespace impactor_geometry;
    const AxialPoint q = axial_point(p, a);
    if (q.t < -s.length) return -1.0;  // behind the cylinder
    if (q.t > 0) return -q.t;
    const double core = s.radius - s.edge;
    if (q.r > core && q.t > -s.edge) return sphere_depth(p, a, q, -s.edge, core, s.edge, n);
    const double depth_face = -q.t;
    const double depth = side_or_back_depth(q, a, s.length, s.radius - q.r, n);
    if (depth_face < depth) {
      for (int k = 0; k < 3; ++k) n[k] = a[k];
      return depth_face;
    }
    return depth;
  }
};

}  // namespace pdimpact
