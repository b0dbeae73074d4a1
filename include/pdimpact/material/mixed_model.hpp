#pragma once
// Decks that mix PMB regions (Box, Plate, Hat Noodle) with laminate regions: the lamina model
// keeps the bonds between laminate nodes, and every bond with a PMB end is a PMB bond. A bond
// between a PMB node and a laminate node (an interface bond) takes, at its laminate end, the
// constants of that region's Interface Material, so by the PMB rule (pmb_properties.hpp) its
// micromodulus is the mean of the PMB node's and the interface material's and its critical
// stretch the smaller one: with the interface material the PMB region's own (the noodle's
// resin), an interface bond is a bond of that material.
#include <cstdint>
#include <vector>

#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/geometry/nodes.hpp"
#include "pdimpact/geometry/region.hpp"
#include "pdimpact/material/pmb.hpp"
#include "pdimpact/material/pmb_properties.hpp"

namespace pdimpact {

struct PmbPart {
  BondList bonds;            // every bond with a PMB end, in the full list's order
  NodeProperties constants;  // the PMB kernel's per-node constants (laminate nodes: interface)
  std::int64_t interface_bonds = 0;  // stored copies of bonds between PMB and laminate nodes
};

/// The PMB part of a mixed deck from the full (filtered) bond list. The Node Family scaling of
/// a laminate node's interface constants uses its whole family, as if it were all interface
/// material. Every laminate region must have its interface_material set.
PmbPart build_pmb_part(const Nodes& nodes, const BondList& full,
                       const std::vector<PmbMaterial>& materials,
                       const std::vector<Region>& regions, double horizon);

/// Gives the PMB nodes (layer < 0) of `properties` (built by lamina_properties) their
/// material's density and micromodulus.
void merge_pmb_properties(NodeProperties& properties, const PmbPart& pmb, const Nodes& nodes);

}  // namespace pdimpact
