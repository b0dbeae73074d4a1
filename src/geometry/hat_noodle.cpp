#include "pdimpact/geometry/hat_noodle.hpp"

#include <cmath>
#include <stdexcept>

namespace pdimpact {
namespace {

/// The left wedge: the sharp foot P, the arc's tangent points on the flange (T1) and on the web
/// (T2) and its centre C.
struct Wedge {
  double py, t1y, t2y, t2z, cy, cz, radius;
  bool contains(double y, double z) const {
    // Above the flange, on the flange's side of the web line, outside the arc.
    const double wy = t2y - py, wz = t2z;  // along the web from P
    const double side = wy * z - wz * (y - py);
    const double dy = y - cy, dz = z - cz;
    return z > 0 && side > 0 && y > t1y && dy * dy + dz * dz > radius * radius;
  }
};

Wedge left_wedge(const HatDimensions& hat) {
  const double py = -0.5 * hat.width + hat.flange_width;
  const double wy = -0.5 * hat.crown_width - py, wz = hat.height - hat.thickness;
  const double theta = std::atan2(wz, wy);  // the web's turn from the flange
  const double cut = hat.corner_radius * std::tan(0.5 * theta);
  const double l = std::hypot(wy, wz);
  return {py,       py - cut,          py + cut * wy / l, cut * wz / l,
          py - cut, hat.corner_radius, hat.corner_radius};
}

}  // namespace

NoodleSection sample_hat_noodle(const HatDimensions& hat, double spacing) {
  if (!(hat.corner_radius > 0)) {
    throw std::invalid_argument(
        "Corner Radius: a hat with sharp corners has no noodle (its web feet leave no wedge)");
  }
  const Wedge w = left_wedge(hat);
  const double y0 = w.t1y, y1 = std::max(w.py, w.t2y), z1 = w.t2z;
  // Area and centroid by the midpoint rule on a fine grid (the closed form of the area,
  // R^2 (tan(theta/2) - theta/2), is the unit test's check on it).
  constexpr int kFine = 1000;
  const double hy = (y1 - y0) / kFine, hz = z1 / kFine;
  double area = 0, sy = 0, sz = 0;
  for (int b = 0; b < kFine; ++b) {
    for (int a = 0; a < kFine; ++a) {
      const double y = y0 + (a + 0.5) * hy, z = (b + 0.5) * hz;
      if (!w.contains(y, z)) continue;
      area += hy * hz;
      sy += y * hy * hz;
      sz += z * hy * hz;
    }
  }
  NoodleSection s;
  s.area = area;
  s.height = z1;
  s.half_width = -y0;
  std::vector<std::array<double, 2>> left;
  const int ny = static_cast<int>(std::floor((y1 - y0) / spacing)) + 1;
  const int nz = static_cast<int>(std::floor(z1 / spacing)) + 1;
  const double oy = y0 + 0.5 * ((y1 - y0) - (ny - 1) * spacing);
  const double oz = 0.5 * (z1 - (nz - 1) * spacing);
  for (int b = 0; b < nz; ++b) {
    for (int a = 0; a < ny; ++a) {
      const double y = oy + a * spacing, z = oz + b * spacing;
      if (w.contains(y, z)) left.push_back({y, z});
    }
  }
  if (left.empty()) left.push_back({sy / area, sz / area});
  s.points = left;
  for (const auto& p : left) s.points.push_back({-p[0], p[1]});
  return s;
}

}  // namespace pdimpact
