#include "pdimpact/parallel/local_lattice_model.hpp"

#include <algorithm>
#include <limits>
#include <tuple>

#include "pdimpact/core/device_array.hpp"
#include "pdimpact/geometry/lattice_nodes.hpp"
#include "pdimpact/parallel/lattice_partition.hpp"
#include "pdimpact/parallel/local_model.hpp"

namespace pdimpact {

CellLayout body_cell_layout(const std::vector<Region>& regions, double horizon) {
  long long nodes = 0;
  for (const Region& r : regions) nodes += r.node_count();
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    lo[d] = std::numeric_limits<double>::infinity();
    hi[d] = -lo[d];
  }
  for (const Region& r : regions) {
    if (r.node_count() == 0) continue;
    const auto axes = lattice_axes(r);
    for (int d = 0; d < 3; ++d) {
      const auto [a, b] = std::minmax_element(axes[d].begin(), axes[d].end());
      lo[d] = std::min(lo[d], *a);
      hi[d] = std::max(hi[d], *b);
    }
  }
  return cell_layout(lo, hi, nodes, horizon);
}

bool builds_local_part(const std::vector<Region>& regions) {
  const bool laminates =
      std::any_of(regions.begin(), regions.end(), [](const Region& r) { return r.laminate >= 0; });
  return std::all_of(regions.begin(), regions.end(), [&](const Region& r) {
    return is_plain_lattice(r) && (r.laminate >= 0) == laminates;
  });
}

LocalLatticeModel build_local_lattice_model(const std::vector<Region>& regions, double horizon,
                                            int ranks, int rank) {
  LocalLatticeModel m;
  for (const Region& r : regions) m.global_nodes += r.node_count();
  const LatticePartition parts(regions, ranks);

  // Candidates: the nodes of this rank's part and within a horizon of it, owned ones first.
  std::array<double, 3> lo = parts.lower(rank), hi = parts.upper(rank);
  const double margin = horizon * (1 + 1e-9);  // LatticePartition::nodes_near's
  for (int d = 0; d < 3; ++d) {
    lo[d] -= margin;
    hi[d] += margin;
  }
  Nodes candidates;
  std::vector<int> owner;  // per candidate
  int owned = 0;
  {
    const Nodes near = generate_nodes_in_box(regions, lo, hi);
    const auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), near.x);
    std::vector<int> order, owner_of(near.count);
    for (int i = 0; i < near.count; ++i) owner_of[i] = parts.owner({x(i, 0), x(i, 1), x(i, 2)});
    for (int i = 0; i < near.count; ++i) {
      if (owner_of[i] == rank) order.push_back(i);
    }
    owned = static_cast<int>(order.size());
    for (int i = 0; i < near.count; ++i) {
      if (owner_of[i] != rank) order.push_back(i);
    }
    for (int i : order) owner.push_back(owner_of[i]);
    candidates = take_node_rows(near, order, owned);
  }
  BondList bonds = build_bond_list(candidates.x, candidates.global_id, owned, horizon,
                                   body_cell_layout(regions, horizon));

  // Ghosts: the candidates an owned node is bonded to, by (owner, global id).
  std::vector<char> reached(candidates.count, 0);
  {
    const auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.neighbors);
    for (std::size_t b = 0; b < neighbors.extent(0); ++b) reached[neighbors(b)] = 1;
  }
  const auto id = Kokkos::create_mirror_view_and_copy(HostSpace(), candidates.global_id);
  std::vector<std::tuple<int, int, int>> ghosts;  // owner, global id, candidate row
  for (int c = owned; c < candidates.count; ++c) {
    if (reached[c]) ghosts.emplace_back(owner[c], id(c), c);
  }
  std::sort(ghosts.begin(), ghosts.end());
  std::vector<int> rows(owned), row_of(candidates.count, -1);
  for (int i = 0; i < owned; ++i) rows[i] = row_of[i] = i;
  std::vector<std::pair<int, int>> halo_ghosts;
  for (const auto& [q, g, c] : ghosts) {
    row_of[c] = static_cast<int>(rows.size());
    rows.push_back(c);
    halo_ghosts.emplace_back(q, g);
  }
  m.nodes = rows.size() == static_cast<std::size_t>(candidates.count)
                ? candidates  // nothing to leave out (one rank)
                : take_node_rows(candidates, rows, owned);
  candidates = Nodes();
  const IndexField local_row = to_device(row_of, "pdimpact::local_row");
  const IndexField neighbors = bonds.neighbors;
  Kokkos::parallel_for(
      "pdimpact::local_partners", Kokkos::RangePolicy<ExecSpace>(0, bonds.count()),
      KOKKOS_LAMBDA(std::int64_t b) { neighbors(b) = local_row(neighbors(b)); });
  // Ghost rows: empty, as the candidates beyond the owned ones had.
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.offsets);
  OffsetField local_offsets("pdimpact::bond_offsets", m.nodes.count + 1);
  auto h_offsets = Kokkos::create_mirror_view(local_offsets);
  for (int i = 0; i <= m.nodes.count; ++i) h_offsets(i) = offsets(std::min(i, owned));
  Kokkos::deep_copy(local_offsets, h_offsets);
  bonds.offsets = local_offsets;
  m.bonds = bonds;

  Partition& p = m.partition;
  p.owned = owned;
  const auto local_id = Kokkos::create_mirror_view_and_copy(HostSpace(), m.nodes.global_id);
  p.local_to_global.assign(local_id.data(), local_id.data() + m.nodes.count);
  const auto first = p.local_to_global.begin(), last = first + owned;
  p.halo = connect_halo(halo_ghosts, owned, ranks, [&](int g) {
    return static_cast<int>(std::lower_bound(first, last, g) - first);  // ascending global id
  });
  return m;
}

}  // namespace pdimpact
