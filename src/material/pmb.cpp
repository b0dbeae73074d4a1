#include "pdimpact/material/pmb.hpp"

#include <cmath>

namespace pdimpact {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double PmbMaterial::continuum_micromodulus(double horizon) const {
  return 18.0 * bulk_modulus / (kPi * std::pow(horizon, 4));
}

double PmbMaterial::critical_stretch_for(double horizon) const {
  if (fracture_energy > 0) return std::sqrt(5.0 * fracture_energy / (9.0 * bulk_modulus * horizon));
  return critical_stretch;
}

bool PmbMaterial::breaks() const {
  return fracture_energy > 0 || std::isfinite(critical_stretch);
}

input::SchemaPtr pmb_schema() {
  using namespace input;
  auto pmb = std::make_shared<Schema>(
      "Isotropic bond-based PMB solid: c = 18K/(pi delta^4), nu = 1/4, E = 1.5 K.");
  pmb->quantity("Density", units::kDensity, "Mass density", "", positive(), true)
      .quantity("Bulk Modulus", units::kPressure, "Bulk modulus K", "", positive(), true)
      .quantity("Fracture Energy", units::kEnergyPerArea,
                "Critical energy release rate G0; sets s0 = sqrt(5 G0/(9 K delta)). Give this or "
                "Critical Stretch, or neither for an unbreakable material",
                "", positive())
      .real("Critical Stretch", "Bond stretch at which bonds break (instead of Fracture Energy)",
            "", positive(), true)
      .choice("Micromodulus",
              "Continuum: c = 18K/(pi delta^4). Lattice: c scaled so an interior node of the "
              "lattice stores exactly 4.5 K eps^2 under dilatation eps. Node Family: scaled per "
              "node on its own family (also removes the softening of surface nodes)",
              {"Continuum", "Lattice", "Node Family"}, "Node Family");
  return pmb;
}

PmbMaterial read_pmb(const input::Section& s) {
  PmbMaterial m;
  m.name = s.name();
  m.density = s.quantity("Density", units::kDensity);
  m.bulk_modulus = s.quantity("Bulk Modulus", units::kPressure);
  if (s.has("Fracture Energy") && s.has("Critical Stretch")) {
    s.fail("Critical Stretch", "give either Fracture Energy or Critical Stretch, not both");
  }
  if (s.has("Fracture Energy"))
    m.fracture_energy = s.quantity("Fracture Energy", units::kEnergyPerArea);
  if (s.has("Critical Stretch")) m.critical_stretch = s.real("Critical Stretch");
  const std::string mode = s.text("Micromodulus");
  m.micromodulus = mode == "Continuum" ? Micromodulus::Continuum
                   : mode == "Lattice" ? Micromodulus::Lattice
                                       : Micromodulus::NodeFamily;
  return m;
}

}  // namespace pdimpact
