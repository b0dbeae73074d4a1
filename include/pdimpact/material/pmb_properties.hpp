#pragma once
// Per-node PMB constants the kernels read. A bond between nodes i and j uses the mean of their
// stiffnesses and the smaller critical stretch: symmetric, so both stored copies of a bond agree.
#include <vector>

#include "pdimpact/core/types.hpp"
#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/geometry/nodes.hpp"
#include "pdimpact/geometry/region.hpp"
#include "pdimpact/material/pmb.hpp"

namespace pdimpact {

struct NodeProperties {
  ScalarField density;           // [kg/m^3]
  ScalarField stiffness;         // micromodulus including its calibration factor [N/m^6]
  ScalarField critical_stretch;  // +inf where bonds never break
};

/// Integral of |xi| over the horizon sphere: pi delta^4 (the continuum family sum).
double continuum_family_moment(double horizon);
/// Sum of |xi| V over the family of an interior node of a lattice with these spacings.
double lattice_family_moment(const std::array<double, 3>& spacing, double horizon);

/// PMB constants of every node from its material (nodes.material).
NodeProperties assign_properties(const Nodes& nodes, const BondList& bonds,
                                 const std::vector<PmbMaterial>& materials,
                                 const std::vector<Region>& regions, double horizon);
/// The same with node i's material `material_of[i]` (-1: none; zero stiffness and density).
/// The Node Family scaling uses each node's family in `bonds`.
NodeProperties assign_properties(const Nodes& nodes, const BondList& bonds,
                                 const std::vector<PmbMaterial>& materials,
                                 const std::vector<Region>& regions, double horizon,
                                 const std::vector<int>& material_of);

}  // namespace pdimpact
