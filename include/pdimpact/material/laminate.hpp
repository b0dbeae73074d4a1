#pragma once
// Classical lamination theory: ply stiffness, layups, the A, B, D matrices, effective in-plane
// engineering constants, and smearing a layup into fewer sublaminates with the same A.
#include <array>
#include <string>
#include <vector>

#include "pdimpact/geometry/layer_mix.hpp"

namespace pdimpact::laminate {

using Matrix3 = std::array<std::array<double, 3>, 3>;  // Voigt order xx, yy, xy (engineering)

/// In-plane lamina constants [Pa].
struct LaminaElastic {
  double E11 = 0, E22 = 0, nu12 = 0, G12 = 0;
};

struct Ply {
  double angle = 0;      // fibre angle from the laminate x axis [rad]
  double thickness = 0;  // [m]
};

/// Reduced (plane-stress) stiffness Q of a lamina in its material axes.
Matrix3 reduced_stiffness(const LaminaElastic& lamina);
/// Q rotated to a ply at `angle` (Q-bar).
Matrix3 rotated_stiffness(const Matrix3& q, double angle);

/// Parses a layup: "[45/0/-45/90]3s" (3 repeats, then mirrored), "[0/90]s", "[+-45/0]2",
/// "[0]8". Angles in degrees; "+-a" (or "±a") stands for a/-a. Each ply is `ply_thickness`.
/// Throws std::invalid_argument saying what is wrong.
std::vector<Ply> parse_layup(const std::string& text, double ply_thickness);

struct Stiffness {
  Matrix3 A{}, B{}, D{};  // [N/m], [N], [N m]
  double thickness = 0;   // [m]
};

/// A, B, D of a stack listed from the top (z = +h/2) down.
Stiffness laminate_stiffness(const std::vector<Ply>& plies, const LaminaElastic& lamina);

struct InPlaneConstants {
  double Ex = 0, Ey = 0, Gxy = 0, nuxy = 0;  // from the in-plane compliance (A/h)^-1
};
InPlaneConstants in_plane_constants(const Stiffness& s);

/// Regroups the plies into `count` sublaminates of one angle each: every angle keeps its total
/// thickness (so A and the total thickness are exact), its share of sublaminates is proportional
/// to that thickness (at least one each), an angle's plies are split into groups in stacking
/// order, and groups are stacked by the mean depth of their plies (symmetric layups stay
/// symmetric). Throws std::invalid_argument when `count` is below the number of distinct angles.
std::vector<Ply> smear(const std::vector<Ply>& plies, int count);

/// The layup's distinct angles in order of first appearance, with their thickness fractions.
std::vector<AngleShare> angle_shares(const std::vector<Ply>& plies);
/// `count` equal sublaminates of the whole stack's thickness, each (in the model) of the whole
/// layup's mix of angles, so that each has A t / T and the stack D = T^2/12 A (the reference
/// paper's "8 plies of identical total thickness T and identical A matrix ... smeared D"). Their
/// angle is 0: the layer frame's reference axis. Throws std::invalid_argument when count < 1.
std::vector<Ply> smear_homogeneous(const std::vector<Ply>& plies, int count);
/// A, B, D of a homogeneous plate with the plies' A and thickness: B = 0, D = T^2/12 A.
Stiffness homogeneous_stiffness(const Stiffness& plies);

Matrix3 invert(const Matrix3& m);
/// max |a_ij - b_ij| / max |b_ij|.
double relative_difference(const Matrix3& a, const Matrix3& b);

}  // namespace pdimpact::laminate
