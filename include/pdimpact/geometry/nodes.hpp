#pragma once
// The discretised body: one node per lattice cell, with the cell's volume and the ids of the
// region and material it belongs to.
#include <string>
#include <vector>

#include "pdimpact/core/types.hpp"

namespace pdimpact {

struct Nodes {
  int count = 0;        // local rows: the owned nodes, then ghost copies (parallel/partition.hpp)
  int owned = 0;        // nodes this rank integrates (all of them on one rank)
  VectorField x;        // reference position [m]
  ScalarField volume;   // [m^3]
  IndexField material;  // index into the material table (PMB or lamina, by the region's kind)
  IndexField region;    // index into the region table
  IndexField layer;     // node layer of a laminate region, counted from its top; -1 elsewhere
  ScalarField fiber_angle;  // laminate nodes: the fibre direction in the layer's plane [rad]
  // Laminate nodes: coordinates in the layer's own plane, the lamina model's reference axes
  // (x, y for plates; x and the arc length along the profile for hat stringers) [m].
  PlaneField ply;
  IndexField global_id;  // the node's index in the whole model (its row on one rank)
};

}  // namespace pdimpact
