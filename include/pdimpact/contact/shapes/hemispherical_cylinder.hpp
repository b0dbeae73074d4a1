#pragma once
// Impactor shape: a cylinder with a hemispherical nose (the modified ASTM D8101 projectile);
// Position is the hemisphere's centre.
#include "pdimpact/contact/impactor_shape.hpp"
#include "pdimpact/contact/shapes/profile.hpp"
#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"

namespace pdimpact {

struct HemisphericalCylinderShape {
  static const char* name() { return "Hemispherical Cylinder"; }
  static input::SchemaPtr schema() {
    auto s = std::make_shared<input::Schema>(
        "A cylinder with a hemispherical nose (the modified ASTM D8101 projectile); Position is "
        "the hemisphere's centre.");
    s->quantity("Length", units::kLength, "Cylinder length behind the hemisphere's centre", "",
                input::positive(), true);
    return s;
  }
  static void read(const input::Section& in, ImpactorShape& s) {
    s.length = in.quantity("Length", units::kLength);
  }
  static double volume(const ImpactorShape& s) {
    const double r = s.radius;
    return 2.0 / 3.0 * impactor_geometry::kPi * r * r * r +
           impactor_geometry::kPi * r * r * s.length;
  }
  static double rear(const ImpactorShape& s) { return s.length; }
  static ImpactorProfile profile(const ImpactorShape& s) {
    ImpactorProfile p;
    impactor_geometry::add_arc(p, 0, 0, s.radius, 0, impactor_geometry::kPi / 2,
                               impactor_geometry::kArcSegments);
    p.emplace_back(-s.length, s.radius);
    p.emplace_back(-s.length, 0);
    return p;
  }
  KOKKOS_INLINE_FUNCTION static double penetration(const ImpactorShape& s, const double p[3],
                                                   const double a[3], double n[3]) {
    using namespace impactor_geometry;
    const AxialPoint q = axial_point(p, a);
    if (q.t < -s.length) return -1.0;  // behind the cylinder
    if (q.t >= 0) return sphere_depth(p, a, q, 0, 0, s.radius, n);
    return side_or_back_depth(q, a, s.length, s.radius - q.r, n);
  }
};

}  // namespace pdimpact
