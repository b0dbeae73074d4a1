#include "pdimpact/geometry/hat_profile.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace pdimpact {
namespace {

struct Vec2 {
  double y, z;
};
Vec2 operator+(Vec2 a, Vec2 b) {
  return {a.y + b.y, a.z + b.z};
}
Vec2 operator-(Vec2 a, Vec2 b) {
  return {a.y - b.y, a.z - b.z};
}
Vec2 operator*(double s, Vec2 a) {
  return {s * a.y, s * a.z};
}
double length(Vec2 a) {
  return std::hypot(a.y, a.z);
}
Vec2 unit(Vec2 a) {
  return (1 / length(a)) * a;
}
Vec2 left(Vec2 a) {
  return {-a.z, a.y};
}  // turned 90 degrees counter-clockwise
Vec2 turned(Vec2 a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * a.y - s * a.z, s * a.y + c * a.z};
}

/// A straight run or a circular arc of the profile.
struct Piece {
  Vec2 start, tangent;  // at the piece's start
  double length;
  double curvature;  // 0 for a straight run
  ProfilePoint at(double u, double s) const {
    if (curvature == 0) {
      const Vec2 p = start + u * tangent;
      return {p.y, p.z, tangent.y, tangent.z, 0, s};
    }
    const double sign = curvature > 0 ? 1 : -1, radius = 1 / std::fabs(curvature);
    const Vec2 centre = start + (sign * radius) * left(tangent);
    const Vec2 t = turned(tangent, u * curvature);
    const Vec2 p = centre - (sign * radius) * left(t);
    return {p.y, p.z, t.y, t.z, curvature, s};
  }
};

}  // namespace

std::vector<ProfilePoint> sample_hat_profile(const HatDimensions& hat, double spacing) {
  const double run = 0.5 * hat.width - hat.flange_width - 0.5 * hat.crown_width;
  const double rise = hat.height - hat.thickness;
  if (!(run > 0)) {
    throw std::invalid_argument(
        "Flange Width: the flanges and the crown leave no room for the webs (Width / 2 - Flange "
        "Width - Crown Width / 2 must be positive)");
  }
  if (!(rise > 0)) throw std::invalid_argument("Height: must exceed the laminate's thickness");
  const std::array<Vec2, 6> corner = {Vec2{-0.5 * hat.width, 0},
                                      Vec2{-0.5 * hat.width + hat.flange_width, 0},
                                      Vec2{-0.5 * hat.crown_width, rise},
                                      Vec2{0.5 * hat.crown_width, rise},
                                      Vec2{0.5 * hat.width - hat.flange_width, 0},
                                      Vec2{0.5 * hat.width, 0}};
  // Each sharp corner k = 1..4 becomes an arc tangent to both sides, cut back by R tan(turn/2).
  std::array<double, 6> cut{};
  std::array<double, 6> turn{};
  for (int k = 1; k < 5; ++k) {
    const Vec2 a = unit(corner[k] - corner[k - 1]), b = unit(corner[k + 1] - corner[k]);
    turn[k] = std::atan2(a.y * b.z - a.z * b.y, a.y * b.y + a.z * b.z);
    cut[k] = hat.corner_radius * std::tan(0.5 * std::fabs(turn[k]));
  }
  std::vector<Piece> pieces;
  for (int k = 0; k < 5; ++k) {
    const Vec2 d = corner[k + 1] - corner[k], t = unit(d);
    const double straight = length(d) - cut[k] - cut[k + 1];
    if (straight < 0) {
      throw std::invalid_argument(
          "Corner Radius: the rounded corners do not fit on the profile's sides");
    }
    pieces.push_back({corner[k] + cut[k] * t, t, straight, 0});
    if (k < 4 && hat.corner_radius > 0) {
      const double sign = turn[k + 1] > 0 ? 1 : -1;
      pieces.push_back({corner[k + 1] - cut[k + 1] * t, t,
                        hat.corner_radius * std::fabs(turn[k + 1]), sign / hat.corner_radius});
    }
  }
  double total = 0;
  for (const auto& p : pieces) total += p.length;
  const int count = static_cast<int>(std::floor(total / spacing));
  if (count < 1) throw std::invalid_argument("Width: the profile is shorter than a grid spacing");
  std::vector<ProfilePoint> samples;
  const double first = 0.5 * (total - count * spacing) + 0.5 * spacing;
  std::size_t piece = 0;
  double piece_start = 0;
  for (int k = 0; k < count; ++k) {
    const double s = first + k * spacing;
    while (piece + 1 < pieces.size() && s > piece_start + pieces[piece].length) {
      piece_start += pieces[piece].length;
      ++piece;
    }
    samples.push_back(pieces[piece].at(s - piece_start, s));
  }
  return samples;
}

}  // namespace pdimpact
