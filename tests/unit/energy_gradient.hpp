#pragma once
// The check both lamina-kernel gradient tests share: the kernel's force density at a node
// against -dE/dy / V_i, E the total lamina strain energy, by central differences.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pdimpact/solver/lamina_forces.hpp"

namespace pdimpact::test {

/// Forces `f` (computed by compute_lamina_forces on the current `y`) at `node`, each direction,
/// to 1e-6 of the node's largest force component (difference step 1e-9 m).
inline void expect_force_is_energy_gradient(const LaminaModel& lam, const Nodes& nodes,
                                            const VectorField& y, const VectorField& f, int node) {
  ASSERT_GE(node, 0);
  auto hf = Kokkos::create_mirror_view_and_copy(HostSpace(), f);
  auto hv = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.volume);
  auto energy = [&] { return lamina_strain_energy(lam, nodes.x, y, nodes.volume, nodes.count); };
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

}  // namespace pdimpact::test
