#pragma once
// An orthotropic (transversely isotropic by default) composite lamina: elastic constants,
// failure strains, interlaminar toughness, and the softening and rate constants of the
// peridynamic lamina bond model (reference paper, Table 1).
#include <string>

#include "pdimpact/material/laminate.hpp"

namespace pdimpact {

struct LaminaMaterial {
  std::string name;
  double density = 0;                                  // [kg/m^3]
  double E11 = 0, E22 = 0, E33 = 0;                    // [Pa]
  double nu12 = 0, nu13 = 0, nu23 = 0;                 //
  double G12 = 0, G13 = 0, G23 = 0;                    // [Pa]
  double fiber_tension = 0, fiber_compression = 0;     // failure strains e_ft0 > 0, e_fc0 < 0
  double matrix_tension = 0, matrix_compression = 0;   // e_mt0 > 0, e_mc0 < 0
  double matrix_shear = 0;                             // e_ms0 (from the +-45 test)
  double mode_I_toughness = 0, mode_II_toughness = 0;  // G_Ic, G_IIc [J/m^2]
  // The interply cohesive law (material/interply_cohesive.hpp): strengths before the mesh-size
  // adjustment [Pa], the Benzeggagh-Kenane exponent, and the pairs its zone should span.
  double interlaminar_normal_strength = 0, interlaminar_shear_strength = 0;
  double mixed_mode_exponent = 0;
  double cohesive_zone_pairs = 0;
  double softening_strain = 0;  // eps_0 of C_m / (1 + eps / eps_0)
  double rate_time = 0;         // tau [s]: the rate term is D eps-dot with D = tau x bond stiffness
  double hourglass_stiffness = 0;  // beta of the zero-energy-mode control (solver/layer_fit.hpp)

  laminate::LaminaElastic in_plane() const { return {E11, E22, nu12, G12}; }
};

}  // namespace pdimpact
