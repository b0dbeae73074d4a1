// Issue 5: the recursive coordinate bisection balances the nodes and cuts along the longest
// side; a rank's part holds every bond partner of its owned nodes, with each owned node's bonds
// in their global order (what makes the MPI results equal the 1-rank ones). The halo's send
// lists need the other ranks: the MPI ctests (compare_runs.py --mpiexec) cover them.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/parallel/decomposition.hpp"
#include "pdimpact/parallel/local_model.hpp"
#include "pdimpact/parallel/partition.hpp"

namespace pdimpact {
namespace {

VectorField lattice(int nx, int ny, int nz, double h) {
  VectorField x("x", nx * ny * nz);
  auto hx = Kokkos::create_mirror_view(x);
  int n = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i, ++n) {
        hx(n, 0) = i * h;
        hx(n, 1) = j * h;
        hx(n, 2) = k * h;
      }
  Kokkos::deep_copy(x, hx);
  return x;
}

TEST(Partition, BisectionBalancesAndCutsTheLongestSide) {
  const VectorField x = lattice(12, 6, 4, 1.0);  // 288 nodes
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), x);
  for (int ranks : {2, 3, 5}) {
    const std::vector<int> owner = bisect_nodes(x, ranks);
    std::vector<int> count(ranks, 0);
    for (int o : owner) ++count[o];
    const auto [lo, hi] = std::minmax_element(count.begin(), count.end());
    EXPECT_LE(*hi - *lo, 1) << ranks << " ranks";
    EXPECT_EQ(owner, bisect_nodes(x, ranks)) << "the same partition every time";
  }
  // Two ranks: the cut is across x (12 nodes long), at x = 5.5.
  const std::vector<int> owner = bisect_nodes(x, 2);
  for (int i = 0; i < 288; ++i) EXPECT_EQ(owner[i], hx(i, 0) < 5.5 ? 0 : 1) << "node " << i;
}

TEST(Partition, OwnedNodesKeepTheirBondsInGlobalOrder) {
  const VectorField x = lattice(10, 8, 3, 1.0);
  const BondList bonds = build_bond_list(x, 2.01);
  const Partition p = make_partition(x, bonds, 2, 1);
  const BondList local = local_bonds(bonds, p);
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.offsets);
  auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.neighbors);
  auto local_offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), local.offsets);
  auto local_neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), local.neighbors);
  EXPECT_EQ(p.owned, 120);
  EXPECT_GT(p.ghosts(), 0);
  EXPECT_TRUE(std::is_sorted(p.local_to_global.begin(), p.local_to_global.begin() + p.owned));
  std::set<int> partners;
  for (int i = 0; i < p.owned; ++i) {
    const int g = p.local_to_global[i];
    ASSERT_EQ(local_offsets(i + 1) - local_offsets(i), offsets(g + 1) - offsets(g));
    for (auto b = offsets(g); b < offsets(g + 1); ++b) {
      const int j = local_neighbors(local_offsets(i) + (b - offsets(g)));
      ASSERT_GE(j, 0);
      EXPECT_EQ(p.local_to_global[j], neighbors(b)) << "bond " << b;
      if (j >= p.owned) partners.insert(j);
    }
  }
  EXPECT_EQ(static_cast<int>(partners.size()), p.ghosts()) << "every ghost is a bond partner";
  for (int i = p.owned; i < p.local_count(); ++i) {
    EXPECT_EQ(local_offsets(i + 1), local_offsets(i)) << "ghosts store no bonds";
  }
}

}  // namespace
}  // namespace pdimpact
