#pragma once
// Recursive coordinate bisection of the reference node positions: the box of a group of nodes is
// cut across its longest side so that each half gets node counts in proportion to its ranks,
// until each group has one rank. Cuts are at a (coordinate, node id) order statistic, a total
// order, so every rank computes the same partition from the same nodes.
#include <vector>

#include "pdimpact/core/types.hpp"

namespace pdimpact {

/// The owning rank (0 .. ranks - 1) of each node.
std::vector<int> bisect_nodes(const VectorField& x, int ranks);

}  // namespace pdimpact
