#pragma once
// A rank's part of a body of plain lattice regions, built without the rest: the rank generates
// the nodes of its part of space (parallel/lattice_partition.hpp) and those within a horizon of
// it, finds its owned nodes' bonds in the whole body's cell layout (so each row's order is the
// one-rank order), and keeps as ghosts the nodes those bonds reach. Memory and work per rank
// scale with its part, not with the body.
#include <cstdint>
#include <vector>

#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/geometry/nodes.hpp"
#include "pdimpact/geometry/region.hpp"
#include "pdimpact/parallel/partition.hpp"

namespace pdimpact {

struct LocalLatticeModel {
  Nodes nodes;     // owned, then ghosts grouped by owner (global_id: the whole-model rows)
  BondList bonds;  // the owned nodes' bonds, partners in local rows; ghost rows empty
  // Owned nodes, ghosts and halo; global_to_local left empty (the whole model is never here)
  // and the bonds not yet numbered (number_owned_bonds, once any bond filters have cut).
  Partition partition;
  long long global_nodes = 0;
};

/// The cells build_bond_list lays over the whole body's node array (the same extremes, the
/// same node count), found from the regions' lattices.
CellLayout body_cell_layout(const std::vector<Region>& regions, double horizon);

/// Whether a model is built this way: regions on plain lattices only, all PMB or all laminate
/// (hat stringers, noodles, turned lattices and decks mixing PMB and laminate regions are still
/// built whole on every rank).
bool builds_local_part(const std::vector<Region>& regions);

/// Rank `rank`'s part of `ranks` of the body `regions` (all plain lattices) with bonds closer
/// than `horizon`. Collective over the ranks.
LocalLatticeModel build_local_lattice_model(const std::vector<Region>& regions, double horizon,
                                            int ranks, int rank);

}  // namespace pdimpact
