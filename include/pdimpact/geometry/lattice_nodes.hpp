#pragma once
// The nodes of axis-aligned lattice regions (Box, Plate, axis-aligned Laminate) inside a box,
// with the global ids generate_nodes gives them, made without generating the rest: what a rank
// builds of its part of the body (parallel/local_lattice_model.hpp).
#include <array>
#include <vector>

#include "pdimpact/geometry/region.hpp"

namespace pdimpact {

/// Whether generate_nodes_in_box can make the region's nodes (not a hat, noodle or turned
/// lattice).
bool is_plain_lattice(const Region& region);

/// A plain lattice region's node coordinates along each axis, in generation order (z: its node
/// layers, from the top down for a laminate), computed exactly as generate_nodes does.
std::array<std::vector<double>, 3> lattice_axes(const Region& region);

/// The nodes of `regions` (all plain lattices) whose positions lie in the closed box [lo, hi],
/// in ascending global id, with generate_nodes' positions, attributes and global ids.
Nodes generate_nodes_in_box(const std::vector<Region>& regions, const std::array<double, 3>& lo,
                            const std::array<double, 3>& hi);

}  // namespace pdimpact
