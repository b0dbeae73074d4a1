// The interply inertia (Solver/Interply Inertia, solver/interply_inertia.hpp): the mass matrix
// M + alpha dt^2 K_ip, its column solve, the longer stable step it gives, and what it must keep:
// momentum, the energy balance, stability below the step it reports.
#include <gtest/gtest.h>

#include <cmath>
#include <iomanip>
#include <random>
#include <sstream>

#include "deck_text.hpp"
#include "pdimpact/core/error.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

/// A 20 x 20 node [45/0/-45/90]s plate in `sublaminates` (columns of that many nodes), free,
/// with a velocity field that translates, shears and bends it, and with `squeeze` [1/s] also
/// compresses it through the thickness (which excites the layers' modes against each other).
std::string plate(const std::string& solver, const std::string& material = "",
                  const std::string& squeeze = "0", int sublaminates = 4) {
  test::LaminateDeck deck;
  deck.layup = "[45/0/-45/90]s";
  deck.sublaminates = sublaminates;
  deck.smearing = "Homogeneous";
  deck.material = material;
  deck.extra =
      list("Node Sets", list("all", param("Shape", "All"))) +
      list("Boundary Conditions",
           list("field", param("Type", "Initial Velocity") + param("Node Set", "all") +
                             param("Velocity", "1 -0.5 0.2 m/s") +
                             param("Velocity Gradient", "0 0 0 0 0 0 30 -20 " + squeeze + " 1/s")));
  deck.solver = param("Number of Steps", "300", "int") + solver;
  return deck.xml();
}

input::Deck parse(const std::string& xml) {
  return input::Deck::parse(xml, "plate.xml", *deck_schema());
}

std::string seconds(double t) {
  std::ostringstream os;
  os << std::setprecision(17) << t << " s";
  return os.str();
}

const std::string kInertia = param("Interply Inertia", "1", "double");

VectorField random_field(int n, unsigned seed) {
  std::mt19937_64 draw(seed);
  std::uniform_real_distribution<double> value(-1, 1);
  VectorField field("random", n);
  auto host = Kokkos::create_mirror_view(field);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) host(i, d) = value(draw);
  }
  Kokkos::deep_copy(field, host);
  return field;
}

/// w . M* w from the per-node terms.
double mass_norm(const InterplyInertia& inertia, const VectorField& w) {
  ScalarField terms("terms", w.extent(0));
  inertia.mass_norm_terms(w, terms);
  auto host = Kokkos::create_mirror_view_and_copy(HostSpace(), terms);
  double sum = 0;
  for (std::size_t i = 0; i < host.extent(0); ++i) sum += host(i);
  return sum;
}

TEST(InterplyInertia, ColumnSolveInvertsTheAddedMass) {
  const Simulation sim(parse(plate(kInertia)));
  const InterplyInertia* inertia = sim.interply_inertia();
  ASSERT_NE(inertia, nullptr);
  const int n = sim.nodes().owned;
  EXPECT_EQ(inertia->columns(), n / 4);
  EXPECT_EQ(inertia->longest_column(), 4);
  const VectorField f = random_field(n, 1), w = random_field(n, 2), a("a", n);
  inertia->solve(f, a);
  // w . M* a by polarisation of the norm, against w . (V f), since M* a = V f row by row.
  VectorField sum("sum", n), difference("difference", n);
  Kokkos::parallel_for(
      "combine", NodeRange(0, n), KOKKOS_LAMBDA(int i) {
        for (int d = 0; d < 3; ++d) {
          sum(i, d) = w(i, d) + a(i, d);
          difference(i, d) = w(i, d) - a(i, d);
        }
      });
  const double w_mass_a = 0.25 * (mass_norm(*inertia, sum) - mass_norm(*inertia, difference));
  const auto wh = Kokkos::create_mirror_view_and_copy(HostSpace(), w);
  const auto fh = Kokkos::create_mirror_view_and_copy(HostSpace(), f);
  const auto vh = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().volume);
  double expected = 0, scale = 0;
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) {
      expected += vh(i) * wh(i, d) * fh(i, d);
      scale += std::fabs(vh(i) * wh(i, d) * fh(i, d));
    }
  }
  // The added mass is several times the lumped one here (beta K_ip / M up to ~10), so the
  // polarisation's two norms cancel to about 1e-15 of themselves times that.
  EXPECT_NEAR(w_mass_a, expected, 1e-11 * scale);
  EXPECT_GT(inertia->beta(), 0);
}

/// The deck's total energy (the added mass's kinetic energy in it) after 300 steps of
/// `time_step` over its initial energy.
double energy_growth(const std::string& solver, double time_step) {
  Simulation sim(parse(plate(solver + param("Time Step", seconds(time_step)) +
                             param("Force Time Step", "true", "bool"))));
  const double start = sim.kinetic_energy() + sim.strain_energy();
  while (sim.step_count() < sim.total_steps()) sim.step();
  return (sim.kinetic_energy() + sim.strain_energy()) / start;
}

TEST(InterplyInertia, LongerStepStableJustBelowItsLimitAndNotAbove) {
  // Without it the plate's highest mode is its four layers beating through the interply
  // pairs; with alpha = 1 those stay below dt omega = 1 and the in-layer modes set the step:
  // that of the same plate in one sublaminate, which has no interply pairs (the two agree to
  // 5e-6 here; 1 % allows for the power iteration's shortfall). Lumped, the step is 1.44x
  // shorter.
  const Simulation lumped(parse(plate(""))), added(parse(plate(kInertia))),
      single(parse(plate("", "", "0", 1)));
  const double limit = added.stable_time_step();
  EXPECT_NEAR(limit / single.stable_time_step(), 1.0, 0.01);
  EXPECT_GT(limit / lumped.stable_time_step(), 1.4);
  EXPECT_NEAR(energy_growth(kInertia, 0.97 * limit), 1.0, 0.02);
  EXPECT_GT(energy_growth(kInertia, 1.05 * limit), 100);
}

TEST(InterplyInertia, KeepsMomentumAndTheEnergyBalanceWithTheRateTerm) {
  // K_ip leaves rigid translations alone, so sum M* a = sum V f = 0 in a free plate; the rate
  // term's substep acts with the lumped mass, and what it takes from the added mass's kinetic
  // energy is counted as dissipated. Measured: the balance closes to 9.5e-6 of the initial
  // energy at the 1.44x longer step (lumped 2.8e-6), momentum to 5e-14 (lumped 6e-14).
  const std::string rate = param("Rate Time", "3 us");
  const auto run = [&](const std::string& solver, double& gap, double& drift) {
    Simulation sim(parse(plate(solver, rate, "-2000")));
    const double start = sim.kinetic_energy() + sim.strain_energy();
    const auto p0 = sim.linear_momentum();
    while (sim.step_count() < sim.total_steps()) sim.step();
    const auto p = sim.linear_momentum();
    EXPECT_GT(sim.viscous_dissipation(), 0.01 * start);  // the rate term acts
    gap =
        std::fabs(sim.kinetic_energy() + sim.strain_energy() + sim.viscous_dissipation() - start) /
        start;
    drift = std::hypot(p[0] - p0[0], p[1] - p0[1], p[2] - p0[2]) / std::hypot(p0[0], p0[1], p0[2]);
  };
  double lumped_gap = 0, lumped_drift = 0, gap = 0, drift = 0;
  run("", lumped_gap, lumped_drift);
  run(kInertia, gap, drift);
  EXPECT_LT(lumped_drift, 1e-12);
  EXPECT_LT(drift, 1e-12);
  EXPECT_LT(lumped_gap, 3e-5);
  EXPECT_LT(gap, 3e-5);
}

TEST(InterplyInertia, RefusedWithoutInterplyPairsOrWithTheSillingAskariBound) {
  test::CubeDeck cube;
  cube.solver += kInertia;
  EXPECT_THROW(
      {
        try {
          Simulation sim(cube.deck());
        } catch (const InputError& e) {
          EXPECT_NE(std::string(e.what()).find("Interply Inertia"), std::string::npos);
          throw;
        }
      },
      InputError);
  EXPECT_THROW(Simulation(parse(plate(kInertia + param("Stable Step", "Silling-Askari")))),
               InputError);
}

}  // namespace
}  // namespace pdimpact
