// The lamina rate term's exact split step (solver/viscous_step.hpp).
// 1. Its Chebyshev series for x from 0.01 to 50 against the closed forms on [-1, 1]: the decay
//    per step 1 - p against 1 - exp(-x (1 + t)) within the requested relative tolerance (1e-10,
//    and the default 1e-5), the step mean (1 - e^-x(1+t)) / (x (1 + t)) within 10 times it, and
//    |p| < 1 (the substep only dissipates).
// 2. A free through-thickness column of 8 nodes (one node per layer, interply bonds only) set
//    moving in its lowest axial mode, at 0.95 of the undamped stable step and tau / dt = 0.5,
//    1, 2, 4: the step does not depend on tau, the motion stays bounded, and successive peaks of
//    the modal amplitude fall as the Kelvin-Voigt closed form exp(-tau omega^2 t / 2) within 1 %
//    (omega^2 = 2 (c_n V / |xi|) (1 - cos(pi / 8)) / rho, the chain's lowest eigenvalue); the
//    dissipation the step reports accounts for the initial kinetic energy once the motion has
//    died out (within 1e-6).
// 3. The single-precision dashpots: one per neighbour, a pair's two dashpots exact negatives (C
//    symmetric), and the substeps only dissipate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <sstream>
#include <vector>

#include "deck_text.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/solver/viscous_step.hpp"

namespace pdimpact {
namespace {

using test::param;

constexpr double kPi = 3.14159265358979323846;

TEST(RateTerm, ChebyshevSeriesOfTheExponential) {
  for (const double tolerance : {1e-10, 1e-5}) {
    for (const double x : {0.01, 0.5, 1.0, 3.0, 50.0}) {
      const ChebyshevExponential s = chebyshev_exponential(x, tolerance);
      double worst = 0, worst_mean = 0, largest = 0;
      for (int q = 1; q <= 200; ++q) {
        const double t = -1 + q / 100.0;
        double sum = 0, mean = 0, previous = 1, current = t;
        for (std::size_t k = 0; k < s.exponential.size(); ++k) {
          const double tk = k == 0 ? 1 : current;
          sum += s.exponential[k] * tk;
          mean += s.mean[k] * tk;
          if (k > 0) {
            const double next = 2 * t * current - previous;
            previous = current;
            current = next;
          }
        }
        const double z = x * (1 + t);
        // The decay per step, 1 - p, against 1 - e^-z, relative.
        worst = std::max(worst, std::fabs(std::expm1(-z) + 1 - sum) / -std::expm1(-z));
        worst_mean = std::max(worst_mean, std::fabs(mean + std::expm1(-z) / z));
        largest = std::max(largest, std::fabs(sum));
      }
      std::printf(
          "tolerance %g, x = %g: %zu terms, decay error %.2e, mean error %.2e, largest |p| - 1 "
          "%.2e\n",
          tolerance, x, s.exponential.size(), worst, worst_mean, largest - 1);
      // The series' round-off near s = 0 is ~1e-16 against decays of at least 1 - e^-0.01 x.
      EXPECT_LT(worst, 1.2 * tolerance + 1e-14 / (x * 1e-2)) << x;
      EXPECT_LT(worst_mean, 10 * tolerance) << x;
      EXPECT_LT(largest, 1.0) << x;  // the substep only dissipates
    }
  }
  // The default tolerance at dt lambda = 2: 8 terms, against 11 for 1e-10 of |v|.
  EXPECT_EQ(chebyshev_exponential(1.0, 1e-5).exponential.size(), 8u);
}

/// One node per layer: [0]8 in 8 sublaminates of 0.0216 in, a single 0.141 in cell in x-y.
input::Deck column_deck(const std::string& rate_time) {
  test::LaminateDeck d;
  d.length = d.width = "0.141 in";
  d.material = param("Rate Time", rate_time);
  d.solver = param("Number of Steps", "1", "int") + param("Safety Factor", "0.95", "double");
  return d.deck();
}

TEST(RateTerm, ColumnModeDecaysAsKelvinVoigt) {
  const double undamped = Simulation(column_deck("0 s")).time_step();
  for (const double zeta : {0.5, 1.0, 2.0, 4.0}) {
    std::ostringstream tau_text;
    tau_text.precision(17);
    tau_text << zeta * undamped << " s";
    Simulation sim(column_deck(tau_text.str()));
    ASSERT_EQ(sim.nodes().count, 8);
    ASSERT_NE(sim.viscous_step(), nullptr);
    EXPECT_EQ(sim.time_step(), undamped);
    const double dt = sim.time_step(), tau = zeta * dt;
    // Nodes bottom to top; the lowest mode of the free chain, cos(pi (n + 1/2) / 8).
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
    std::vector<int> order(8);
    for (int i = 0; i < 8; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return x(a, 2) < x(b, 2); });
    std::vector<double> shape(8, 0.0);
    for (int n = 0; n < 8; ++n) shape[order[n]] = std::cos(kPi * (n + 0.5) / 8);
    const LaminaModel& m = *sim.lamina();
    auto micro = Kokkos::create_mirror_view_and_copy(HostSpace(), m.micromodulus);
    auto volume = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().volume);
    auto density = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.properties().density);
    const double dz = x(order[1], 2) - x(order[0], 2);
    const double omega2 = 2 * micro(0) * volume(0) / dz * (1 - std::cos(kPi / 8)) / density(0);
    const double rate = 0.5 * tau * omega2;  // the amplitude's decay rate, closed form

    auto v = Kokkos::create_mirror_view(sim.velocity());
    for (int i = 0; i < 8; ++i) {
      v(i, 0) = v(i, 1) = 0;
      v(i, 2) = 1e-3 * shape[i];  // 1 mm/s: strains of order 1e-8, linear
    }
    Kokkos::deep_copy(sim.velocity(), v);
    const double initial = sim.kinetic_energy();
    std::vector<double> q;                                 // modal amplitude, each step
    const int steps = static_cast<int>(12 / (rate * dt));  // to exp(-12)
    for (int s = 0; s < steps; ++s) {
      sim.step();
      auto u = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.displacement());
      double a = 0;
      for (int i = 0; i < 8; ++i) a += shape[i] * u(i, 2);
      q.push_back(a);
    }
    // Peaks of |q| by a parabola through each local maximum and its neighbours.
    std::vector<std::pair<double, double>> peaks;  // (time, log |q|)
    for (std::size_t s = 1; s + 1 < q.size(); ++s) {
      const double a = std::fabs(q[s - 1]), b = std::fabs(q[s]), c = std::fabs(q[s + 1]);
      if (b > a && b >= c && std::signbit(q[s - 1]) == std::signbit(q[s + 1])) {
        const double shift = 0.5 * (a - c) / (a - 2 * b + c);
        peaks.push_back({(s + 1 + shift) * dt, std::log(b - 0.25 * (a - c) * shift)});
      }
    }
    ASSERT_GE(peaks.size(), 3u) << zeta;
    // The first two peaks' and the last peaks' decay: Kelvin-Voigt's exp(-rate t) throughout.
    const std::size_t last = std::min<std::size_t>(peaks.size() - 1, 6);
    const double measured =
        -(peaks[last].second - peaks[0].second) / (peaks[last].first - peaks[0].first);
    const double energy_left = sim.kinetic_energy() + sim.strain_energy();
    std::printf(
        "tau/dt = %g: omega dt %.3f, decay rate %.6e 1/s, closed form %.6e (ratio %.5f) over %zu "
        "peaks; dissipated / initial %.8f, energy left %.2e\n",
        zeta, std::sqrt(omega2) * dt, measured, rate, measured / rate, last + 1,
        sim.viscous_dissipation() / initial, energy_left / initial);
    EXPECT_NEAR(measured / rate, 1.0, 0.01) << zeta;
    EXPECT_LT(energy_left / initial, 1e-8) << zeta;
    EXPECT_NEAR(sim.viscous_dissipation() / initial, 1.0, 1e-6) << zeta;
  }
}

// The single-precision dashpots keep C symmetric: on a [0/45/90/-45]2s plate smeared
// homogeneously (different micromoduli by direction, two bonds to each in-layer neighbour) moved by
// a random velocity field for 20 steps, each node has one dashpot per neighbour (covering its
// stored bonds to it), every pair's two dashpots are exact negatives, s_ji = -s_ij bitwise, and the
// substeps only dissipate (the counted viscous dissipation grows step by step).
TEST(RateTerm, SinglePrecisionDashpotsAreAntisymmetricCopies) {
  test::LaminateDeck d;
  d.layup = "[0/45/90/-45]2s";
  d.ply_thickness = "0.0072 in";
  d.smearing = "Homogeneous";  // fibre and matrix bonds to every neighbour
  d.material = param("Rate Time", "0.16 us");
  d.solver = param("Number of Steps", "20", "int");
  Simulation sim(d.deck());
  ASSERT_NE(sim.viscous_step(), nullptr);
  auto v = Kokkos::create_mirror_view(sim.velocity());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> speed(-1.0, 1.0);
  for (std::size_t i = 0; i < v.extent(0); ++i) {
    for (int c = 0; c < 3; ++c) v(i, c) = speed(rng);
  }
  Kokkos::deep_copy(sim.velocity(), v);
  double dissipated = 0;
  for (int step = 0; step < 20; ++step) {
    sim.step();
    EXPECT_GE(sim.viscous_dissipation(), dissipated) << step;
    dissipated = sim.viscous_dissipation();
  }
  EXPECT_GT(dissipated, 0);
  // One dashpot per neighbour: the mixed layers' fibre and matrix bonds to a neighbour merged.
  const LaminaModel& m = *sim.lamina();
  const DashpotList& list = sim.viscous_step()->dashpot_list();
  auto s = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.viscous_step()->dashpots());
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), list.offsets);
  auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), list.neighbors);
  auto first_bond = Kokkos::create_mirror_view_and_copy(HostSpace(), list.first_bond);
  auto bond_neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), m.bonds.neighbors);
  EXPECT_LT(list.count(), m.bonds.count());
  EXPECT_EQ(first_bond(list.count()), m.bonds.count());
  std::map<std::pair<int, int>, std::int64_t> stored;
  for (int i = 0; i < m.owned; ++i) {
    for (auto p = offsets(i); p < offsets(i + 1); ++p) {
      EXPECT_TRUE(stored.insert({{i, neighbors(p)}, p}).second) << "a neighbour twice at " << i;
      for (auto b = first_bond(p); b < first_bond(p + 1); ++b) {
        EXPECT_EQ(bond_neighbors(b), neighbors(p));
      }
    }
  }
  int pairs = 0, nonzero = 0;
  for (const auto& [ends, p] : stored) {
    const auto reverse = stored.find({ends.second, ends.first});
    ASSERT_NE(reverse, stored.end());
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(s(p, c), -s(reverse->second, c)) << ends.first << "-" << ends.second;
    }
    ++pairs;
    nonzero += s(p, 0) != 0 || s(p, 1) != 0 || s(p, 2) != 0;
  }
  EXPECT_GT(nonzero, pairs / 2);
}

}  // namespace
}  // namespace pdimpact
