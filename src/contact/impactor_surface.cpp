#include "pdimpact/contact/impactor_surface.hpp"

#include <cmath>
#include <utility>

namespace pdimpact {
namespace {

/// (axial, radial) points from the nose tip to the rear centre, each once.
std::vector<std::pair<double, double>> profile(const ImpactorShape& s) {
  std::vector<std::pair<double, double>> distinct;  // a zero edge radius repeats a point
  for (const auto& q : shape_profile(s)) {
    if (distinct.empty() || std::hypot(q.first - distinct.back().first,
                                       q.second - distinct.back().second) > 1e-12 * s.radius) {
      distinct.push_back(q);
    }
  }
  return distinct;
}

}  // namespace

SurfaceMesh impactor_surface(const ImpactorShape& shape, const std::array<double, 3>& axis,
                             int segments) {
  // A right-handed frame (u, w, axis): u x w = axis, so that the facets face outwards.
  const auto& a = axis;
  int least = 0;
  for (int d = 1; d < 3; ++d) least = std::fabs(a[d]) < std::fabs(a[least]) ? d : least;
  std::array<double, 3> e{0, 0, 0};
  e[least] = 1;
  std::array<double, 3> u = {a[1] * e[2] - a[2] * e[1], a[2] * e[0] - a[0] * e[2],
                             a[0] * e[1] - a[1] * e[0]};
  const double norm = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  for (double& c : u) c /= norm;
  const std::array<double, 3> w = {a[1] * u[2] - a[2] * u[1], a[2] * u[0] - a[0] * u[2],
                                   a[0] * u[1] - a[1] * u[0]};

  SurfaceMesh mesh;
  const double pole_tolerance = 1e-12 * shape.radius;
  std::vector<int> first;  // each profile point's first vertex
  std::vector<bool> pole;  // on the axis: one vertex instead of a ring
  for (const auto& [t, r] : profile(shape)) {
    first.push_back(static_cast<int>(mesh.points.size() / 3));
    pole.push_back(r <= pole_tolerance);
    const int ring = pole.back() ? 1 : segments;
    for (int j = 0; j < ring; ++j) {
      const double phi = 2 * impactor_geometry::kPi * j / segments;
      for (int d = 0; d < 3; ++d) {
        mesh.points.push_back(t * a[d] + r * (std::cos(phi) * u[d] + std::sin(phi) * w[d]));
      }
    }
  }
  auto facet = [&](int p, int q, int r) { mesh.triangles.insert(mesh.triangles.end(), {p, q, r}); };
  for (std::size_t k = 0; k + 1 < first.size(); ++k) {
    for (int j = 0; j < segments; ++j) {
      const int next = (j + 1) % segments;
      const int front_j = first[k] + (pole[k] ? 0 : j),
                front_next = first[k] + (pole[k] ? 0 : next);
      const int back_j = first[k + 1] + (pole[k + 1] ? 0 : j),
                back_next = first[k + 1] + (pole[k + 1] ? 0 : next);
      if (!pole[k + 1]) facet(front_j, back_j, back_next);
      if (!pole[k]) facet(front_j, back_next, front_next);
    }
  }
  return mesh;
}

}  // namespace pdimpact
