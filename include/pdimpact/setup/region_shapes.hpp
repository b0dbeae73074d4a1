#pragma once
// The registry of region shapes. Each is one header in setup/region_shapes/ (its deck name,
// its parameters and its reader, which fills a Region for geometry/region.hpp's node
// generator); adding one is that file, its #include and its entry in RegionShapes.
#include <string>
#include <utility>
#include <vector>

#include "pdimpact/setup/region_shapes/box.hpp"
#include "pdimpact/setup/region_shapes/hat_noodle.hpp"
#include "pdimpact/setup/region_shapes/hat_stringer.hpp"
#include "pdimpact/setup/region_shapes/laminate.hpp"
#include "pdimpact/setup/region_shapes/plate.hpp"

namespace pdimpact {

template <class... Shapes>
struct RegionShapeList {
  /// Each shape's name with its schema (the Regions schema's Shape choices).
  static std::vector<std::pair<std::string, input::SchemaPtr>> schemas() {
    return {{Shapes::name(), Shapes::schema()}...};
  }
  /// Reads r with the shape named `shape`; false if none has that name.
  static bool read(const std::string& shape, const input::Section& s, const RegionContext& c,
                   Region& r) {
    return ((shape == Shapes::name() ? (Shapes::read(s, c, r), true) : false) || ...);
  }
};

using RegionShapes =
    RegionShapeList<BoxRegion, PlateRegion, LaminateRegion, HatStringerRegion, HatNoodleRegion>;

}  // namespace pdimpact
