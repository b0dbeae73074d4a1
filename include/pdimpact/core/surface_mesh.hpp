#pragma once
// A triangulated surface (a rigid body's, for output).
#include <vector>

namespace pdimpact {

struct SurfaceMesh {
  std::vector<double> points;  // x y z per vertex [m]
  std::vector<int> triangles;  // 3 vertex indices per facet, counter-clockwise seen from outside
};

}  // namespace pdimpact
