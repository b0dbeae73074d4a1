#pragma once
// This rank's part of the model: the nodes it owns (by recursive coordinate bisection), in
// ascending global id, then ghost copies of every node an owned node is bonded to, grouped by
// owning rank. Bonds are kept for owned nodes only, in their global order, so each node sums its
// bonds exactly as on one rank. The model is built whole on every rank, then cut down.
#include <cstdint>
#include <vector>

#include "pdimpact/core/types.hpp"
#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/parallel/halo.hpp"

namespace pdimpact {

struct Partition {
  int owned = 0;
  std::vector<int> local_to_global;  // owned nodes, then ghosts
  std::vector<int> global_to_local;  // -1 where neither owned nor a ghost here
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

/// The global index of each of the owned nodes' bonds in the whole-model list `bonds`.
std::vector<std::int64_t> owned_bond_rows(const BondList& bonds, const Partition& p);

}  // namespace pdimpact
