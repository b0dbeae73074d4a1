#pragma once
// Deck schema and reader of a boundary condition (Boundary Conditions section).
#include <string>
#include <utility>
#include <vector>

#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"
#include "pdimpact/solver/boundary_conditions.hpp"

namespace pdimpact {

input::SchemaPtr boundary_condition_schema();
BoundaryCondition read_boundary_condition(const input::Section& s,
                                          const std::vector<NodeSet>& node_sets);

}  // namespace pdimpact
