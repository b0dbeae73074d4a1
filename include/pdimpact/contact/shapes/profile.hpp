#pragma once
// What the impactor shapes share on the host: their output profile, (axial, radial) points from
// the nose tip to the rear centre that contact/impactor_surface.hpp revolves about the axis.
#include <cmath>
#include <utility>
#include <vector>

namespace pdimpact {

using ImpactorProfile = std::vector<std::pair<double, double>>;

namespace impactor_geometry {

constexpr double kPi = 3.14159265358979323846;
/// Segments of a quarter circle in a profile.
constexpr int kArcSegments = 8;

/// The arc of the circle about (centre_t, centre_r) from angle `from` to `to` (0 along the axis,
/// pi/2 radially out) in `segments` steps (0: its first point only).
inline void add_arc(ImpactorProfile& p, double centre_t, double centre_r, double radius,
                    double from, double to, int segments) {
  for (int k = 0; k <= segments; ++k) {
    const double angle = segments > 0 ? from + (to - from) * k / segments : from;
    p.emplace_back(centre_t + radius * std::cos(angle), centre_r + radius * std::sin(angle));
  }
}

}  // namespace impactor_geometry
}  // namespace pdimpact
