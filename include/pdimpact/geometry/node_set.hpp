#pragma once
// Node sets: the nodes whose reference position lies in a shape (box, cylinder, picture frame, or
// all nodes). Boundary conditions act on them.
#include <array>
#include <string>
#include <vector>

#include "pdimpact/core/types.hpp"
#include "pdimpact/geometry/nodes.hpp"

namespace pdimpact {

struct Shape {
  enum class Type { All, Box, Cylinder, Frame } type = Type::All;
  std::array<double, 3> lower{}, upper{};                // Box, Frame (outer box)
  std::array<double, 2> window_lower{}, window_upper{};  // Frame: open window in x-y
  std::array<double, 3> center{};                        // Cylinder
  int axis = 2;                                          // Cylinder axis: 0 x, 1 y, 2 z
  double radius = 0, length = 0;                         // Cylinder

  /// True when p lies in the shape; boundaries are inclusive to a relative tolerance.
  bool contains(const std::array<double, 3>& p, double tolerance) const;
};

struct NodeSet {
  std::string name;
  IndexField nodes;  // sorted node indices
  int size() const { return static_cast<int>(nodes.extent(0)); }
};

/// Selects the owned nodes in `shape`; `tolerance` [m] widens boundaries against round-off.
NodeSet select_nodes(const std::string& name, const Shape& shape, const Nodes& nodes,
                     double tolerance);

}  // namespace pdimpact
