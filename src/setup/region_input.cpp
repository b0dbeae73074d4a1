#include "pdimpact/setup/region_input.hpp"

#include <stdexcept>

#include "pdimpact/setup/region_shapes.hpp"

namespace pdimpact {

input::SchemaPtr region_schema() {
  const auto shapes = RegionShapes::schemas();
  auto region = std::make_shared<input::Schema>("One block of nodes of one material.");
  region
      ->text("Material",
             "Name of the material (a sublist of Materials); Box, Plate and Hat Noodle only", "")
      .variant("Shape", "Lattice generator (setup/region_shapes.hpp)",
               {shapes.begin(), shapes.end()}, "Box");
  return region;
}

Region read_region(const input::Section& s, const std::vector<std::string>& material_names,
                   const std::vector<LaminateDefinition>& laminates,
                   const std::vector<Region>& earlier, double grid_spacing) {
  Region r;
  r.name = s.name();
  const RegionContext context{material_names, laminates, earlier, grid_spacing};
  if (!RegionShapes::read(s.text("Shape"), s, context, r)) {
    throw std::logic_error("read_region: Shape '" + s.text("Shape") + "' has no reader");
  }
  return r;
}

}  // namespace pdimpact
