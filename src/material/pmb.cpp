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

}  // namespace pdimpact
