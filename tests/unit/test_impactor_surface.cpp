// The impactor's output surface, for each shape and an oblique flight direction:
// - every vertex lies on the shape's surface (the contact's own penetration depth);
// - the mesh is closed and consistently oriented (each directed edge once, its reverse once);
// - the volume it encloses (divergence theorem) is below the solid's closed-form volume and
//   within 3 % of it (facets inscribed: 0.6 % around the axis at 32 segments, 0.4-1.3 % along
//   the profile's 8 segments per quarter circle).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "pdimpact/contact/impactor_shapes.hpp"
#include "pdimpact/contact/impactor_surface.hpp"

namespace pdimpact {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expect_closed_surface_of(const ImpactorShape& shape, double solid_volume) {
  const double s = 1 / std::sqrt(3.0);
  const std::array<double, 3> axis{s, -s, s};
  const SurfaceMesh mesh = impactor_surface(shape, axis);
  const int vertices = static_cast<int>(mesh.points.size() / 3);
  const double a[3] = {axis[0], axis[1], axis[2]};
  // Each vertex moved 1e-9 R towards the solid's middle: inside by about that (a vertex
  // exactly on the rear face is on the contact's "behind" side through round-off).
  const double inset = 1e-9 * shape.radius;
  for (int v = 0; v < vertices; ++v) {
    double q[3], to_middle[3], normal[3], distance = 0;
    for (int d = 0; d < 3; ++d) {
      to_middle[d] = -shape.length / 2 * a[d] - mesh.points[3 * v + d];
      distance += to_middle[d] * to_middle[d];
    }
    for (int d = 0; d < 3; ++d)
      q[d] = mesh.points[3 * v + d] + inset * to_middle[d] / std::sqrt(distance);
    const double depth = shape.penetration(q, a, normal);
    EXPECT_TRUE(depth > 0 && depth <= inset * (1 + 1e-3)) << "vertex " << v << ": " << depth;
  }
  std::map<std::pair<int, int>, int> directed;
  double volume = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); f += 3) {
    const double* p[3];
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[f + k];
      ASSERT_TRUE(v >= 0 && v < vertices);
      p[k] = &mesh.points[3 * v];
      ++directed[{mesh.triangles[f + k], mesh.triangles[f + (k + 1) % 3]}];
    }
    volume += (p[0][0] * (p[1][1] * p[2][2] - p[1][2] * p[2][1]) +
               p[0][1] * (p[1][2] * p[2][0] - p[1][0] * p[2][2]) +
               p[0][2] * (p[1][0] * p[2][1] - p[1][1] * p[2][0])) /
              6;
  }
  for (const auto& [edge, count] : directed) {
    EXPECT_EQ(count, 1) << edge.first << "-" << edge.second;
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << edge.first << "-" << edge.second;
  }
  EXPECT_LT(volume, solid_volume);
  EXPECT_GT(volume, 0.97 * solid_volume);
}

TEST(ImpactorSurface, SphereIsClosedAndOnTheSurface) {
  ImpactorShape ball;
  ball.radius = 0.0127;
  expect_closed_surface_of(ball, 4 * kPi / 3 * std::pow(ball.radius, 3));
}

TEST(ImpactorSurface, HemisphericalCylinderIsClosedAndOnTheSurface) {
  ImpactorShape rod;
  rod.type = shape_index<HemisphericalCylinderShape>();
  rod.radius = 0.00635;
  rod.length = 0.04;
  const double r = rod.radius;
  expect_closed_surface_of(rod, 2 * kPi / 3 * r * r * r + kPi * r * r * rod.length);
}

TEST(ImpactorSurface, FlatCylinderWithAndWithoutEdgeRadius) {
  ImpactorShape punch;
  punch.type = shape_index<FlatCylinderShape>();
  punch.radius = 0.01;
  punch.length = 0.03;
  const double cylinder = kPi * punch.radius * punch.radius * punch.length;
  expect_closed_surface_of(punch, cylinder);
  // The fillet removes the revolved corner (the e x e square less its quarter disc; Pappus).
  punch.edge = 0.002;
  const double e = punch.edge, core = punch.radius - e;
  const double corner_area = e * e * (1 - kPi / 4);
  const double corner_centroid = core + e / (6 * (1 - kPi / 4));
  expect_closed_surface_of(punch, cylinder - 2 * kPi * corner_centroid * corner_area);
}

// The chamfered end is a frustum of radii R - c and R over the length c, the rest a cylinder:
// an independent closed form for the shape's own volume (Pappus on the cut-off triangle).
TEST(ImpactorSurface, ChamferedCylinderIsClosedAndOnTheSurface) {
  ImpactorShape fsp;
  fsp.type = shape_index<ChamferedCylinderShape>();
  fsp.radius = 0.0055;
  fsp.length = 0.0064;
  fsp.edge = 0.0012;
  const double R = fsp.radius, c = fsp.edge;
  const double frustum = kPi * c / 3 * (R * R + R * (R - c) + (R - c) * (R - c));
  const double solid = frustum + kPi * R * R * (fsp.length - c);
  EXPECT_NEAR(shape_volume(fsp), solid, 1e-12 * solid);
  expect_closed_surface_of(fsp, solid);
}

}  // namespace
}  // namespace pdimpact
