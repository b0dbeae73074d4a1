// Short-range forces: two unbonded elastic blocks thrown at each other bounce apart instead of
// passing through; the collision conserves momentum to round-off and energy (kinetic + strain +
// overlap) within 1 %. Without short-range forces the same blocks interpenetrate (control).
// The pair list between builds misses no pair that overlaps, with nodes of two spacings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "deck_text.hpp"
#include "pdimpact/contact/short_range_forces.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/solver/pmb_bond_force.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

struct Collision {
  double closest = 1e9;  // smallest distance between nodes of the two blocks [m]
  double energy_error = 0;
  double momentum_error = 0;
};

Collision collide(bool short_range) {
  const std::string block = param("Material", "solid");
  const std::string xml = list(
      "pdimpact",
      list("Discretization", param("Grid Spacing", "1 mm")) +
          list("Materials",
               list("solid", param("Density", "2440 kg/m^3") + param("Bulk Modulus", "48 GPa"))) +
          list("Regions", list("a", block + param("Lower Corner", "0 0 0 mm") +
                                        param("Upper Corner", "6 6 6 mm")) +
                              list("b", block + param("Lower Corner", "10 0 0 mm") +
                                            param("Upper Corner", "16 6 6 mm"))) +
          list("Node Sets",
               list("a", param("Lower Corner", "0 0 0 mm") + param("Upper Corner", "6 6 6 mm")) +
                   list("b",
                        param("Lower Corner", "10 0 0 mm") + param("Upper Corner", "16 6 6 mm"))) +
          list("Boundary Conditions",
               list("throw a", param("Type", "Initial Velocity") + param("Node Set", "a") +
                                   param("Velocity", "40 0 0 m/s")) +
                   list("throw b", param("Type", "Initial Velocity") + param("Node Set", "b") +
                                       param("Velocity", "-40 0 0 m/s"))) +
          (short_range ? list("Short-Range Forces", "") : "") +
          list("Solver", param("End Time", "120 us")) +
          list("Output", param("Snapshots", "0", "int")));
  Simulation sim(input::Deck::parse(xml, "collide.xml", *deck_schema()));
  const double e0 = sim.kinetic_energy();
  Collision c;
  auto region = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().region);
  while (sim.step_count() < sim.total_steps()) {
    sim.step();
    auto y = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.bond_data().y);
    double max_a = -1e9, min_b = 1e9;
    for (int i = 0; i < sim.nodes().count; ++i) {
      if (region(i) == 0) max_a = std::max(max_a, y(i, 0));
      if (region(i) == 1) min_b = std::min(min_b, y(i, 0));
    }
    c.closest = std::min(c.closest, min_b - max_a);
    const double e = sim.kinetic_energy() + sim.strain_energy() + sim.short_range_energy();
    c.energy_error = std::max(c.energy_error, std::fabs(e - e0) / e0);
  }
  c.momentum_error = std::fabs(sim.linear_momentum()[0]) / (2 * 2440 * 216e-9 * 40);
  return c;
}

TEST(ShortRange, UnbondedBlocksBounceApart) {
  const Collision with = collide(true);
  EXPECT_GT(with.closest, 0.5e-3);  // never closer than half a spacing
  EXPECT_LT(with.energy_error, 0.01);
  EXPECT_LT(with.momentum_error, 1e-12);
  const Collision without = collide(false);
  EXPECT_LT(without.closest, 0.0);  // control: they pass into each other
  std::printf("closest approach %.3f mm with short-range forces, %.3f mm without; energy %.1e\n",
              with.closest * 1e3, without.closest * 1e3, with.energy_error);
}

// Every pair that can overlap before the next rebuild is in the pair list, however the
// spacings differ: nodes of two spacings (1 mm, like a resin noodle, and 0.2 mm, like thin plies)
// scattered at random, then each moved by up to 0.99 of its own rebuild distance (half its skin)
// in a random direction, so the list is not rebuilt; the forces then equal a brute-force sum
// over all pairs of the pair rule (short_range_forces.hpp), within round-off.
TEST(ShortRange, PairListHoldsEveryPairThatCanOverlapBeforeTheNextBuild) {
  const int n = 400;
  const ShortRangeSettings settings;  // radius 0.9, skin 0.5
  ScalarField spacing("spacing", n), stiffness("stiffness", n), volume("volume", n);
  IndexField id("id", n);
  VectorField y0("y0", n), y1("y1", n), force("force", n);
  auto h = Kokkos::create_mirror_view(spacing);
  auto c = Kokkos::create_mirror_view(stiffness);
  auto v = Kokkos::create_mirror_view(volume);
  auto g = Kokkos::create_mirror_view(id);
  auto a = Kokkos::create_mirror_view(y0);
  auto b = Kokkos::create_mirror_view(y1);
  std::uint64_t state = 12345;
  auto uniform = [&] {  // in [0, 1)
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);
  };
  for (int i = 0; i < n; ++i) {
    h(i) = i % 2 ? 1e-3 : 0.2e-3;
    c(i) = (1 + uniform()) * 1e20;
    v(i) = h(i) * h(i) * h(i);
    g(i) = n - 1 - i;  // ids not in row order
    double dir[3], norm = 0;
    for (int d = 0; d < 3; ++d) {
      a(i, d) = 4e-3 * uniform();
      dir[d] = uniform() - 0.5;
      norm += dir[d] * dir[d];
    }
    const double move = 0.99 * 0.5 * settings.skin_factor * settings.radius_factor * h(i) *
                        uniform() / std::sqrt(norm);
    for (int d = 0; d < 3; ++d) b(i, d) = a(i, d) + move * dir[d];
  }
  Kokkos::deep_copy(spacing, h);
  Kokkos::deep_copy(stiffness, c);
  Kokkos::deep_copy(volume, v);
  Kokkos::deep_copy(id, g);
  Kokkos::deep_copy(y0, a);
  Kokkos::deep_copy(y1, b);
  ShortRangeForces contact(settings, spacing, stiffness, volume, id, n);
  contact.add_forces(y0, force);  // builds the list at y0
  Kokkos::deep_copy(force, 0.0);
  contact.add_forces(y1, force);
  ASSERT_EQ(contact.rebuilds(), 1);
  auto f = Kokkos::create_mirror_view_and_copy(HostSpace(), force);
  int overlapping = 0;
  for (int i = 0; i < n; ++i) {
    double expected[3] = {0, 0, 0}, scale = 0;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      double e[3], r2 = 0;
      for (int d = 0; d < 3; ++d) {
        e[d] = b(j, d) - b(i, d);
        r2 += e[d] * e[d];
      }
      const double r = std::sqrt(r2), contact_distance = 0.9 * std::min(h(i), h(j));
      if (!(r < contact_distance)) continue;
      ++overlapping;
      const double push = settings.stiffness_factor * bond_stiffness(c(i), c(j)) *
                          (contact_distance - r) / contact_distance * v(j) / r;
      for (int d = 0; d < 3; ++d) expected[d] -= push * e[d];
      scale += std::fabs(push) * r;
    }
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(f(i, d), expected[d], 1e-12 * scale + 1e-300) << i;
  }
  EXPECT_GT(overlapping, n);  // the scatter makes many overlaps to check
  std::printf("%d overlapping pair ends, all in the list\n", overlapping);
}

}  // namespace
}  // namespace pdimpact
