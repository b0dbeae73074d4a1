// Bond filters on a 12 x 8 x 3 lattice (spacing 1, horizon 3.015), the rectangle in a plane
// x = const from y = -0.5 to 3.3 through the whole thickness, against an independent
// axis-aligned test (the bond's ends on either side of the plane, its crossing y in range):
// - between node planes (x = 5.5): no kept bond crosses, every crossing bond is gone (both
//   copies), the kept bonds keep their order and data;
// - on a node plane (x = 5): the half-open rule (a node on the plane is on the side the normal
//   Edge A x Edge B = +x points away from) cuts the bonds from x = 5 to x > 5, not those to x < 5.
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "pdimpact/family/bond_filter.hpp"

namespace pdimpact {
namespace {

constexpr int kNx = 12, kNy = 8, kNz = 3;
constexpr double kY0 = -0.5, kY1 = 3.3;

VectorField lattice() {
  VectorField x("x", kNx * kNy * kNz);
  auto hx = Kokkos::create_mirror_view(x);
  int n = 0;
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i, ++n) {
        hx(n, 0) = i;
        hx(n, 1) = j;
        hx(n, 2) = k;
      }
  Kokkos::deep_copy(x, hx);
  return x;
}

/// The bond p-q crosses the plane x = plane within kY0 <= y <= kY1, the half-open rule: a
/// point on the plane lies on the x < plane side.
bool crosses_plane(const double p[3], const double q[3], double plane) {
  if ((p[0] > plane) == (q[0] > plane)) return false;
  const double* low = p[0] <= plane ? p : q;
  const double* high = p[0] <= plane ? q : p;
  const double y = low[1] + (plane - low[0]) / (high[0] - low[0]) * (high[1] - low[1]);
  return y >= kY0 && y <= kY1;
}

void expect_filtered(double plane) {
  const VectorField x = lattice();
  const BondList bonds = build_bond_list(x, 3.015);
  const BondFilter filter{"crack", {plane, kY0, -1}, {0, kY1 - kY0, 0}, {0, 0, 4}};
  std::vector<std::int64_t> cut;
  const BondList kept = remove_filtered_bonds(bonds, x, {filter}, cut);
  const auto hx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x);
  auto pairs = [&](const BondList& list) {
    const auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.offsets);
    const auto neighbors = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.neighbors);
    const auto inv_length =
        Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), list.inv_length);
    std::vector<std::pair<std::pair<int, int>, double>> out;
    for (int i = 0; i + 1 < static_cast<int>(offsets.extent(0)); ++i) {
      for (auto b = offsets(i); b < offsets(i + 1); ++b) {
        out.push_back({{i, neighbors(b)}, inv_length(b)});
      }
    }
    return out;
  };
  std::vector<std::pair<std::pair<int, int>, double>> expected;
  std::int64_t crossing = 0;
  for (const auto& bond : pairs(bonds)) {
    const auto [i, j] = bond.first;
    const double p[3] = {hx(i, 0), hx(i, 1), hx(i, 2)}, q[3] = {hx(j, 0), hx(j, 1), hx(j, 2)};
    if (crosses_plane(p, q, plane)) {
      ++crossing;
    } else {
      expected.push_back(bond);
    }
  }
  ASSERT_GT(crossing, 0);
  EXPECT_EQ(pairs(kept), expected);  // no crossing bond kept, none other lost, same order
  ASSERT_EQ(cut.size(), 1u);
  EXPECT_EQ(cut[0], crossing);
  std::set<std::pair<int, int>> stored;
  for (const auto& bond : expected) stored.insert(bond.first);
  for (const auto& [i, j] : stored) EXPECT_TRUE(stored.count({j, i})) << i << "-" << j;
}

TEST(BondFilter, NoBondCrossesARectangleBetweenNodePlanes) {
  expect_filtered(5.5);
}

TEST(BondFilter, ANodeOnThePlaneLiesOnOneSide) {
  expect_filtered(5.0);
}

}  // namespace
}  // namespace pdimpact
