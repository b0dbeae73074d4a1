// Short-range forces: two unbonded elastic blocks thrown at each other bounce apart instead of
// passing through; the collision conserves momentum to round-off and energy (kinetic + strain +
// overlap) within 1 %. Without short-range forces the same blocks interpenetrate (control).
#include <gtest/gtest.h>

#include <cmath>

#include "deck_text.hpp"
#include "pdimpact/driver/simulation.hpp"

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

}  // namespace
}  // namespace pdimpact
