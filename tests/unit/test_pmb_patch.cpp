// Must show 2: PMB patch test. Under a uniform dilatation eps an interior node stores
// W = 4.5 K eps^2 (the continuum PMB value, with c = 18K/(pi delta^4)), and rigid motions
// produce no force.
//
// Quadrature error: with the continuum micromodulus the discrete family sum of |xi| V over a
// simple cubic lattice differs from the continuum pi delta^4; for delta = 3.015 dx it is 9.87 %
// too large (computed independently below), so W is 9.87 % above 4.5 K eps^2. The Lattice and
// Node Family calibrations divide that factor out, so for them W equals 4.5 K eps^2 to
// round-off (relative 1e-12).
#include <gtest/gtest.h>

#include <cmath>

#include "deck_text.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace pdimpact {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSide = 16;
constexpr double kBulk = 48e9;

int central_node() {
  return kSide / 2 + kSide * (kSide / 2 + kSide * (kSide / 2));
}

/// sum over lattice offsets within m spacings of |xi|/h, divided by pi m^4: computed here without
/// the library, as the independent reference for the continuum-micromodulus quadrature error.
double simple_cubic_quadrature_ratio(double m) {
  double sum = 0;
  const int reach = static_cast<int>(m);
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = -reach; c <= reach; ++c) {
        const double r = std::sqrt(double(a * a + b * b + c * c));
        if (r > 0 && r <= m) sum += r;
      }
  return sum / (kPi * std::pow(m, 4));
}

template <class Map>
void deform(const Simulation& sim, Map map) {
  auto y = Kokkos::create_mirror_view(sim.bond_data().y);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
  for (int i = 0; i < sim.nodes().count; ++i) {
    std::array<double, 3> p = map(std::array<double, 3>{x(i, 0), x(i, 1), x(i, 2)});
    for (int d = 0; d < 3; ++d) y(i, d) = p[d];
  }
  Kokkos::deep_copy(sim.bond_data().y, y);
}

double energy_density_at(const Simulation& sim, int node) {
  ScalarField w("w", sim.nodes().count);
  compute_strain_energy_density(sim.bond_data(), w, sim.nodes().count);
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), w);
  return h(node);
}

double max_force(const Simulation& sim) {
  VectorField f("f", sim.nodes().count);
  compute_bond_forces(sim.bond_data(), f, sim.nodes().count);
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), f);
  double m = 0;
  for (int i = 0; i < sim.nodes().count; ++i) {
    m = std::max(m, std::sqrt(h(i, 0) * h(i, 0) + h(i, 1) * h(i, 1) + h(i, 2) * h(i, 2)));
  }
  return m;
}

Simulation cube(const std::string& micromodulus) {
  test::CubeDeck deck;
  deck.nodes_per_side = kSide;
  deck.micromodulus = micromodulus;
  return Simulation(deck.deck());
}

TEST(PmbPatch, DilatationEnergyContinuumShowsStatedQuadratureError) {
  const double ratio = simple_cubic_quadrature_ratio(3.015);
  EXPECT_NEAR(ratio, 1.0987, 1e-4);  // the 9.87 % stated above
  const Simulation sim = cube("Continuum");
  const double eps = 1e-4;
  deform(sim, [&](std::array<double, 3> p) {
    for (double& c : p) c *= 1 + eps;
    return p;
  });
  const double w = energy_density_at(sim, central_node());
  EXPECT_NEAR(w / (4.5 * kBulk * eps * eps), ratio, 1e-9 * ratio);
}

TEST(PmbPatch, DilatationEnergyCalibratedEqualsContinuum) {
  for (const char* mode : {"Lattice", "Node Family"}) {
    const Simulation sim = cube(mode);
    const double eps = 1e-4;
    deform(sim, [&](std::array<double, 3> p) {
      for (double& c : p) c *= 1 + eps;
      return p;
    });
    // Bond stretch is (1+eps) - 1 exactly up to round-off of about 1e-16 / eps.
    EXPECT_NEAR(energy_density_at(sim, central_node()) / (4.5 * kBulk * eps * eps), 1.0, 1e-9)
        << mode;
  }
}

TEST(PmbPatch, RigidMotionGivesNoForce) {
  const Simulation sim = cube("Node Family");
  const double eps = 1e-3;
  deform(sim, [&](std::array<double, 3> p) {
    p[0] *= 1 + eps;  // reference: a 1e-3 uniaxial stretch
    return p;
  });
  const double reference = max_force(sim);
  ASSERT_GT(reference, 0);

  deform(sim, [](std::array<double, 3> p) {  // translation by 3 mm
    return std::array<double, 3>{p[0] + 3e-3, p[1] - 2e-3, p[2] + 1e-3};
  });
  EXPECT_LT(max_force(sim) / reference, 1e-9);

  // Finite rotation by 30 degrees about an oblique axis, plus translation (Rodrigues).
  const double angle = kPi / 6;
  const std::array<double, 3> axis = {1 / std::sqrt(3.0), 1 / std::sqrt(3.0), 1 / std::sqrt(3.0)};
  deform(sim, [&](std::array<double, 3> p) {
    const double c = std::cos(angle), s = std::sin(angle);
    const double dot = axis[0] * p[0] + axis[1] * p[1] + axis[2] * p[2];
    const std::array<double, 3> cross = {axis[1] * p[2] - axis[2] * p[1],
                                         axis[2] * p[0] - axis[0] * p[2],
                                         axis[0] * p[1] - axis[1] * p[0]};
    std::array<double, 3> q;
    for (int d = 0; d < 3; ++d) q[d] = p[d] * c + cross[d] * s + axis[d] * dot * (1 - c) + 1e-3;
    return q;
  });
  EXPECT_LT(max_force(sim) / reference, 1e-9);
}

// The force loop's shared-constants path (a node whose neighbours share its constants takes its
// own instead of gathering theirs) against the gathered path, under a non-uniform deformation:
// each bond's stiffness changes by at most kSharedStiffnessTolerance / 2 (relative), so a node's
// force by at most that times the sum of its bonds' force magnitudes, bounded here by the
// gathered path's sum over bonds of |c s V| (computed below from the same stretches).
TEST(PmbPatch, SharedConstantsPathMatchesTheGatheredOne) {
  const Simulation sim = cube("Node Family");
  deform(sim, [](std::array<double, 3> p) {
    const double k = 2 * kPi / 5e-3;  // a 5 mm wave in each direction, strains ~1e-3
    return std::array<double, 3>{p[0] + 1e-6 * std::sin(k * p[1]), p[1] + 1e-6 * std::cos(k * p[2]),
                                 p[2] + 1e-6 * std::sin(k * p[0] + 1)};
  });
  const int n = sim.nodes().count;
  BondKernelData gathered = sim.bond_data();
  BondKernelData shared = gathered;
  shared.shared_constants = mark_shared_constants(gathered, n);
  VectorField fg("fg", n), fs("fs", n);
  compute_bond_forces(gathered, fg, n);
  compute_bond_forces(shared, fs, n);
  auto hg = Kokkos::create_mirror_view_and_copy(HostSpace(), fg);
  auto hs = Kokkos::create_mirror_view_and_copy(HostSpace(), fs);
  auto flags = Kokkos::create_mirror_view_and_copy(HostSpace(), shared.shared_constants);
  auto y = Kokkos::create_mirror_view_and_copy(HostSpace(), gathered.y);
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), gathered.offsets);
  auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), gathered.neighbors);
  auto inv_length = Kokkos::create_mirror_view_and_copy(HostSpace(), gathered.inv_length);
  auto k = Kokkos::create_mirror_view_and_copy(HostSpace(), gathered.stiffness);
  auto volume = Kokkos::create_mirror_view_and_copy(HostSpace(), gathered.volume);
  int marked = 0, interior = 0;
  for (int i = 0; i < n; ++i) {
    marked += flags(i);
    double magnitude = 0;  // sum over bonds of |c s V_j|
    for (auto b = offsets(i); b < offsets(i + 1); ++b) {
      const int j = neighbors(b);
      double r2 = 0;
      for (int d = 0; d < 3; ++d) r2 += (y(j, d) - y(i, d)) * (y(j, d) - y(i, d));
      magnitude += std::fabs(0.5 * (k(i) + k(j)) * (std::sqrt(r2) * inv_length(b) - 1) * volume(j));
    }
    for (int d = 0; d < 3; ++d) {
      EXPECT_LE(std::fabs(hs(i, d) - hg(i, d)), kSharedStiffnessTolerance * magnitude) << i;
    }
    // Nodes at least two horizons (6 spacings) from every face have whole families of interior
    // nodes, whose Node Family stiffness agrees to round-off: they must be marked.
    bool deep = true;
    int c[3] = {i % kSide, (i / kSide) % kSide, i / (kSide * kSide)};
    for (int a : c) deep &= a >= 6 && a < kSide - 6;
    interior += deep;
    if (deep) {
      EXPECT_TRUE(flags(i)) << i;
    }
  }
  EXPECT_EQ(interior, 64);
  EXPECT_GE(marked, interior);
  EXPECT_LT(marked, n);  // surface nodes (corrected stiffness) are not
}

}  // namespace
}  // namespace pdimpact
