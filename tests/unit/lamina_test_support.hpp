#pragma once
// What the lamina-kernel tests on plates and hat stringers share: imposing a deformation, the
// largest nodal force, and the energy-gradient check (the kernel's force density at a node
// against -dE/dy / V_i, E the total lamina strain energy, by central differences).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/solver/lamina_forces.hpp"

namespace pdimpact::test {

/// Sets the current positions y = map(x).
template <class Map>
void deform(const Simulation& sim, Map map) {
  auto y = Kokkos::create_mirror_view(sim.bond_data().y);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
  for (int i = 0; i < sim.nodes().count; ++i) {
    const auto p = map(std::array<double, 3>{x(i, 0), x(i, 1), x(i, 2)});
    for (int d = 0; d < 3; ++d) y(i, d) = p[d];
  }
  Kokkos::deep_copy(sim.bond_data().y, y);
}

/// p turned by `angle` about the unit `axis` through the origin, then shifted by `shift` in
/// each direction.
inline std::array<double, 3> rigidly_moved(const std::array<double, 3>& p, const double axis[3],
                                           double angle, double shift) {
  const double cs = std::cos(angle), sn = std::sin(angle);
  const double dot = axis[0] * p[0] + axis[1] * p[1] + axis[2] * p[2];
  const double cross[3] = {axis[1] * p[2] - axis[2] * p[1], axis[2] * p[0] - axis[0] * p[2],
                           axis[0] * p[1] - axis[1] * p[0]};
  std::array<double, 3> q;
  for (int d = 0; d < 3; ++d) q[d] = p[d] * cs + cross[d] * sn + axis[d] * dot * (1 - cs) + shift;
  return q;
}

/// The largest nodal lamina force density at the current positions.
inline double max_lamina_force(const Simulation& sim) {
  VectorField f("f", sim.nodes().count);
  compute_lamina_forces(*sim.lamina(), sim.nodes().x, sim.bond_data().y, sim.nodes().volume, f,
                        sim.nodes().count);
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), f);
  double m = 0;
  for (int i = 0; i < sim.nodes().count; ++i)
    m = std::max(m, std::sqrt(h(i, 0) * h(i, 0) + h(i, 1) * h(i, 1) + h(i, 2) * h(i, 2)));
  return m;
}

/// Force densities `f` (computed on the current `y`) at `node`, each direction, against
/// -dE/dy / V_i of `energy()` (the total energy at the current y) by central differences (step
/// 1e-9 m), to 1e-6 of the node's largest force component.
template <class Energy>
void expect_force_is_gradient_of(Energy energy, const ScalarField& volume, const VectorField& y,
                                 const VectorField& f, int node) {
  ASSERT_GE(node, 0);
  auto hf = Kokkos::create_mirror_view_and_copy(HostSpace(), f);
  auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), volume);
  const double h = 1e-9;
  double scale = 0;
  for (int d = 0; d < 3; ++d) scale = std::max(scale, std::fabs(hf(node, d)));
  for (int d = 0; d < 3; ++d) {
    auto hy = Kokkos::create_mirror_view_and_copy(HostSpace(), y);
    const double y0 = hy(node, d);
    hy(node, d) = y0 + h;
    Kokkos::deep_copy(y, hy);
    const double up = energy();
    hy(node, d) = y0 - h;
    Kokkos::deep_copy(y, hy);
    const double down = energy();
    hy(node, d) = y0;
    Kokkos::deep_copy(y, hy);
    const double gradient_force = -(up - down) / (2 * h) / hv(node);
    std::printf("node %d direction %d: kernel %.8e, -dE/dy %.8e\n", node, d, hf(node, d),
                gradient_force);
    EXPECT_NEAR(hf(node, d), gradient_force, 1e-6 * scale) << node << " " << d;
  }
}

/// The same for forces computed by compute_lamina_forces and the lamina strain energy.
inline void expect_force_is_energy_gradient(const LaminaModel& lam, const Nodes& nodes,
                                            const VectorField& y, const VectorField& f, int node) {
  expect_force_is_gradient_of(
      [&] { return lamina_strain_energy(lam, nodes.x, y, nodes.volume, nodes.count); },
      nodes.volume, y, f, node);
}

}  // namespace pdimpact::test
