// Must show 1: the cell-binned bond list equals the brute-force O(N^2) list, node by node, on a
// lattice and on a randomly perturbed lattice.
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

void expect_brute_force_families(const VectorField& x, double horizon) {
  const BondList bonds = build_bond_list(x, horizon);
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
