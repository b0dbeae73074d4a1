#pragma once
// Cuts the whole model down to one rank's partition (parallel/partition.hpp): per-node arrays
// keep the partition's rows, bond arrays the owned nodes' bonds with partners renumbered to
// local rows, node sets their owned nodes.
#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/geometry/node_set.hpp"
#include "pdimpact/geometry/nodes.hpp"
#include "pdimpact/material/lamina_model.hpp"
#include "pdimpact/material/pmb_properties.hpp"
#include "pdimpact/parallel/partition.hpp"

namespace pdimpact {

Nodes local_nodes(const Nodes& nodes, const Partition& p);
/// The nodes at `rows` (global ids included), the first `owned` of them owned.
Nodes take_node_rows(const Nodes& nodes, const std::vector<int>& rows, int owned);
BondList local_bonds(const BondList& bonds, const Partition& p);
/// The same for a list whose owned rows (owned_bond_rows) are `rows` (a mixed deck's PMB part).
BondList local_bonds(const BondList& bonds, const Partition& p,
                     const std::vector<std::int64_t>& rows);
NodeProperties local_properties(const NodeProperties& properties, const Partition& p);
/// `global_id`: the local nodes' global ids (local_nodes(...).global_id).
LaminaModel local_lamina_model(const LaminaModel& model, const Partition& p,
                               const IndexField& global_id);
NodeSet local_node_set(const NodeSet& set, const Partition& p);

}  // namespace pdimpact
