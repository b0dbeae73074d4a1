#pragma once
// Region shape: an axis-aligned block of a PMB material filled with the grid spacing.
#include "pdimpact/setup/region_shape.hpp"

namespace pdimpact {

struct BoxRegion {
  static const char* name() { return "Box"; }
  static input::SchemaPtr schema() {
    auto s = std::make_shared<input::Schema>("A rectangular block filled with the grid spacing.");
    s->vector("Lower Corner", units::kLength, 3, "Minimum x, y, z of the block", "", true)
        .vector("Upper Corner", units::kLength, 3,
                "Maximum x, y, z; each extent must be a whole number of grid spacings", "", true);
    return s;
  }
  static void read(const input::Section& s, const RegionContext& c, Region& r) {
    region_input::read_pmb_material(s, c, r);
    r.lower = s.vector3("Lower Corner", units::kLength);
    const auto upper = s.vector3("Upper Corner", units::kLength);
    std::array<double, 3> extent{};
    for (int d = 0; d < 3; ++d) {
      extent[d] = upper[d] - r.lower[d];
      if (!(extent[d] > 0)) s.fail("Upper Corner", "must exceed Lower Corner in x, y and z");
    }
    for (int d = 0; d < 3; ++d) {
      r.counts[d] = region_input::whole_count(s, "Upper Corner", extent[d], c.grid_spacing);
    }
    for (int d = 0; d < 3; ++d) r.spacing[d] = extent[d] / r.counts[d];
  }
};

}  // namespace pdimpact
