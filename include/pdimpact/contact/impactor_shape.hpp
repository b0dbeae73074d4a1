#pragma once
// The impactor's solid: its dimensions and its shape's index in the registry
// (contact/impactor_shapes.hpp), in a frame whose origin is the nose centre and whose axis
// points in the flight direction. Axisymmetric shapes share the geometry helpers below: a
// point's axial and radial coordinates, and the depths below a sphere's and a cylinder's
// surfaces.
#include "pdimpact/core/math.hpp"

namespace pdimpact {

struct ImpactorShape {
  int type = 0;       // index of the shape in ImpactorShapes (impactor_shapes.hpp)
  double radius = 0;  // of the sphere or cylinder [m]
  double length = 0;  // cylinder length behind the nose centre [m]
  double edge = 0;    // the face edge's fillet radius or chamfer leg [m]

  /// Penetration depth of the point p (relative to the nose centre; `axis` the unit flight
  /// direction): > 0 inside, with `normal` the outward unit normal at the nearest surface point.
  /// Defined with the registry (impactor_shapes.hpp).
  KOKKOS_INLINE_FUNCTION double penetration(const double p[3], const double axis[3],
                                            double normal[3]) const;
};

namespace impactor_geometry {

/// p in the shape's axisymmetric frame: t along the axis (+ forward), r off it, and the unit
/// radial direction (0 on the axis).
struct AxialPoint {
  double t, r;
  double radial[3];
};

KOKKOS_INLINE_FUNCTION AxialPoint axial_point(const double p[3], const double a[3]) {
  AxialPoint q;
  q.t = p[0] * a[0] + p[1] * a[1] + p[2] * a[2];
  const double radial[3] = {p[0] - q.t * a[0], p[1] - q.t * a[1], p[2] - q.t * a[2]};
  q.r = sqrt_(radial[0] * radial[0] + radial[1] * radial[1] + radial[2] * radial[2]);
  for (int k = 0; k < 3; ++k) q.radial[k] = q.r > 0 ? radial[k] / q.r : 0;
  return q;
}

/// Depth of p below the sphere of radius `rad` about the circle point at axial cx, radial cr
/// (cr = 0: a point on the axis), with its outward normal.
KOKKOS_INLINE_FUNCTION double sphere_depth(const double p[3], const double a[3],
                                           const AxialPoint& q, double cx, double cr, double rad,
                                           double n[3]) {
  const double d3[3] = {p[0] - cx * a[0] - cr * q.radial[0], p[1] - cx * a[1] - cr * q.radial[1],
                        p[2] - cx * a[2] - cr * q.radial[2]};
  const double d = sqrt_(d3[0] * d3[0] + d3[1] * d3[1] + d3[2] * d3[2]);
  for (int k = 0; k < 3; ++k) n[k] = d > 0 ? d3[k] / d : a[k];
  return rad - d;
}

/// The nearer of the cylinder's side (depth `depth_side`) and its rear face at t = -length.
KOKKOS_INLINE_FUNCTION double side_or_back_depth(const AxialPoint& q, const double a[3],
                                                 double length, double depth_side, double n[3]) {
  const double depth_back = q.t + length;
  if (depth_side < depth_back) {
    for (int k = 0; k < 3; ++k) n[k] = q.radial[k];
    return depth_side;
  }
  for (int k = 0; k < 3; ++k) n[k] = -a[k];
  return depth_back;
}

}  // namespace impactor_geometry
}  // namespace pdimpact
