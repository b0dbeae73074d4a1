// Must show 3: a free elastic cube set moving with translation, rotation and expansion keeps its
// linear momentum to round-off, and its total (kinetic + strain) energy has no drift: the
// least-squares trend of E(t) over 1,000 steps changes E by less than 0.1 %.
//
// Velocity Verlet conserves a shadow energy, so E itself oscillates without growing, by
// O(dt^2): measured max |E - E0| / E0 = 0.43 % at safety factor 0.8 for this start (a linear
// velocity field set abruptly on a free cube excites the highest lattice modes); the trend is
// 7e-5. The test checks the oscillation bound and its dt^2 scaling too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "deck_text.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace pdimpact {
namespace {

using test::param;

struct EnergyRecord {
  double drift = 0;          // |trend over the run| / E0
  double max_deviation = 0;  // max |E - E0| / E0
  double max_strain_energy = 0;
  double momentum_error = 0;  // max component |p - p0| / sum m|v|
  std::int64_t broken = 0;
};

EnergyRecord run_free_cube(const std::string& safety_factor) {
  test::CubeDeck deck;
  deck.nodes_per_side = 12;
  deck.node_sets = test::list("all", param("Shape", "All"));
  // Expansion 400/s, shear 10/s, rotation 300 rad/s about z, and a translation.
  deck.conditions =
      test::list("kick", param("Type", "Initial Velocity") + param("Node Set", "all") +
                             param("Velocity", "3 -1 2 m/s") +
                             param("Velocity Gradient", "400 -300 10  300 400 0  10 0 400 1/s") +
                             param("Origin", "6 6 6 mm"));
  deck.solver =
      param("Number of Steps", "1000", "int") + param("Safety Factor", safety_factor, "double");
  Simulation sim(deck.deck());

  const auto p0 = sim.linear_momentum();
  double mass_speed = 0;  // sum m |v|: the scale of momentum round-off
  {
    auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.velocity());
    for (int i = 0; i < sim.nodes().count; ++i) {
      mass_speed +=
          2440 * 1e-9 * std::sqrt(v(i, 0) * v(i, 0) + v(i, 1) * v(i, 1) + v(i, 2) * v(i, 2));
    }
  }
  const double e0 = sim.kinetic_energy() + sim.strain_energy();
  EnergyRecord r;
  // Least-squares line through (t, E) samples.
  double st = 0, se = 0, stt = 0, ste = 0;
  int samples = 0;
  for (int s = 1; s <= 1000; ++s) {
    sim.step();
    if (s % 10 == 0) {
      const double strain = sim.strain_energy();
      const double e = sim.kinetic_energy() + strain;
      r.max_strain_energy = std::max(r.max_strain_energy, strain);
      r.max_deviation = std::max(r.max_deviation, std::fabs(e - e0) / e0);
      st += s;
      se += e;
      stt += double(s) * s;
      ste += s * e;
      ++samples;
    }
  }
  const double slope = (samples * ste - st * se) / (samples * stt - st * st);  // per step
  r.drift = std::fabs(slope * 1000) / e0;
  const auto p1 = sim.linear_momentum();
  for (int d = 0; d < 3; ++d) {
    r.momentum_error = std::max(r.momentum_error, std::fabs(p1[d] - p0[d]) / mass_speed);
  }
  r.broken = sim.broken_bonds();
  return r;
}

TEST(Conservation, MomentumAndEnergyOfFreeElasticCube) {
  const EnergyRecord r = run_free_cube("0.8");
  std::printf("energy trend over 1000 steps %.2e, max |E - E0|/E0 %.2e, momentum error %.2e\n",
              r.drift, r.max_deviation, r.momentum_error);
  EXPECT_EQ(r.broken, 0);
  EXPECT_LT(r.momentum_error, 1e-13);
  EXPECT_LT(r.drift, 1e-3);
  EXPECT_LT(r.max_deviation, 0.02);
}

TEST(Conservation, EnergyOscillationShrinksAsTimeStepSquared) {
  const EnergyRecord coarse = run_free_cube("0.8");
  const EnergyRecord fine = run_free_cube("0.4");
  EXPECT_GT(coarse.max_strain_energy, 0.1 * coarse.max_deviation);  // energy really exchanged
  // Halving dt divides the O(dt^2) oscillation by 4; allow 3 for the sampling.
  EXPECT_LT(fine.max_deviation, coarse.max_deviation / 3);
  EXPECT_LT(fine.drift, 1e-3);
}

}  // namespace
}  // namespace pdimpact
