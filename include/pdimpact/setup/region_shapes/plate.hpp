#pragma once
// Region shape: a plate of a PMB material in the x-y plane, the grid spacing in plane and its
// own number of node layers through the thickness.
#include <algorithm>
#include <cmath>
#include <string>

#include "pdimpact/setup/region_shape.hpp"

namespace pdimpact {

struct PlateRegion {
  static const char* name() { return "Plate"; }
  static input::SchemaPtr schema() {
    auto s = std::make_shared<input::Schema>(
        "A plate in the x-y plane: grid spacing in plane, `Layers` node layers through the "
        "thickness (z).");
    region_input::in_plane(*s)
        .quantity("Thickness", units::kLength, "Extent along z", "", input::positive(), true)
        .integer("Layers", "Node layers through the thickness; 0 takes thickness / grid spacing",
                 "0", input::non_negative());
    return s;
  }
  static void read(const input::Section& s, const RegionContext& c, Region& r) {
    region_input::read_pmb_material(s, c, r);
    const auto center = s.vector3("Center", units::kLength);
    const std::array<double, 3> extent = {s.quantity("Length", units::kLength),
                                          s.quantity("Width", units::kLength),
                                          s.quantity("Thickness", units::kLength)};
    for (int d = 0; d < 3; ++d) r.lower[d] = center[d] - 0.5 * extent[d];
    r.counts[0] = region_input::whole_count(s, "Length", extent[0], c.grid_spacing);
    r.counts[1] = region_input::whole_count(s, "Width", extent[1], c.grid_spacing);
    const int layers = s.integer("Layers");
    if (layers == 0 && !(extent[2] / c.grid_spacing < region_input::kMostNodesAlong)) {
      s.fail("Thickness", "is " + std::to_string(extent[2] / c.grid_spacing) +
                              " grid spacings; a model holds fewer than 2^31 nodes in all");
    }
    r.counts[2] = layers > 0
                      ? layers
                      : static_cast<int>(std::max(1LL, std::llround(extent[2] / c.grid_spacing)));
    for (int d = 0; d < 3; ++d) r.spacing[d] = extent[d] / r.counts[d];
  }
};

}  // namespace pdimpact
