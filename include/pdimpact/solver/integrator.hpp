#pragma once
// Velocity-Verlet (central difference) kernels: half kick, drift.
#include <array>

#include "pdimpact/core/types.hpp"

namespace pdimpact {

/// v += h f / rho, with f the force density.
void half_kick(const VectorField& v, const VectorField& force, const ScalarField& density, double h,
               int count);
/// u += dt v; y = x + u.
void drift(const VectorField& u, const VectorField& y, const VectorField& x, const VectorField& v,
           double dt, int count);
/// u += h w (a kick with accelerations w).
void add_scaled(const VectorField& u, const VectorField& w, double h, int count);
/// 1/2 sum rho V |v|^2 [J].
double kinetic_energy(const VectorField& v, const ScalarField& density, const ScalarField& volume,
                      int count);
/// sum rho V v [kg m/s].
std::array<double, 3> linear_momentum(const VectorField& v, const ScalarField& density,
                                      const ScalarField& volume, int count);

}  // namespace pdimpact
