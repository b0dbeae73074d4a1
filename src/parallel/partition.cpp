#include "pdimpact/parallel/partition.hpp"

#include <algorithm>
#include <functional>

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
  for (const auto& [q, g] : ghosts) {
    p.global_to_local[g] = p.local_count();
    p.local_to_global.push_back(g);
  }
  p.halo = connect_halo(ghosts, p.owned, ranks, [&](int g) { return p.global_to_local[g]; });
  return p;
}

Halo connect_halo(const std::vector<std::pair<int, int>>& ghosts, int first_ghost_row, int ranks,
                  const std::function<int(int)>& owned_row) {
  std::vector<Halo::Neighbor> halo;
  std::vector<std::vector<std::int64_t>> wanted(ranks);
  int row = first_ghost_row;
  for (const auto& [q, g] : ghosts) {
    if (halo.empty() || halo.back().rank != q) {
      halo.emplace_back();
      halo.back().rank = q;
      halo.back().receive_begin = row;
    }
    ++halo.back().receive_count;
    ++row;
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
      halo.back().receive_begin = row;
      it = halo.end() - 1;
    }
    for (auto g : requested[q]) it->send.push_back(owned_row(static_cast<int>(g)));
  }
  std::sort(halo.begin(), halo.end(), [](const auto& a, const auto& b) { return a.rank < b.rank; });
  return Halo(std::move(halo));
}
void number_owned_bonds(Partition& p, const BondList& bonds, long long total_nodes) {
  const auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), bonds.offsets);
  p.bond_count.assign(p.owned, 0);
  for (int i = 0; i < p.owned; ++i) p.bond_count[i] = static_cast<int>(offsets(i + 1) - offsets(i));
  const std::vector<int> ids(p.local_to_global.begin(), p.local_to_global.begin() + p.owned);
  p.first_bond = global_first_bonds(ids, p.bond_count, total_nodes);
}

std::vector<std::int64_t> global_first_bonds(const std::vector<int>& ids,
                                             const std::vector<int>& bond_counts,
                                             long long total_nodes) {
  // Global ids are dealt to the ranks in equal consecutive blocks; each block's owner sums the
  // counts it receives, and the blocks' totals are scanned in rank order.
  const int ranks = comm::size();
  const long long block = (total_nodes + ranks - 1) / std::max(ranks, 1);
  auto block_of = [&](int g) { return static_cast<int>(g / std::max(block, 1LL)); };
  std::vector<std::vector<std::int64_t>> send(ranks);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    send[block_of(ids[k])].insert(send[block_of(ids[k])].end(), {ids[k], bond_counts[k]});
  }
  const auto received = comm::exchange(send);
  const long long first_id = block * comm::rank();
  std::vector<std::int64_t> first(
      static_cast<std::size_t>(std::max(0LL, std::min(block, total_nodes - first_id))) + 1, 0);
  for (const auto& from : received) {
    for (std::size_t k = 0; k < from.size(); k += 2) first[from[k] - first_id + 1] = from[k + 1];
  }
  for (std::size_t k = 1; k < first.size(); ++k) first[k] += first[k - 1];
  const std::vector<std::int64_t> totals =
      comm::all_gather(std::vector<std::int64_t>{first.back()});
  std::int64_t before = 0;
  for (int q = 0; q < comm::rank(); ++q) before += totals[q];
  std::vector<std::vector<std::int64_t>> reply(ranks);
  for (int q = 0; q < ranks; ++q) {
    for (std::size_t k = 0; k < received[q].size(); k += 2) {
      reply[q].push_back(before + first[received[q][k] - first_id]);
    }
  }
  const auto answers = comm::exchange(reply);
  std::vector<std::int64_t> result(ids.size());
  std::vector<std::size_t> next(ranks, 0);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const int q = block_of(ids[k]);
    result[k] = answers[q][next[q]++];
  }
  return result;
}

}  // namespace pdimpact
