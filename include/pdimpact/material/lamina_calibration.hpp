#pragma once
// Calibration of the peridynamic lamina bond constants on the actual discrete family.
//
// The model (reference paper, eq. for T_x^0; DESIGN.md section 5), for a node in a layer whose
// fibre lies along axis 1 of its frame, axis 3 through the thickness:
//   fibre bonds    (in the layer, along the fibre):     micromodulus C_f
//   matrix bonds   (in the layer, at angle phi to it):  C_m(phi) = m0 + m2 cos^2(phi), plus
//                  k theta with theta the in-layer dilatation (2/m) sum |xi| e V, whose energy
//                  k theta^2 / 2 breaks the Cauchy relation C12 = C66 of a bond-only layer;
//   interply bonds (to the node directly above and below): a normal response c_n eps and a
//                  shear response c_s gamma, gamma the bond's tangential stretch in a frame
//                  attached to the layers (see lamina_forces.hpp), with c_s13 along the fibre
//                  and c_s23 across it.
// Why interply bonds join vertically aligned nodes only, with a shear response of their own: at
// the paper's spacing (dz/dx = 0.0216/0.141 = 0.153) a central (stretch-only) interply bond
// inclined enough to give G13 adds (dx/dz)^2 = 43 times as much in-plane stiffness, and the
// in-plane constants would have to be negative (see the test). Vertical bonds touch neither
// the in-plane stiffness nor each other: C33 = c_n dz V, C55 = c_s13 dz V and C44 = c_s23 dz V
// (in the layer-attached frame the tangential stretch is the engineering shear strain).
//
// A homogeneous strain E gives each in-layer bond the strain n.E.n, so the interior node's energy
// density is 1/2 E:C:E with C linear in the constants. calibrate() solves C11, C22, C12, C66 for
// (C_f, m0, m2, k) so that the in-plane compliance is the lamina's (E11, E22, nu12, G12 exact),
// and sets c_n, c_s13, c_s23 from E33, G13, G23 (exact). The model form has C13 = C23 = 0:
// nu13 = nu23 = 0 (no through-thickness Poisson coupling), which calibrate() reports.
#include <array>
#include <string>
#include <vector>

#include "pdimpact/material/lamina.hpp"

namespace pdimpact::lamina_model {

/// Voigt order 11, 22, 33, 23, 13, 12 with engineering shear strains.
using Matrix6 = std::array<std::array<double, 6>, 6>;

struct FamilyGeometry {
  double in_plane_spacing = 0;  // dx [m]
  double layer_spacing = 0;     // dz [m]
  double horizon = 0;           // [m]
  double fiber_angle = 0;       // fibre direction in the lattice's x-y frame [rad]
};

struct BondConstants {
  double fiber = 0, matrix0 = 0, matrix2 = 0, dilatation = 0;  // in-layer [N/m^6], k [Pa]
  double normal = 0, shear13 = 0, shear23 = 0;                 // interply [N/m^6]
};

struct EngineeringConstants {
  double E11 = 0, E22 = 0, E33 = 0, nu12 = 0, nu13 = 0, nu23 = 0, G12 = 0, G13 = 0, G23 = 0;
};

/// Effective stiffness of an interior node of the infinite layered lattice, in the fibre frame.
Matrix6 effective_stiffness(const FamilyGeometry& family, const BondConstants& constants);
/// The orthotropic stiffness of the lamina's engineering constants.
Matrix6 orthotropic_stiffness(const EngineeringConstants& e);
EngineeringConstants engineering_constants(const Matrix6& stiffness);
EngineeringConstants target_constants(const LaminaMaterial& m);

struct Calibration {
  BondConstants constants;
  EngineeringConstants achieved;
  EngineeringConstants target;
  bool solved = false;    // the family separates the in-plane constants
  bool positive = false;  // every bond's micromodulus is positive (k may be negative)
  bool definite = false;  // the effective stiffness is positive definite
  std::string note;       // why not, when not
};

Calibration calibrate(const FamilyGeometry& family, const LaminaMaterial& material);

/// Solves a x = b (n x n, row-major) by Gaussian elimination with partial pivoting; false when
/// singular.
bool solve(std::vector<double> a, std::vector<double>& b);

}  // namespace pdimpact::lamina_model
