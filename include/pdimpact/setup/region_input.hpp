#pragma once
// Deck schema and reader of a region (Regions section): its shape, material or laminate, and
// lattice.
#include <string>
#include <utility>
#include <vector>

#include "pdimpact/geometry/region.hpp"
#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"
#include "pdimpact/material/laminate_definition.hpp"

namespace pdimpact {

input::SchemaPtr region_schema();

/// Reads one region; `material_names` resolves a PMB material, `laminates` a Laminate region's
/// stack, `earlier` (the regions read before it) a Hat Noodle's stringer, `grid_spacing` sets the
/// lattice.
Region read_region(const input::Section& s, const std::vector<std::string>& material_names,
                   const std::vector<LaminateDefinition>& laminates,
                   const std::vector<Region>& earlier, double grid_spacing);

}  // namespace pdimpact
