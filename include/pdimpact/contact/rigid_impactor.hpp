#pragma once
// A rigid impactor (translation only) in penalty contact with the nodes: a node inside the
// impactor's surface by a depth d is pushed out along the surface normal by k d, and the
// reaction moves the impactor. Shapes: sphere, flat-faced cylinder with an edge radius,
// cylinder with a hemispherical nose.
#include <array>
#include <string>

#include "pdimpact/core/math.hpp"
#include "pdimpact/core/types.hpp"
#include "pdimpact/input/deck.hpp"
#include "pdimpact/input/schema.hpp"

namespace pdimpact {

/// The impactor's solid, in a frame whose origin is the nose centre (sphere centre, hemisphere
/// centre, or centre of the flat face) and whose axis points in the flight direction.
struct ImpactorShape {
  enum class Type { Sphere, FlatCylinder, HemisphericalCylinder };
  Type type = Type::Sphere;
  double radius = 0;
  double length = 0;       // cylinder length behind the nose centre
  double edge_radius = 0;  // FlatCylinder: fillet radius of the face edge

  /// Penetration depth of the point p (relative to the nose centre; `axis` the unit flight
  /// direction): > 0 inside, with `normal` the outward unit normal at the nearest surface point.
  KOKKOS_INLINE_FUNCTION double penetration(const double p[3], const double axis[3],
                                            double normal[3]) const;
};

struct RigidImpactor {
  ImpactorShape shape;
  double mass = 0;                   // [kg]
  std::array<double, 3> position{};  // nose centre [m]
  std::array<double, 3> velocity{};  // [m/s]
  std::array<double, 3> axis{};      // unit flight direction of the nose
  double contact_stiffness = 0;      // penalty stiffness per node [N/m]
  double friction = 0;               // Coulomb coefficient
  std::array<double, 3> force{};     // contact force on the impactor, last evaluation [N]
  double contact_energy = 0;         // sum k d^2 / 2 [J]

  double kinetic_energy() const;
};

input::SchemaPtr impactor_schema();
/// `default_stiffness` [N/m] is used when the deck gives no Contact Stiffness.
RigidImpactor read_impactor(const input::Section& s, double default_stiffness);

/// Adds the contact force densities to the first `count` (owned) nodes' `force` and sets the
/// impactor's force and contact energy, summed over all ranks (collective) in global node order
/// (`global_id`), so the impactor's motion depends on neither the threads nor the ranks.
void apply_contact(RigidImpactor& impactor, const VectorField& y, const VectorField& v,
                   const ScalarField& volume, const VectorField& force, int count,
                   const IndexField& global_id);

// ---- inline geometry ----

KOKKOS_INLINE_FUNCTION double ImpactorShape::penetration(const double p[3], const double a[3],
                                                         double n[3]) const {
  const double t = p[0] * a[0] + p[1] * a[1] + p[2] * a[2];  // along the axis, + forward
  double radial[3] = {p[0] - t * a[0], p[1] - t * a[1], p[2] - t * a[2]};
  const double r = sqrt_(radial[0] * radial[0] + radial[1] * radial[1] + radial[2] * radial[2]);
  const double unit_radial[3] = {r > 0 ? radial[0] / r : 0, r > 0 ? radial[1] / r : 0,
                                 r > 0 ? radial[2] / r : 0};
  auto sphere = [&](double cx, double cr, double rad) {
    // Point relative to a circle point at axial cx, radial cr (cr = 0: the centre).
    const double q[3] = {p[0] - cx * a[0] - cr * unit_radial[0],
                         p[1] - cx * a[1] - cr * unit_radial[1],
                         p[2] - cx * a[2] - cr * unit_radial[2]};
    const double d = sqrt_(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    for (int k = 0; k < 3; ++k) n[k] = d > 0 ? q[k] / d : a[k];
    return rad - d;
  };
  auto side_or_back = [&](double depth_side) {
    const double depth_back = t + length;
    if (depth_side < depth_back) {
      for (int k = 0; k < 3; ++k) n[k] = unit_radial[k];
      return depth_side;
    }
    for (int k = 0; k < 3; ++k) n[k] = -a[k];
    return depth_back;
  };
  if (type == Type::Sphere) return sphere(0, 0, radius);
  if (t < -length) return -1.0;  // behind the cylinder
  switch (type) {
    case Type::Sphere:
      break;
    case Type::HemisphericalCylinder:
      if (t >= 0) return sphere(0, 0, radius);
      return side_or_back(radius - r);
    case Type::FlatCylinder: {
      if (t > 0) return -t;
      const double core = radius - edge_radius;
      if (r > core && t > -edge_radius) return sphere(-edge_radius, core, edge_radius);
      const double depth_face = -t;
      const double depth = side_or_back(radius - r);
      if (depth_face < depth) {
        for (int k = 0; k < 3; ++k) n[k] = a[k];
        return depth_face;
      }
      return depth;
    }
  }
  return -1.0;
}

}  // namespace pdimpact
