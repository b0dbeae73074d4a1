// The layers' zero-energy modes and their control (solver/layer_fit.hpp), on a free 4.23 in
// square [0]8 plate in 8 sublaminates at the paper's 0.141 in grid.
// 1. A transverse wave w = w0 cos(k x), the same in every layer, against the continuum's
//    transverse shear energy G13 (k w0)^2 / 4 per volume (u = 0, so gamma_xz = dw/dx): without
//    the control (Hourglass Stiffness 0) a wave of 2 spacings stores about 1 % of it (its edges'
//    share: the interior stores none) and one of 3 spacings 2.5 %; with the default it stores
//    between half of it and all of it at every wavelength from 2 to 16 spacings.
// 2. Deformations that are locally quadratic (rigid rotation, homogeneous strain, bending to a
//    uniform curvature) store no control energy: the energy with the control equals the energy
//    without it to 1e-10 (relative).
// 3. With the control, the forces of a kinked, bent and turned plate are the exact energy
//    gradient (central differences, 1e-6 of the node's largest force component).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "deck_text.hpp"
#include "lamina_test_support.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/solver/lamina_forces.hpp"

namespace pdimpact {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG13 = 0.68 * 6.894757293168361e9;  // Table 1 [Pa]

test::LaminateDeck plate(const char* beta) {
  test::LaminateDeck d;
  d.length = d.width = "4.23 in";
  if (beta) d.material = test::param("Hourglass Stiffness", beta, "double");
  return d;
}

double energy(const Simulation& sim) {
  VectorField f("f", sim.nodes().count);
  compute_lamina_forces(*sim.lamina(), sim.nodes().x, sim.bond_data().y, sim.nodes().volume, f,
                        sim.nodes().count);
  return lamina_strain_energy(*sim.lamina(), sim.nodes().x, sim.bond_data().y, sim.nodes().volume,
                              sim.nodes().count);
}

/// Energy of the wave over the continuum's, for waves `spacings` grid spacings long.
double wave_energy_ratio(const Simulation& sim, double spacings) {
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().volume);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
  double volume = 0, x0 = 1e300;
  for (int i = 0; i < sim.nodes().count; ++i) {
    volume += v(i);
    x0 = std::min(x0, x(i, 0));
  }
  const double w0 = 1e-6, k = 2 * kPi / (spacings * sim.grid_spacing());
  test::deform(sim, [&](std::array<double, 3> p) {
    p[2] += w0 * std::cos(k * (p[0] - x0));  // a crest on the first node column
    return p;
  });
  return energy(sim) / (0.25 * kG13 * k * k * w0 * w0 * volume);
}

TEST(TransverseModes, ShortWavesStoreTheirTransverseShearEnergy) {
  Simulation without(plate("0").deck()), with(plate(nullptr).deck());
  for (const double spacings : {2.0, 3.0, 4.0, 6.0, 8.0, 16.0}) {
    const double off = wave_energy_ratio(without, spacings), on = wave_energy_ratio(with, spacings);
    std::printf(
        "wave of %4.1f spacings: energy / continuum's %.4f without the control, %.4f with\n",
        spacings, off, on);
    if (spacings == 2.0) {
      EXPECT_LT(off, 0.02);
    }
    EXPECT_GT(on, 0.45) << spacings;
    EXPECT_LT(on, 1.0) << spacings;
  }
}

TEST(TransverseModes, LocallyQuadraticDeformationsStoreNoControlEnergy) {
  Simulation without(plate("0").deck()), with(plate(nullptr).deck());
  const double axis[3] = {0.6, 0.8, 0};
  const auto map = [&](std::array<double, 3> p) {
    const double kappa = 2.0;  // [1/m]: bending about y and x, and a homogeneous strain
    std::array<double, 3> q = {p[0] * (1 + 1e-3) + 2e-4 * p[1], p[1] * (1 - 4e-4),
                               p[2] - 0.5 * kappa * (p[0] * p[0] + 0.3 * p[1] * p[1])};
    q[0] -= kappa * p[2] * p[0];  // plane sections stay normal
    q[1] -= 0.3 * kappa * p[2] * p[1];
    return test::rigidly_moved(q, axis, 0.7, 0.01);
  };
  test::deform(without, map);
  test::deform(with, map);
  const double e0 = energy(without), e1 = energy(with);
  std::printf("energy without the control %.10e J, with %.10e J\n", e0, e1);
  ASSERT_GT(e0, 0);
  EXPECT_LT(std::fabs(e1 - e0) / e0, 1e-10);
}

TEST(TransverseModes, ForcesWithTheControlAreTheEnergyGradient) {
  Simulation sim(plate(nullptr).deck());
  const double axis[3] = {1, 0, 0}, dx = sim.grid_spacing();
  test::deform(sim, [&](std::array<double, 3> p) {
    const double column = std::floor(p[0] / dx + 0.5), row = std::floor(p[1] / dx + 0.5);
    std::array<double, 3> q = p;
    q[2] += 5e-6 * std::cos(kPi * column) * (1 + 0.3 * std::cos(kPi * row)) - p[0] * p[0];
    q[0] += 3e-6 * std::sin(0.7 * column);
    return test::rigidly_moved(q, axis, 0.4, 0.0);
  });
  VectorField f("f", sim.nodes().count);
  const LaminaModel& m = *sim.lamina();
  for (int pass = 0; pass < 2; ++pass) {  // breakage, if any, settles first
    compute_lamina_forces(m, sim.nodes().x, sim.bond_data().y, sim.nodes().volume, f,
                          sim.nodes().count);
  }
  const int count = sim.nodes().count;
  for (int node : {count / 2 + 7, count / 3 + 1, 0}) {
    test::expect_force_is_energy_gradient(m, sim.nodes(), sim.bond_data().y, f, node);
  }
}

}  // namespace
}  // namespace pdimpact
