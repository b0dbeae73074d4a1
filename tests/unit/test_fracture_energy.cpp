// Must show 5: the energy of all bonds crossing a plane, each at the critical stretch
// s0 = sqrt(5 G0 / (9 K delta)), per unit area of the plane, equals G0 within the quadrature
// error stated here.
//
// Quadrature error: on a simple cubic lattice with delta = 3.015 dx, the discrete sum over bond
// pairs crossing a plane of |xi| V V (per area) is 11.95 % above its continuum value
// pi delta^5 / 5, and the Node Family / Lattice calibration divides the micromodulus by the
// volume sum's excess 9.87 %. The discrete G is therefore 1.1195 / 1.0987 = 1.0189 G0: 1.9 %
// high. The test checks both that the bond energy matches this independently computed ratio to
// round-off and that it is within 3 % of G0.
#include <gtest/gtest.h>

#include <cmath>

#include "deck_text.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace pdimpact {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// (plane crossing sum / continuum) / (volume sum / continuum) for a simple cubic lattice of
/// horizon m spacings; independent of the library.
double expected_ratio(double m) {
  const int reach = static_cast<int>(m);
  double volume = 0, plane = 0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = -reach; c <= reach; ++c) {
        const double r = std::sqrt(double(a * a + b * b + c * c));
        if (r == 0 || r > m) continue;
        volume += r;
        // Nodes at z = -(k + 1/2), k = 0.. below the plane z = 0; the bond crosses if c > k.
        for (int k = 0; k <= reach; ++k) {
          if (c > k) plane += r;
        }
      }
  const double volume_ratio = volume / (kPi * std::pow(m, 4));
  const double plane_ratio = plane / (kPi * std::pow(m, 5) / 5);
  return plane_ratio / volume_ratio;
}

TEST(FractureEnergy, BondsAcrossPlaneAtCriticalStretchStoreG0) {
  const double g0 = 8.0;  // J/m^2
  test::CubeDeck deck;
  deck.nodes_per_side = 16;
  deck.breakage = test::param("Fracture Energy", "8 J/m^2");
  const Simulation sim(deck.deck());
  const double h = 1e-3;
  const int side = 16;

  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
  auto volume = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().volume);
  auto stiffness = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.properties().stiffness);
  auto s0 = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.properties().critical_stretch);
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.bonds().offsets);
  auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.bonds().neighbors);
  auto inv_length = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.bonds().inv_length);

  // The column of nodes at the centre of the x-y plane, below the plane z = 8 mm: every bond pair
  // crossing the plane is counted once, from its lower node; per column area h^2.
  const double plane = 8e-3;
  double energy = 0;
  for (int k = 0; k < side / 2; ++k) {
    const int i = side / 2 + side * (side / 2 + side * k);
    for (auto b = offsets(i); b < offsets(i + 1); ++b) {
      const int j = neighbors(b);
      if (x(j, 2) < plane) continue;
      energy += bond_energy(bond_stiffness(stiffness(i), stiffness(j)),
                            bond_critical_stretch(s0(i), s0(j)), 1.0 / inv_length(b)) *
                volume(i) * volume(j);
    }
  }
  const double g = energy / (h * h);
  EXPECT_NEAR(g / g0, expected_ratio(3.015), 1e-9);
  EXPECT_NEAR(expected_ratio(3.015), 1.0189, 1e-4);  // the 1.9 % stated above
  EXPECT_NEAR(g / g0, 1.0, 0.03);
}

}  // namespace
}  // namespace pdimpact
