#pragma once
// This rank's part of the model: the nodes it owns (by recursive coordinate bisection), in
// ascending global id, then ghost copies of every node an owned node is bonded to, grouped by
// owning rank. Bonds are kept for owned nodes only, in their global order, so each node sums its
// bonds exactly as on one rank. make_partition cuts a model built whole on every rank;
// build_local_lattice_model (parallel/local_lattice_model.hpp) builds only this rank's part.
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "pdimpact/core/types.hpp"
#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/parallel/halo.hpp"

namespace pdimpact {

struct Partition {
  int owned = 0;
  std::vector<int> local_to_global;  // owned nodes, then ghosts
  // -1 where neither owned nor a ghost here; empty where the model was never whole on this rank
  std::vector<int> global_to_local;
  // Per owned node: the global index of its first bond and its bond count (its local bonds are
  // the global ones in order).
  std::vector<std::int64_t> first_bond;
  std::vector<int> bond_count;
  Halo halo;

  int local_count() const { return static_cast<int>(local_to_global.size()); }
  int ghosts() const { return local_count() - owned; }
  /// The global bond index of each local bond (8 B per bond: built when needed, not kept).
  std::vector<std::int64_t> global_bonds() const;
};

/// This rank's partition of the nodes with positions `x` and bonds `bonds` over `ranks` ranks.
/// The ghosts also cover the bonds of `also` (a mixed deck's PMB part), whose own rows
/// owned_bond_rows gives.
Partition make_partition(const VectorField& x, const BondList& bonds, int ranks, int rank,
                         const BondList* also = nullptr);

/// The halo for ghosts (owner, global id), sorted, in local rows from first_ghost_row on: each
/// owner learns which of its nodes to send (owned_row: the local row of an owned global id).
/// Collective.
Halo connect_halo(const std::vector<std::pair<int, int>>& ghosts, int first_ghost_row, int ranks,
                  const std::function<int(int)>& owned_row);

/// The global index of the first bond of each node with global id ids[k] and bond_counts[k]
/// bonds, the whole model's bonds ordered by global id: every node of the `total_nodes` is owned
/// by one rank, which passes it. Collective; memory per rank O(total_nodes / ranks).
std::vector<std::int64_t> global_first_bonds(const std::vector<int>& ids,
                                             const std::vector<int>& bond_counts,
                                             long long total_nodes);

/// Sets p's bond counts and first bonds from the owned rows of this rank's `bonds` (owned nodes
/// first, ascending global id), the whole model's bonds ordered by global id. Collective.
void number_owned_bonds(Partition& p, const BondList& bonds, long long total_nodes);

/// The global index of each of the owned nodes' bonds in the whole-model list `bonds`.
std::vector<std::int64_t> owned_bond_rows(const BondList& bonds, const Partition& p);

}  // namespace pdimpact
