#pragma once
// Prototype microelastic brittle (PMB) material, bond based (Silling & Askari 2005):
//   bond force density  f = c s e,  s = (|xi+eta| - |xi|)/|xi|,  e the deformed bond direction;
//   micromodulus        c = 18 K / (pi delta^4)            (3-D, implies nu = 1/4, E = 1.5 K);
//   critical stretch    s0 = sqrt(5 G0 / (9 K delta)),      bonds break irreversibly at s > s0.
#include <limits>
#include <string>

namespace pdimpact {

/// How the micromodulus is scaled to the discrete family.
enum class Micromodulus {
  Continuum,   // c = 18K/(pi delta^4): the lattice sum's quadrature error stays in the stiffness
  Lattice,     // c scaled so an interior node of the region's lattice has W = 4.5 K eps^2
  NodeFamily,  // scaled per node on its actual family: also corrects softening near surfaces
};

struct PmbMaterial {
  std::string name;
  double density = 0;          // [kg/m^3]
  double bulk_modulus = 0;     // [Pa]
  double fracture_energy = 0;  // G0 [J/m^2]; 0 when the critical stretch is given or absent
  double critical_stretch = std::numeric_limits<double>::infinity();  // given, or from G0
  Micromodulus micromodulus = Micromodulus::NodeFamily;

  double youngs_modulus() const { return 1.5 * bulk_modulus; }
  /// Continuum micromodulus 18 K / (pi delta^4) [N/m^6].
  double continuum_micromodulus(double horizon) const;
  /// s0 from G0 for this horizon, or the given critical stretch; +inf when bonds never break.
  double critical_stretch_for(double horizon) const;
  bool breaks() const;
};

}  // namespace pdimpact
