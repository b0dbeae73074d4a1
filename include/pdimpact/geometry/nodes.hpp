#pragma once
// The discretised body: one node per lattice cell, with the cell's volume and the ids of the
// region and material it belongs to.
#include <string>
#include <vector>

#include "pdimpact/core/types.hpp"

namespace pdimpact {

struct Nodes {
  int count = 0;
  VectorField x;        // reference position [m]
  ScalarField volume;   // [m^3]
  IndexField material;  // index into the material table
  IndexField region;    // index into the region table
};

}  // namespace pdimpact
