#pragma once
// Impactor shape: a sphere; Position is its centre.
#include <utility>
#include <vector>

#include "pdimpact/contact/impactor_shape.hpp"
#include "pdimpact/contact/shapes/profile.hpp"
#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"

namespace pdimpact {

struct SphereShape {
  static const char* name() { return "Sphere"; }
  static input::SchemaPtr schema() {
    return std::make_shared<input::Schema>("A sphere; Position is its centre.");
  }
  static void read(const input::Section&, ImpactorShape&) {}
  static double volume(const ImpactorShape& s) {
    return 4.0 / 3.0 * impactor_geometry::kPi * s.radius * s.radius * s.radius;
  }
  /// From the nose centre back to the rear, along the axis.
  static double rear(const ImpactorShape& s) { return s.radius; }
  static ImpactorProfile profile(const ImpactorShape& s) {
    ImpactorProfile p;
    impactor_geometry::add_arc(p, 0, 0, s.radius, 0, impactor_geometry::kPi,
                               2 * impactor_geometry::kArcSegments);
    return p;
  }
  KOKKOS_INLINE_FUNCTION static double penetration(const ImpactorShape& s, const double p[3],
                                                   const double a[3], double n[3]) {
    using namespace impactor_geometry;
    const AxialPoint q = axial_point(p, a);
    return sphere_depth(p, a, q, 0, 0, s.radius, n);
  }
};

}  // namespace pdimpact
