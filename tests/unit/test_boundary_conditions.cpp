// Boundary conditions: a body force b on a free cube changes its momentum by exactly b V t (no
// internal force has a net effect); fixed nodes do not move; a prescribed velocity is followed.
#include <gtest/gtest.h>

#include <cmath>

#include "deck_text.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

TEST(BoundaryConditions, BodyForceImpulseOnFreeCube) {
  test::CubeDeck deck;
  deck.nodes_per_side = 8;
  deck.node_sets = list("all", param("Shape", "All"));
  deck.conditions = list("gravity", param("Type", "Body Force") + param("Node Set", "all") +
                                        param("Force Density", "0 0 -2.4e4 N/m^3"));
  deck.solver = param("Number of Steps", "200", "int");
  Simulation sim(deck.deck());
  for (int s = 0; s < 200; ++s) sim.step();
  const double volume = 8e-3 * 8e-3 * 8e-3;
  const double expected = -2.4e4 * volume * sim.time();
  const auto p = sim.linear_momentum();
  EXPECT_NEAR(p[2], expected, 1e-12 * std::fabs(expected));
  EXPECT_NEAR(p[0], 0, 1e-12 * std::fabs(expected));
}

TEST(BoundaryConditions, FixedAndPrescribedVelocity) {
  test::CubeDeck deck;
  deck.nodes_per_side = 8;
  deck.node_sets =
      list("bottom", param("Lower Corner", "0 0 0 mm") + param("Upper Corner", "8 8 1 mm")) +
      list("top", param("Lower Corner", "0 0 7 mm") + param("Upper Corner", "8 8 8 mm"));
  deck.conditions = list("clamp", param("Type", "Fixed") + param("Node Set", "bottom")) +
                    list("press", param("Type", "Prescribed Velocity") + param("Node Set", "top") +
                                      param("Components", "z") + param("Velocity", "0 0 -1 m/s") +
                                      param("Ramp Time", "1 us"));
  deck.solver = param("Number of Steps", "100", "int");
  Simulation sim(deck.deck());
  for (int s = 0; s < 100; ++s) sim.step();
  auto u = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.displacement());
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.velocity());
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
  // Top displacement: the ramp integrates to -(t - ramp/2) x 1 m/s. The drift's midpoint rule
  // is exact on each linear piece; the one step holding the ramp's kink errs by at most
  // slope x dt^2 / 8 (slope 1 m/s per 1 us).
  const double t = sim.time();
  const double expected_top = -(t - 0.5e-6);
  const double kink_error = 1e6 * sim.time_step() * sim.time_step() / 8;
  for (int i = 0; i < sim.nodes().count; ++i) {
    if (x(i, 2) < 1e-3) {
      for (int d = 0; d < 3; ++d) EXPECT_EQ(u(i, d), 0.0) << i;
    }
    if (x(i, 2) > 7e-3) {
      EXPECT_NEAR(u(i, 2), expected_top, kink_error);
      EXPECT_DOUBLE_EQ(v(i, 2), -1.0);
    }
  }
}

}  // namespace
}  // namespace pdimpact
