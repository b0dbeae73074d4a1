#pragma once
// The impactor's surface as a closed triangle mesh, for output (ParaView draws the projectile
// beside the target): the shape's profile (axial, radial) from the nose tip to the rear
// revolved about the flight direction. The vertices lie on the exact surface; the facets are
// inscribed in it, so the mesh encloses slightly less than the solid (1 - sin(2 pi / N) N /
// (2 pi) = 0.6 % at N = 32 segments).
#include <array>
#include <vector>

#include "pdimpact/contact/rigid_impactor.hpp"
#include "pdimpact/core/surface_mesh.hpp"

namespace pdimpact {

/// Vertices relative to the nose centre. `axis`: the unit flight direction; `segments` around the
/// axis (>= 3).
SurfaceMesh impactor_surface(const ImpactorShape& shape, const std::array<double, 3>& axis,
                             int segments = 32);

}  // namespace pdimpact
