#pragma once
// Regions: lattice blocks of nodes, each of one material. A Box is filled with the grid spacing in
// every direction; a Plate uses the grid spacing in plane and a number of node layers through its
// thickness.
#include <array>
#include <string>
#include <vector>

#include "pdimpact/geometry/nodes.hpp"
#include "pdimpact/input/deck.hpp"
#include "pdimpact/input/schema.hpp"

namespace pdimpact {

struct Region {
  std::string name;
  int material = 0;
  std::array<double, 3> lower{};    // [m]
  std::array<double, 3> spacing{};  // lattice spacing per axis [m]
  std::array<int, 3> counts{};      // nodes per axis

  long long node_count() const { return 1LL * counts[0] * counts[1] * counts[2]; }
};

input::SchemaPtr region_schema();

/// Reads one region; `material_names` resolves its material, `grid_spacing` sets the lattice.
Region read_region(const input::Section& s, const std::vector<std::string>& material_names,
                   double grid_spacing);

/// Fills the regions' lattices, in deck order. Throws InputError when two regions overlap.
Nodes generate_nodes(const std::vector<Region>& regions, const std::string& file);

}  // namespace pdimpact
