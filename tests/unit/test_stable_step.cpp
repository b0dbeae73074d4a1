// The stable step from the model's highest mode (Solver/Stable Step "Highest Mode",
// driver/stable_step_estimate.cpp) and the order-independent sum it rests on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <numeric>
#include <random>
#include <sstream>
#include <vector>

#include "deck_text.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/parallel/exact_sum.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

constexpr double kPi = 3.14159265358979323846;

double exact_sum_of(const std::vector<double>& terms) {
  ScalarField field("terms", terms.size());
  auto host = Kokkos::create_mirror_view(field);
  for (std::size_t i = 0; i < terms.size(); ++i) host(i) = terms[i];
  Kokkos::deep_copy(field, host);
  return exact_sum(field, static_cast<int>(terms.size()));
}

TEST(ExactSum, SameInAnyOrderAndCloseToTheSum) {
  std::mt19937_64 draw(7);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-30, 0);
  std::vector<double> terms(5000);
  for (auto& t : terms) t = std::ldexp(mantissa(draw), exponent(draw));
  const long double reference = std::accumulate(terms.begin(), terms.end(), 0.0L);
  const double largest = std::abs(*std::max_element(
      terms.begin(), terms.end(), [](double a, double b) { return std::abs(a) < std::abs(b); }));
  const double first = exact_sum_of(terms);
  // The grid is 2^-(62 - 13) of the largest term for 5,000 terms: each term truncated by less.
  EXPECT_LE(std::abs(first - static_cast<double>(reference)),
            terms.size() * std::ldexp(largest, -49) + 1e-15 * std::abs(first));
  for (int shuffle = 0; shuffle < 5; ++shuffle) {
    std::shuffle(terms.begin(), terms.end(), draw);
    EXPECT_EQ(exact_sum_of(terms), first);  // bit for bit
  }
  EXPECT_EQ(exact_sum_of(std::vector<double>(10, 0.0)), 0.0);
}

std::string chain_deck(int nodes, const std::string& method, const std::string& solver_extra = "") {
  return list(
      "pdimpact",
      list("Discretization", param("Grid Spacing", "1 mm") + param("Horizon", "1.5 dx")) +
          list("Materials", list("solid", param("Model", "PMB") + param("Density", "2440 kg/m^3") +
                                              param("Bulk Modulus", "48 GPa") +
                                              param("Micromodulus", "Continuum"))) +
          list("Regions",
               list("chain", param("Material", "solid") + param("Lower Corner", "0 0 0 mm") +
                                 param("Upper Corner", std::to_string(nodes) + " 1 1 mm"))) +
          list("Solver",
               param("Number of Steps", "1", "int") + param("Stable Step", method) + solver_extra) +
          list("Output", param("Snapshots", "0", "int")));
}

TEST(StableStep, HighestModeOfAChainIsItsClosedForm) {
  // N equal masses on N - 1 equal springs k, ends free: omega^2 = 2 (k/m) (1 - cos(pi j / N)),
  // the highest 2 (k/m) (1 + cos(pi / N)). Silling-Askari's bound at an interior node is
  // omega^2 = 2 (2 k/m): the ratio of the steps is sqrt(2 / (1 + cos(pi / N))).
  const int n = 8;
  const auto parse = [&](const std::string& method) {
    return input::Deck::parse(chain_deck(n, method), "chain.xml", *deck_schema());
  };
  const Simulation mode(parse("Highest Mode")), bound(parse("Silling-Askari"));
  ASSERT_EQ(mode.nodes().count, n);
  const double expected = std::sqrt(2 / (1 + std::cos(kPi / n)));
  // The power iteration's shortfall: the next mode's weight falls as (omega_2/omega_1)^(2k)
  // with omega_2^2/omega_1^2 = 0.887 here, below 1e-6 after 60 iterations.
  EXPECT_NEAR(mode.stable_time_step() / bound.stable_time_step(), expected, 1e-6 * expected);
}

std::string lamina_plate(const std::string& solver) {
  return list(
      "pdimpact",
      list("Discretization", param("Grid Spacing", "0.141 in") + param("Horizon", "3.015 dx")) +
          list("Materials", list("IM7", param("File", std::string(PDIMPACT_SOURCE_DIR) +
                                                          "/xml/materials/IM7_8552.xml"))) +
          list("Laminates",
               list("stack", param("Material", "IM7") + param("Layup", "[45/0/-45/90]s") +
                                 param("Ply Thickness", "0.0216 in") +
                                 param("Sublaminates", "4", "int") +
                                 param("Smearing", "Homogeneous"))) +
          list("Regions",
               list("panel", param("Shape", "Laminate") + param("Laminate", "stack") +
                                 param("Length", "1.41 in") + param("Width", "1.41 in"))) +
          list("Node Sets", list("all", param("Shape", "All"))) +
          list("Boundary Conditions",
               list("field", param("Type", "Initial Velocity") + param("Node Set", "all") +
                                 param("Velocity", "0 0 0 m/s") +
                                 param("Velocity Gradient", "0 0 0 0 0 0 30 -20 0 1/s"))) +
          list("Solver", param("Number of Steps", "300", "int") + solver) +
          list("Output", param("Snapshots", "0", "int")));
}

std::string seconds(double t) {
  std::ostringstream os;
  os << std::setprecision(17) << t << " s";
  return os.str();
}

std::string pmb_cube(const std::string& solver) {
  test::CubeDeck cube;
  cube.nodes_per_side = 10;
  cube.node_sets = list("all", param("Shape", "All"));
  cube.conditions = list("field", param("Type", "Initial Velocity") + param("Node Set", "all") +
                                      param("Velocity", "0 0 0 m/s") +
                                      param("Velocity Gradient", "0 0 0 0 0 0 30 -20 0 1/s"));
  cube.solver = param("Number of Steps", "300", "int") + solver;
  return cube.xml();
}

/// The deck's total energy after 300 steps of `time_step` over its initial energy.
template <class Deck>
double energy_growth(Deck deck, double time_step) {
  Simulation sim(input::Deck::parse(
      deck(param("Time Step", seconds(time_step)) + param("Force Time Step", "true", "bool")),
      "deck.xml", *deck_schema()));
  const double start = sim.kinetic_energy() + sim.strain_energy();
  while (sim.step_count() < sim.total_steps()) sim.step();
  return (sim.kinetic_energy() + sim.strain_energy()) / start;
}

TEST(StableStep, LaminaPlateIsStableJustBelowItsHighestModeStepAndNotAbove) {
  // The laminate model's frames, dilatation term, zero-energy-mode control and interply pairs
  // all enter the probing mode's forces; velocity Verlet's growth per step above 2 / omega_max
  // is |g| = (b + sqrt(b^2 - 4)) / 2 with b = omega^2 dt^2 - 2: 1.88 at 5 % above, so within
  // 300 steps round-off grows until bonds break, which caps the energy (about 850 times the
  // plate's at 5 % above, 950 at 3 %; at the limit itself it starts after about 200 steps).
  const Simulation probe(input::Deck::parse(lamina_plate(""), "plate.xml", *deck_schema()));
  const double limit = probe.stable_time_step();
  EXPECT_GT(limit, probe.time_step());  // the deck's own step keeps the Safety Factor
  EXPECT_NEAR(energy_growth(lamina_plate, 0.97 * limit), 1.0, 0.02);
  EXPECT_GT(energy_growth(lamina_plate, 1.05 * limit), 100);
}

TEST(StableStep, PmbCubeIsStableJustBelowItsHighestModeStepAndNotAbove) {
  // On a PMB lattice (horizon 3.015 dx) the highest mode's step is about 1.9 x Silling and
  // Askari's: a bond family moves against its node in no mode. Its bonds never break, so
  // above the limit round-off grows without bound (to overflow within the 300 steps).
  const auto parse = [](const std::string& solver) {
    return input::Deck::parse(pmb_cube(solver), "cube.xml", *deck_schema());
  };
  const Simulation probe(parse("")), bound(parse(param("Stable Step", "Silling-Askari")));
  const double limit = probe.stable_time_step();
  EXPECT_GT(limit / bound.stable_time_step(), 1.5);
  EXPECT_NEAR(energy_growth(pmb_cube, 0.97 * limit), 1.0, 0.02);
  EXPECT_FALSE(energy_growth(pmb_cube, 1.05 * limit) <= 1e6);  // or overflows to NaN
}

}  // namespace
}  // namespace pdimpact
