#include "pdimpact/solver/integrator.hpp"

#include <array>

namespace pdimpact {

void half_kick(const VectorField& v, const VectorField& force, const ScalarField& density, double h,
               int count) {
  Kokkos::parallel_for(
      "pdimpact::half_kick", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        const double s = h / density(i);
        v(i, 0) += s * force(i, 0);
        v(i, 1) += s * force(i, 1);
        v(i, 2) += s * force(i, 2);
      });
}

void drift(const VectorField& u, const VectorField& y, const VectorField& x, const VectorField& v,
           double dt, int count) {
  Kokkos::parallel_for(
      "pdimpact::drift", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < 3; ++d) {
          u(i, d) += dt * v(i, d);
          y(i, d) = x(i, d) + u(i, d);
        }
      });
}

void add_scaled(const VectorField& u, const VectorField& w, double h, int count) {
  Kokkos::parallel_for(
      "pdimpact::kick", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < 3; ++d) u(i, d) += h * w(i, d);
      });
}

double kinetic_energy(const VectorField& v, const ScalarField& density, const ScalarField& volume,
                      int count) {
  double e = 0;
  Kokkos::parallel_reduce(
      "pdimpact::kinetic_energy", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, double& sum) {
        sum += 0.5 * density(i) * volume(i) *
               (v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2));
      },
      e);
  return e;
}

std::array<double, 3> linear_momentum(const VectorField& v, const ScalarField& density,
                                      const ScalarField& volume, int count) {
  std::array<double, 3> p{};
  for (int d = 0; d < 3; ++d) {
    Kokkos::parallel_reduce(
        "pdimpact::linear_momentum", NodeRange(0, count),
        KOKKOS_LAMBDA(int i, double& sum) { sum += density(i) * volume(i) * v(i, d); }, p[d]);
  }
  return p;
}

}  // namespace pdimpact
