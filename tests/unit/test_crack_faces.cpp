// Crack-face contact of broken interply pairs (lamina_forces.cpp, crack_faces): a delaminated
// [0]8 block (every interply pair broken) at the paper's spacing, dx = 0.141 in in the plane,
// 0.0216 in between node layers.
// 1. Closed by a through-thickness strain of -1e-3, a top-layer node feels the same normal force
//    as in the intact block (independent route: the intact pair's normal response, pass 2a's
//    pair()) to 1e-9 relative, while its layer has slid over the one below by up to half an
//    in-plane spacing (0, 0.5 mm, 0.45 dx, 0.5 dx), with no force along the slip (below 1e-9 of
//    the normal one); slid by 1.2 dx the faces no longer meet: no force; with the matrix bonds
//    broken too, the layers' frames hold no faces (crack_faces): no force. (Before the contact, a
//    broken pair gave no force at all, and node-to-node contact reaches only 0.9 of the
//    through-thickness spacing: an end-notched flexure beam's arms fell through each other.)
// 2. Its forces are the exact energy gradient, in each of the contact's fades (tolerance as
//    test_lamina_model's): under compression, slips of 1 mm and 2.5 mm (0.7 dx, within the fade
//    from dx / 2 to dx) between alternate layers, bending and a finite rotation; with
//    alternate layers tilted by 45 degrees (within the frames' fade, 30 to 60 degrees apart)
//    about a line through the tested node; and closed by 70 % of the gap (within the closure's
//    fade, 50 to 100 %).
// 3. Objective: the forces of a closed, slid block turned rigidly by 30 degrees are the turned
//    forces, to 1e-9 of the largest.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "deck_text.hpp"
#include "lamina_test_support.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/solver/lamina_forces.hpp"

namespace pdimpact {
namespace {

constexpr double kInch = 0.0254;
constexpr double kSpacing = 0.141 * kInch, kLayerSpacing = 0.0216 * kInch;

/// Marks every interply bond broken (fully damaged), as a pre-crack does, and with `matrix`
/// every matrix bond.
void delaminate_all(const LaminaModel& m, bool matrix = false) {
  auto family = Kokkos::create_mirror_view_and_copy(HostSpace(), m.family);
  auto broken = Kokkos::create_mirror_view_and_copy(HostSpace(), m.bonds.broken);
  auto damage = Kokkos::create_mirror_view_and_copy(HostSpace(), m.interply_damage);
  for (std::size_t b = 0; b < family.extent(0); ++b) {
    if (matrix && family(b) == kMatrixBond) broken(b) = 1;
    if (family(b) != kInterplyBond) continue;
    broken(b) = 1;
    damage(b) = 1;
  }
  Kokkos::deep_copy(m.bonds.broken, broken);
  Kokkos::deep_copy(m.interply_damage, damage);
}

double lowest_z(const Simulation& sim) {
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
  double z = 1e300;
  for (int i = 0; i < sim.nodes().count; ++i) z = std::min(z, x(i, 2));
  return z;
}

/// The node nearest the plate's centre among those on the highest node layer.
int top_centre_node(const Simulation& sim) {
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
  double top = -1e300;
  for (int i = 0; i < sim.nodes().count; ++i) top = std::max(top, x(i, 2));
  int best = -1;
  double d2 = 1e300;
  for (int i = 0; i < sim.nodes().count; ++i) {
    const double r2 = x(i, 0) * x(i, 0) + x(i, 1) * x(i, 1);
    if (std::fabs(x(i, 2) - top) < 1e-9 && r2 < d2) {
      d2 = r2;
      best = i;
    }
  }
  return best;
}

/// Forces at the current positions, twice (breakage settles in the first call).
VectorField forces(const Simulation& sim) {
  VectorField f("f", sim.nodes().count);
  for (int pass = 0; pass < 2; ++pass) {
    compute_lamina_forces(*sim.lamina(), sim.nodes().x, sim.bond_data().y, sim.nodes().volume, f,
                          sim.nodes().count);
  }
  return f;
}

std::array<double, 3> force_at(const VectorField& f, int node) {
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), f);
  return {h(node, 0), h(node, 1), h(node, 2)};
}

/// Compresses the stack through its thickness by 1e-3 and slides each node layer by `slip`
/// along x over the one below.
void close_and_slide(const Simulation& sim, double slip) {
  const double z0 = lowest_z(sim);
  test::deform(sim, [&](std::array<double, 3> p) {
    const double layer = std::round((p[2] - z0) / kLayerSpacing);
    p[0] += slip * layer;
    p[2] = z0 + (p[2] - z0) * (1 - 1e-3);
    return p;
  });
}

TEST(CrackFaces, ClosedFacesPushBackWhileTheySlideWithinASpacing) {
  const test::LaminateDeck deck;
  Simulation intact(deck.deck()), cracked(deck.deck());
  delaminate_all(*cracked.lamina());
  const int node = top_centre_node(intact);
  ASSERT_GE(node, 0);
  close_and_slide(intact, 0);
  const auto reference = force_at(forces(intact), node);
  ASSERT_GT(std::fabs(reference[2]), 0);
  for (const double slip : {0.0, 0.5e-3, 0.45 * kSpacing, 0.5 * kSpacing}) {
    close_and_slide(cracked, slip);
    const auto f = force_at(forces(cracked), node);
    std::printf("slip %.3f mm: normal force %.8e (intact, no slip: %.8e), along the slip %.3e\n",
                slip * 1e3, f[2], reference[2], f[0]);
    EXPECT_NEAR(f[2] / reference[2], 1.0, 1e-9) << slip;
    EXPECT_LT(std::fabs(f[0]), 1e-9 * std::fabs(reference[2])) << slip;
    EXPECT_LT(std::fabs(f[1]), 1e-9 * std::fabs(reference[2])) << slip;
  }
  close_and_slide(cracked, 1.2 * kSpacing);
  const auto apart = force_at(forces(cracked), node);
  for (int d = 0; d < 3; ++d) EXPECT_LT(std::fabs(apart[d]), 1e-12 * std::fabs(reference[2]));
  Simulation torn(deck.deck());
  delaminate_all(*torn.lamina(), true);
  close_and_slide(torn, 0);
  const auto loose = force_at(forces(torn), node);
  for (int d = 0; d < 3; ++d) EXPECT_LT(std::fabs(loose[d]), 1e-12 * std::fabs(reference[2]));
}

TEST(CrackFaces, ForcesAreTheEnergyGradient) {
  const double c = std::cos(0.4), s = std::sin(0.4);
  {
    Simulation sim(test::LaminateDeck().deck());
    delaminate_all(*sim.lamina());
    const double z0 = lowest_z(sim);
    test::deform(sim, [&](std::array<double, 3> p) {
      const int layer = static_cast<int>(std::lround((p[2] - z0) / kLayerSpacing));
      double offset = 0;  // slips of 1 mm and 2.5 mm between alternate node layers
      for (int k = 0; k < layer; ++k) offset += k % 2 ? 1e-3 : 2.5e-3;
      const double x = p[0] / 0.01, y = p[1] / 0.01;  // 1 cm units
      const std::array<double, 3> q = {
          p[0] * (1 + 5e-4) + offset * (1 + 1e-3 * y), p[1] + 0.2 * offset * (1 + 1e-3 * x),
          z0 + (p[2] - z0) * (1 - 2e-3 * (1 + 0.3 * x)) + 1e-4 * p[0] * (x - 0.5 * y)};
      return std::array<double, 3>{c * q[0] - s * q[2], q[1], s * q[0] + c * q[2]};
    });
    const VectorField f = forces(sim);
    const int count = sim.nodes().count;
    for (int node : {count / 2 + 5, top_centre_node(sim), 0}) {
      test::expect_force_is_energy_gradient(*sim.lamina(), sim.nodes(), sim.bond_data().y, f, node);
    }
  }
  {
    Simulation sim(test::LaminateDeck().deck());
    delaminate_all(*sim.lamina());
    const int node = top_centre_node(sim);
    auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
    const double z0 = lowest_z(sim), x0 = x(node, 0), tilt = 45 * 3.14159265358979323846 / 180;
    test::deform(sim, [&](std::array<double, 3> p) {
      const int layer = static_cast<int>(std::lround((p[2] - z0) / kLayerSpacing));
      // Closing more towards +y, so that the neighbours' frame forces on the node do not cancel.
      const double squeeze = 1 - 2e-3 * (1 + 30 * p[1] / 0.01 + 10 * (p[1] / 0.01) * (p[1] / 0.01));
      const double angle = layer % 2 ? tilt : 0.0, zc = z0 + layer * kLayerSpacing * squeeze;
      const double u = p[0] - x0, v = (p[2] - z0) * squeeze + z0 - zc;
      return std::array<double, 3>{x0 + std::cos(angle) * u - std::sin(angle) * v, p[1],
                                   zc + std::sin(angle) * u + std::cos(angle) * v};
    });
    const VectorField f = forces(sim);
    test::expect_force_is_energy_gradient(*sim.lamina(), sim.nodes(), sim.bond_data().y, f, node);
  }
  Simulation sim(test::LaminateDeck().deck());
  delaminate_all(*sim.lamina());
  const double z0 = lowest_z(sim);
  test::deform(sim, [&](std::array<double, 3> p) {
    const double x = p[0] / 0.01;
    const int layer = static_cast<int>(std::lround((p[2] - z0) / kLayerSpacing));
    return std::array<double, 3>{p[0] + 1e-3 * layer, p[1],
                                 z0 + (p[2] - z0) * (0.3 + 0.02 * x) + 1e-4 * x * x};
  });
  const VectorField f = forces(sim);
  test::expect_force_is_energy_gradient(*sim.lamina(), sim.nodes(), sim.bond_data().y, f,
                                        top_centre_node(sim));
}

TEST(CrackFaces, ForcesTurnWithARigidRotation) {
  Simulation sim(test::LaminateDeck().deck());
  delaminate_all(*sim.lamina());
  close_and_slide(sim, 1e-3);
  const VectorField before = forces(sim);
  auto y0 = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.bond_data().y);
  const double axis[3] = {1 / std::sqrt(3.0), -1 / std::sqrt(3.0), 1 / std::sqrt(3.0)};
  const double angle = 3.14159265358979323846 / 6;
  {
    auto y = Kokkos::create_mirror_view(sim.bond_data().y);
    for (int i = 0; i < sim.nodes().count; ++i) {
      const auto q = test::rigidly_moved({y0(i, 0), y0(i, 1), y0(i, 2)}, axis, angle, 0.01);
      for (int d = 0; d < 3; ++d) y(i, d) = q[d];
    }
    Kokkos::deep_copy(sim.bond_data().y, y);
  }
  const VectorField after = forces(sim);
  auto fb = Kokkos::create_mirror_view_and_copy(HostSpace(), before);
  auto fa = Kokkos::create_mirror_view_and_copy(HostSpace(), after);
  double largest = 0, error = 0;
  for (int i = 0; i < sim.nodes().count; ++i) {
    const auto turned = test::rigidly_moved({fb(i, 0), fb(i, 1), fb(i, 2)}, axis, angle, 0);
    for (int d = 0; d < 3; ++d) {
      largest = std::max(largest, std::fabs(fb(i, d)));
      error = std::max(error, std::fabs(fa(i, d) - turned[d]));
    }
  }
  std::printf("largest force %.6e, largest error of the turned forces %.3e\n", largest, error);
  ASSERT_GT(largest, 0);
  EXPECT_LT(error, 1e-9 * largest);
}

}  // namespace
}  // namespace pdimpact
