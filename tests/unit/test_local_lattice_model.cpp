// Issue 17: a rank builds only its part of a PMB body, and what it builds is what the whole
// model holds: the nodes of a box with their global ids and attributes bitwise, a partition
// from lattice counts that balances and owns every node once, and each owned node's bonds in
// the whole model's order. (The halo and the global bond offsets need other ranks: the MPI
// ctests compare 1, 2 and 3 ranks' set-up and results bitwise, compare_runs.py.)
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

#include "deck_text.hpp"
#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/geometry/lattice_nodes.hpp"
#include "pdimpact/parallel/lattice_partition.hpp"
#include "pdimpact/parallel/local_lattice_model.hpp"
#include "pdimpact/setup/model_description.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

/// A 1 mm block under a two-layer plate (1.5 mm layers): two lattices of different spacing.
std::vector<Region> block_and_plate(double* horizon) {
  const std::string xml = list(
      "pdimpact",
      list("Discretization", param("Grid Spacing", "1 mm") + param("Horizon", "2.5 mm")) +
          list("Materials", list("solid", param("Model", "PMB") + param("Density", "2440 kg/m^3") +
                                              param("Bulk Modulus", "48 GPa"))) +
          list("Regions",
               list("block", param("Material", "solid") + param("Lower Corner", "0 0 0 mm") +
                                 param("Upper Corner", "11 7 4 mm")) +
                   list("plate", param("Shape", "Plate") + param("Material", "solid") +
                                     param("Center", "5.5 3.5 5.5 mm") + param("Length", "11 mm") +
                                     param("Width", "7 mm") + param("Thickness", "3 mm") +
                                     param("Layers", "2", "int"))));
  const auto deck = input::Deck::parse(xml, "block.xml", *deck_schema());
  ModelDescription model = describe_model(deck.root());
  *horizon = model.horizon;
  return model.regions;
}

template <class View>
auto host(const View& v) {
  return Kokkos::create_mirror_view_and_copy(HostSpace(), v);
}

template <class View>
bool same_rows(const View& a, const View& b, const std::vector<int>& rows_of_b) {
  const auto ha = host(a), hb = host(b);
  const std::size_t width = ha.extent(0) ? ha.span() / ha.extent(0) : 1;
  for (std::size_t k = 0; k < rows_of_b.size(); ++k) {
    for (std::size_t c = 0; c < width; ++c) {
      if (!(ha.data()[rows_of_b[k] * width + c] == hb.data()[k * width + c])) return false;
    }
  }
  return true;
}

/// Every array of `part` equals the whole model's rows of its global ids.
void expect_rows_of_whole(const Nodes& whole, const Nodes& part) {
  const auto id = host(part.global_id);
  const std::vector<int> rows(id.data(), id.data() + part.count);
  EXPECT_TRUE(same_rows(whole.x, part.x, rows));
  EXPECT_TRUE(same_rows(whole.volume, part.volume, rows));
  EXPECT_TRUE(same_rows(whole.material, part.material, rows));
  EXPECT_TRUE(same_rows(whole.region, part.region, rows));
  EXPECT_TRUE(same_rows(whole.layer, part.layer, rows));
  EXPECT_TRUE(same_rows(whole.fiber_angle, part.fiber_angle, rows));
  EXPECT_TRUE(same_rows(whole.ply, part.ply, rows));
}

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(LocalLattice, BoxGenerationGivesTheWholeModelsNodesAndIds) {
  double horizon = 0;
  const auto regions = block_and_plate(&horizon);
  const Nodes whole = generate_nodes(regions, "block.xml");
  const Nodes all = generate_nodes_in_box(regions, {-kInf, -kInf, -kInf}, {kInf, kInf, kInf});
  ASSERT_EQ(all.count, whole.count);
  EXPECT_TRUE(same_rows(whole.global_id, all.global_id,
                        [&] {
                          std::vector<int> rows(whole.count);
                          for (int i = 0; i < whole.count; ++i) rows[i] = i;
                          return rows;
                        }()))
      << "the ids are the whole model's rows, in order";
  expect_rows_of_whole(whole, all);

  // A box: exactly the whole model's nodes inside it (closed), in ascending id.
  const std::array<double, 3> lo{2.5e-3, 1e-3, 3.5e-3}, hi{6e-3, 4.5e-3, 6.25e-3};
  const Nodes box = generate_nodes_in_box(regions, lo, hi);
  const auto x = host(whole.x);
  std::vector<int> inside;
  for (int i = 0; i < whole.count; ++i) {
    bool in = true;
    for (int d = 0; d < 3; ++d) in = in && x(i, d) >= lo[d] && x(i, d) <= hi[d];
    if (in) inside.push_back(i);
  }
  ASSERT_GT(inside.size(), 0u);
  const auto id = host(box.global_id);
  EXPECT_EQ(std::vector<int>(id.data(), id.data() + box.count), inside);
  expect_rows_of_whole(whole, box);
}

TEST(LocalLattice, BoxGenerationGivesALaminatesLayers) {
  // A laminate's layers are centred from its top down, each its own thickness.
  const auto deck = input::Deck::load(
      std::string(PDIMPACT_SOURCE_DIR) + "/xml/coupons/tension_0.xml", *deck_schema());
  const auto regions = describe_model(deck.root()).regions;
  ASSERT_TRUE(std::all_of(regions.begin(), regions.end(), is_plain_lattice));
  ASSERT_GE(regions.front().laminate, 0);
  const Nodes whole = generate_nodes(regions, "tension_0.xml");
  const Nodes all = generate_nodes_in_box(regions, {-kInf, -kInf, -kInf}, {kInf, kInf, kInf});
  ASSERT_EQ(all.count, whole.count);
  expect_rows_of_whole(whole, all);
}

TEST(LocalLattice, PartitionFromLatticeCountsOwnsEveryNodeOnceAndBalances) {
  double horizon = 0;
  const auto regions = block_and_plate(&horizon);
  const Nodes whole = generate_nodes(regions, "block.xml");
  const auto x = host(whole.x);
  for (int ranks : {1, 2, 3, 5, 8}) {
    const LatticePartition parts(regions, ranks);
    std::vector<long long> owned(ranks, 0);
    for (int i = 0; i < whole.count; ++i) {
      const std::array<double, 3> p{x(i, 0), x(i, 1), x(i, 2)};
      const int r = parts.owner(p);
      ASSERT_GE(r, 0);
      ASSERT_LT(r, ranks);
      for (int d = 0; d < 3; ++d) {  // inside its owner's part
        EXPECT_GE(p[d], parts.lower(r)[d]);
        EXPECT_LT(p[d], parts.upper(r)[d]);
      }
      ++owned[r];
    }
    for (int r = 0; r < ranks; ++r) {
      EXPECT_EQ(owned[r], parts.nodes(r)) << ranks << " ranks";
      // The memory estimate's count of a part's candidates: the nodes its builder generates.
      std::array<double, 3> lo = parts.lower(r), hi = parts.upper(r);
      for (int d = 0; d < 3; ++d) {
        lo[d] -= horizon * (1 + 1e-9);
        hi[d] += horizon * (1 + 1e-9);
      }
      EXPECT_EQ(parts.nodes_near(r, horizon), generate_nodes_in_box(regions, lo, hi).count)
          << ranks << " ranks, part " << r;
    }
    // Cuts fall between node planes, so a part is off its share by at most a plane per cut
    // level: here (11 x 7 x 4 + 11 x 7 x 2 = 462 nodes) at most 77 nodes (an x-y plane).
    const auto [least, most] = std::minmax_element(owned.begin(), owned.end());
    EXPECT_LE(*most - *least, 77) << ranks << " ranks";
  }
}

TEST(LocalLattice, OwnedBondsComeInTheWholeModelsOrder) {
  double horizon = 0;
  const auto regions = block_and_plate(&horizon);
  const Nodes whole = generate_nodes(regions, "block.xml");
  const BondList all = build_bond_list(whole.x, horizon);
  const auto offsets = host(all.offsets);
  const auto neighbors = host(all.neighbors);
  const auto inv_length = host(all.inv_length);
  // Each rank's candidates (its part and a horizon around it): the owned nodes' bonds, found in
  // the body's cell layout with global ids as keys, are the whole model's rows.
  const int ranks = 3;
  const LatticePartition parts(regions, ranks);
  for (int r = 0; r < ranks; ++r) {
    std::array<double, 3> lo = parts.lower(r), hi = parts.upper(r);
    for (int d = 0; d < 3; ++d) {
      lo[d] -= horizon * (1 + 1e-9);
      hi[d] += horizon * (1 + 1e-9);
    }
    Nodes near = generate_nodes_in_box(regions, lo, hi);
    const auto id = host(near.global_id);
    const auto x = host(near.x);
    // Owned rows first, as the builder orders them.
    std::vector<int> order;
    for (int pass = 0; pass < 2; ++pass) {
      for (int i = 0; i < near.count; ++i) {
        const bool own = parts.owner({x(i, 0), x(i, 1), x(i, 2)}) == r;
        if (own == (pass == 0)) order.push_back(i);
      }
    }
    const int owned = static_cast<int>(parts.nodes(r));
    VectorField y("y", near.count);
    IndexField key("key", near.count);
    auto hy = Kokkos::create_mirror_view(y);
    auto hkey = Kokkos::create_mirror_view(key);
    for (int k = 0; k < near.count; ++k) {
      for (int d = 0; d < 3; ++d) hy(k, d) = x(order[k], d);
      hkey(k) = id(order[k]);
    }
    Kokkos::deep_copy(y, hy);
    Kokkos::deep_copy(key, hkey);
    const BondList local =
        build_bond_list(y, key, owned, horizon, body_cell_layout(regions, horizon));
    const auto lo_off = host(local.offsets);
    const auto lo_nb = host(local.neighbors);
    const auto lo_inv = host(local.inv_length);
    for (int k = 0; k < owned; ++k) {
      const int g = hkey(k);
      ASSERT_EQ(lo_off(k + 1) - lo_off(k), offsets(g + 1) - offsets(g)) << "node " << g;
      for (auto b = offsets(g), c = lo_off(k); b < offsets(g + 1); ++b, ++c) {
        EXPECT_EQ(hkey(lo_nb(c)), neighbors(b)) << "node " << g;
        EXPECT_EQ(lo_inv(c), inv_length(b)) << "node " << g;
      }
    }
    for (int k = owned; k < near.count; ++k) EXPECT_EQ(lo_off(k + 1), lo_off(k)) << "ghost rows";
  }
}

TEST(LocalLattice, OneRanksPartIsTheWholeModel) {
  double horizon = 0;
  const auto regions = block_and_plate(&horizon);
  const Nodes whole = generate_nodes(regions, "block.xml");
  const BondList all = build_bond_list(whole.x, horizon);
  LocalLatticeModel part = build_local_lattice_model(regions, horizon, 1, 0);
  number_owned_bonds(part.partition, part.bonds, part.global_nodes);
  EXPECT_EQ(part.global_nodes, whole.count);
  EXPECT_EQ(part.nodes.owned, whole.count);
  EXPECT_EQ(part.partition.ghosts(), 0);
  EXPECT_EQ(part.bonds.count(), all.count());
  std::vector<int> rows(whole.count);
  for (int i = 0; i < whole.count; ++i) rows[i] = i;
  EXPECT_TRUE(same_rows(all.offsets, part.bonds.offsets, [&] {
    std::vector<int> r(whole.count + 1);
    for (int i = 0; i <= whole.count; ++i) r[i] = i;
    return r;
  }()));
  EXPECT_TRUE(same_rows(all.neighbors, part.bonds.neighbors, [&] {
    std::vector<int> r(all.count());
    for (int b = 0; b < all.count(); ++b) r[b] = b;
    return r;
  }()));
  const auto offsets = host(all.offsets);
  for (int i = 0; i < whole.count; ++i) {
    EXPECT_EQ(part.partition.first_bond[i], offsets(i));
    EXPECT_EQ(part.partition.bond_count[i], offsets(i + 1) - offsets(i));
  }
  expect_rows_of_whole(whole, part.nodes);
}

}  // namespace
}  // namespace pdimpact
