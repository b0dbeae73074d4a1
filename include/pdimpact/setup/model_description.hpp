#pragma once
// Everything a deck decides before a node exists: the grid and horizon, the materials and
// laminates, the regions with their lattices, the warnings a user should see and the memory the
// model will need, with every check that needs no nodes (regions that name a Lamina material, a
// horizon not above a lattice spacing, an unnamed interface material where several could be
// meant, a model beyond the memory limit). Simulation builds the model from it.
#include <string>
#include <vector>

#include "pdimpact/geometry/region.hpp"
#include "pdimpact/input/section.hpp"
#include "pdimpact/material/lamina.hpp"
#include "pdimpact/material/laminate_definition.hpp"
#include "pdimpact/material/pmb.hpp"
#include "pdimpact/setup/memory_estimate.hpp"

namespace pdimpact {

struct ModelDescription {
  std::string title;
  double grid_spacing = 0, horizon = 0;  // [m]
  std::vector<PmbMaterial> materials;
  std::vector<LaminaMaterial> laminae;
  std::vector<LaminateDefinition> laminates;
  std::vector<Region> regions;
  bool any_laminate = false, any_pmb = false;  // regions of each model
  std::vector<std::string> warnings;           // adjusted spacings, a horizon beyond the body
  MemoryEstimate memory_estimate;
  double memory_limit = 0;  // [bytes]; 0: unknown
};

/// Reads the deck's root section (collective: the memory limit is shared among a host's
/// ranks). Throws InputError naming the parameter.
ModelDescription describe_model(const input::Section& root);

}  // namespace pdimpact
