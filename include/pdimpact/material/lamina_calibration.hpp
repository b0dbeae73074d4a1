#pragma once
// Calibration of the peridynamic lamina bond constants on the actual discrete family.
//
// The model (reference paper, eq. for T_x^0; DESIGN.md section 5), for a node in a layer whose
// fibre lies along axis 1 of its frame, axis 3 through the thickness:
//   fibre bonds    (in the layer, along the fibre):        micromodulus C_f
//   matrix bonds   (in the layer, at angle phi to it):     C_m(phi) = m0 + m2 cos^2(phi)
//   interply bonds (to the adjacent node layers):          C_i(psi) = i0 + i2 cos^2(psi),
//                                                          psi the bond's angle to axis 3
//   plus k theta on matrix bonds, theta the in-layer dilatation (2/m) sum |xi| e V, whose energy
//   k theta^2 / 2 breaks the Cauchy relation C12 = C66 of a bond-only model.
// Interply bonds join adjacent node layers only: the horizon (about 2 dx) is larger than the
// whole laminate's thickness, and bonds that skip layers would spread one interface's
// delamination over several.
//
// A homogeneous strain E gives each bond the strain n.E.n, so the interior node's energy density
// is 1/2 E:C:E with C linear in the six constants (C_f, m0, m2, k, i0, i2). calibrate() first
// solves the six stiffness components C11, C22, C12, C66, C33, C55 exactly (a linear system),
// then refines by Newton's method so that the engineering constants E11, E22, nu12, G12, E33, G13
// match. nu13, nu23 and G23 are then what the model form gives: bond-based interply bonds obey
// C13 = C55, and a square lattice makes G23 = G13 for 0/90 layers.
#include <array>
#include <string>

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
  double fiber = 0, matrix0 = 0, matrix2 = 0, dilatation = 0, interply0 = 0, interply2 = 0;
  std::array<double, 6> as_array() const {
    return {fiber, matrix0, matrix2, dilatation, interply0, interply2};
  }
  static BondConstants from_array(const std::array<double, 6>& p) {
    return {p[0], p[1], p[2], p[3], p[4], p[5]};
  }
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
  bool converged = false;  // Newton matched the six fitted constants to 1e-10
  bool positive = false;   // every bond's micromodulus and k are positive
  bool definite = false;   // the effective stiffness is positive definite
  std::string note;        // why not, when not
};

Calibration calibrate(const FamilyGeometry& family, const LaminaMaterial& material);

/// Solves a x = b in place (Gaussian elimination with partial pivoting); false when singular.
bool solve(Matrix6 a, std::array<double, 6>& b);

}  // namespace pdimpact::lamina_model
