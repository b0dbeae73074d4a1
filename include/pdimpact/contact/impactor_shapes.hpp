#pragma once
// The registry of impactor shapes. Each shape is one header in contact/shapes/ (its deck name
// and parameters, how it reads them, its volume, the distance from its nose centre to its rear,
// its output profile and its penetration depth); adding one is that file, its #include and its
// entry in ImpactorShapes. What the rest of the code asks of a shape goes through the
// functions below, which dispatch on ImpactorShape::type (the shape's index in the list).
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "pdimpact/contact/impactor_shape.hpp"
#include "pdimpact/contact/shapes/chamfered_cylinder.hpp"
#include "pdimpact/contact/shapes/flat_cylinder.hpp"
#include "pdimpact/contact/shapes/hemispherical_cylinder.hpp"
#include "pdimpact/contact/shapes/sphere.hpp"

namespace pdimpact {

template <class... Shapes>
struct ShapeList {
  static constexpr int size = sizeof...(Shapes);
};

using ImpactorShapes =
    ShapeList<SphereShape, FlatCylinderShape, HemisphericalCylinderShape, ChamferedCylinderShape>;

namespace impactor_registry {

template <class Wanted, class First, class... Rest>
constexpr int index_in() {
  if constexpr (std::is_same_v<Wanted, First>) {
    return 0;
  } else {
    return 1 + index_in<Wanted, Rest...>();
  }
}
template <class Wanted, class... Shapes>
constexpr int index_of(ShapeList<Shapes...>) {
  return index_in<Wanted, Shapes...>();
}

/// Calls f(Shape{}) for the shape at `type`.
template <class F, class... Shapes>
KOKKOS_INLINE_FUNCTION void visit(int type, ShapeList<Shapes...>, const F& f) {
  int k = 0;
  ((type == k++ ? (f(Shapes{}), true) : false) || ...);
}

}  // namespace impactor_registry

/// The registry index of shape S (ImpactorShape::type).
template <class S>
constexpr int shape_index() {
  return impactor_registry::index_of<S>(ImpactorShapes{});
}

KOKKOS_INLINE_FUNCTION double ImpactorShape::penetration(const double p[3], const double axis[3],
                                                         double normal[3]) const {
  double depth = -1.0;
  impactor_registry::visit(type, ImpactorShapes{}, [&](auto shape) {
    depth = decltype(shape)::penetration(*this, p, axis, normal);
  });
  return depth;
}

std::string shape_name(const ImpactorShape& s);
double shape_volume(const ImpactorShape& s);
/// From the nose centre back to the impactor's rear, along the axis [m].
double shape_rear(const ImpactorShape& s);
/// (axial, radial) points from the nose tip to the rear centre.
ImpactorProfile shape_profile(const ImpactorShape& s);

}  // namespace pdimpact
