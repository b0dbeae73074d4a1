// Must show 1: the cell-binned bond list equals the brute-force O(N^2) list, node by node, on a
// lattice and on a randomly perturbed lattice; with the bulk binning of the contact pair lists
// also when fragments lie far outside the bulk box.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "pdimpact/family/bond_list.hpp"

namespace pdimpact {
namespace {

VectorField lattice(int nx, int ny, int nz, double h, double perturbation, unsigned seed) {
  VectorField x("x", nx * ny * nz);
  auto hx = Kokkos::create_mirror_view(x);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-perturbation * h, perturbation * h);
  int n = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, ++n) {
        hx(n, 0) = i * h + jitter(rng);
        hx(n, 1) = j * h + jitter(rng);
        hx(n, 2) = k * h + jitter(rng);
      }
  Kokkos::deep_copy(x, hx);
  return x;
}

void expect_brute_force_families(const VectorField& x, double horizon,
                                 Binning binning = Binning::WholeBox) {
  const BondList bonds = build_bond_list(x, horizon, binning);
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), x);
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.offsets);
  auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.neighbors);
  auto inv_length = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.inv_length);
  const int n = static_cast<int>(x.extent(0));
  std::int64_t brute_total = 0;
  for (int i = 0; i < n; ++i) {
    std::set<int> expected;
    for (int j = 0; j < n; ++j) {
      if (j == i) continue;
      double r2 = 0;
      for (int d = 0; d < 3; ++d) r2 += (hx(j, d) - hx(i, d)) * (hx(j, d) - hx(i, d));
      if (r2 <= horizon * horizon) expected.insert(j);
    }
    brute_total += expected.size();
    std::set<int> found;
    for (auto b = offsets(i); b < offsets(i + 1); ++b) {
      EXPECT_TRUE(found.insert(neighbors(b)).second) << "duplicate bond at node " << i;
      double r2 = 0;
      for (int d = 0; d < 3; ++d) {
        r2 += (hx(neighbors(b), d) - hx(i, d)) * (hx(neighbors(b), d) - hx(i, d));
      }
      EXPECT_NEAR(inv_length(b) * std::sqrt(r2), 1.0, 1e-14);
    }
    ASSERT_EQ(found, expected) << "family of node " << i;
  }
  EXPECT_EQ(bonds.count(), brute_total);
}

TEST(NeighborSearch, LatticeMatchesBruteForce) {
  expect_brute_force_families(lattice(14, 11, 9, 1e-3, 0.0, 1), 3.015e-3);
}

TEST(NeighborSearch, PerturbedLatticeMatchesBruteForce) {
  // A horizon that is not a multiple of the spacing, and jitter up to 30 % of it, put many
  // pairs near the cut-off and across cell boundaries.
  expect_brute_force_families(lattice(13, 12, 10, 1e-3, 0.3, 7), 2.5e-3);
}

TEST(NeighborSearch, BulkBinningWithFarFragmentsMatchesBruteForce) {
  // A perturbed lattice (4,000 nodes) and 8 triples of fragments (each node within the horizon
  // of the next) up to 0.5 m away on every side: the bulk box leaves out the 4 outermost nodes
  // on each side, so the farthest triples lie outside it, in its boundary cells. The pair
  // lists must still be exact.
  const VectorField body = lattice(20, 20, 10, 1e-3, 0.3, 11);
  const int n = static_cast<int>(body.extent(0));
  VectorField x("x", n + 24);
  auto hx = Kokkos::create_mirror_view(x);
  auto hb = Kokkos::create_mirror_view_and_copy(HostSpace(), body);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) hx(i, d) = hb(i, d);
  }
  const double far[8][3] = {{0.5, 0.006, 0.004},  {-0.3, 0.2, 0.005},      {0.006, -0.45, 0.0},
                            {0.004, 0.005, 0.3},  {0.2, 0.2, -0.2},        {0.0135, 0.002, 0.004},
                            {0.006, 0.0125, 0.0}, {-0.0012, 0.003, 0.0105}};
  for (int f = 0; f < 8; ++f) {
    for (int k = 0; k < 3; ++k) {  // three nodes 0.8, 1.6 mm apart
      for (int d = 0; d < 3; ++d) hx(n + 3 * f + k, d) = far[f][d] + (d == k ? 0.8e-3 * k : 0.0);
    }
  }
  Kokkos::deep_copy(x, hx);
  expect_brute_force_families(x, 2.5e-3, Binning::Bulk);
}

TEST(NeighborSearch, FullListIsSymmetric) {
  const VectorField x = lattice(10, 10, 10, 1.0, 0.2, 3);
  const BondList bonds = build_bond_list(x, 2.2);
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.offsets);
  auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.neighbors);
  auto inv_length = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.inv_length);
  for (int i = 0; i < 1000; ++i) {
    for (auto b = offsets(i); b < offsets(i + 1); ++b) {
      const int j = neighbors(b);
      bool mirrored = false;
      for (auto c = offsets(j); c < offsets(j + 1); ++c) {
        // Both copies carry bitwise the same length, so they break at the same step.
        if (neighbors(c) == i) mirrored = inv_length(c) == inv_length(b);
      }
      EXPECT_TRUE(mirrored) << i << " - " << j;
    }
  }
}

}  // namespace
}  // namespace pdimpact
