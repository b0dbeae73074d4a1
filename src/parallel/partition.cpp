#include "pdimpact/parallel/partition.hpp"

#include <algorithm>

#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/parallel/decomposition.hpp"

namespace pdimpact {

std::vector<std::int64_t> Partition::global_bonds() const {
  std::vector<std::int64_t> bonds;
  for (int i = 0; i < owned; ++i) {
    for (int k = 0; k < bond_count[i]; ++k) bonds.push_back(first_bond[i] + k);
  }
  return bonds;
}

std::vector<std::int64_t> owned_bond_rows(const BondList& bonds, const Partition& p) {
  const auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.offsets);
  std::vector<std::int64_t> rows;
  for (int i = 0; i < p.owned; ++i) {
    const int g = p.local_to_global[i];
    for (auto b = offsets(g); b < offsets(g + 1); ++b) rows.push_back(b);
  }
  return rows;
}

Partition make_partition(const VectorField& x, const BondList& bonds, int ranks, int rank,
                         const BondList* also) {
  const int n = static_cast<int>(x.extent(0));
  const std::vector<int> owner = ranks > 1 ? bisect_nodes(x, ranks) : std::vector<int>(n, 0);
  const auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.offsets);
  const auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.neighbors);

  Partition p;
  p.global_to_local.assign(n, -1);
  for (int g = 0; g < n; ++g) {
    if (owner[g] != rank) continue;
    p.global_to_local[g] = static_cast<int>(p.local_to_global.size());
    p.local_to_global.push_back(g);
    p.first_bond.push_back(offsets(g));
    p.bond_count.push_back(static_cast<int>(offsets(g + 1) - offsets(g)));
  }
  p.owned = p.local_count();
  // Ghosts: the owned nodes' bond partners owned elsewhere, by (owner, global id).
  std::vector<std::pair<int, int>> ghosts;
  auto add_ghosts = [&](const auto& first, const auto& partner) {
    for (int k = 0; k < p.owned; ++k) {
      const int g = p.local_to_global[k];
      for (auto b = first(g); b < first(g + 1); ++b) {
        const int j = partner(b);
        if (owner[j] != rank) ghosts.emplace_back(owner[j], j);
      }
    }
  };
  add_ghosts(offsets, neighbors);
  if (also) {
    add_ghosts(Kokkos::create_mirror_view_and_copy(HostSpace(), also->offsets),
               Kokkos::create_mirror_view_and_copy(HostSpace(), also->neighbors));
  }
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());

  std::vector<Halo::Neighbor> halo;
  std::vector<std::vector<std::int64_t>> wanted(ranks);
  for (const auto& [q, g] : ghosts) {
    if (halo.empty() || halo.back().rank != q) {
      halo.emplace_back();
      halo.back().rank = q;
      halo.back().receive_begin = p.local_count();
    }
    ++halo.back().receive_count;
    p.global_to_local[g] = p.local_count();
    p.local_to_global.push_back(g);
    wanted[q].push_back(g);
  }
  // Each owner learns which of its nodes every other rank holds as ghosts, in that rank's order.
  const auto requested = comm::exchange(wanted);
  for (int q = 0; q < ranks; ++q) {
    if (requested[q].empty()) continue;
    auto it = std::find_if(halo.begin(), halo.end(), [&](const auto& h) { return h.rank == q; });
    if (it == halo.end()) {
      halo.emplace_back();
      halo.back().rank = q;
      halo.back().receive_begin = p.local_count();
      it = halo.end() - 1;
    }
    for (auto g : requested[q]) it->send.push_back(p.global_to_local[g]);
  }
  std::sort(halo.begin(), halo.end(), [](const auto& a, const auto& b) { return a.rank < b.rank; });
  p.halo = Halo(std::move(halo));
  return p;
}

}  // namespace pdimpact
