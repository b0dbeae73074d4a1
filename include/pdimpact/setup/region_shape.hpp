#pragma once
// What the region shapes' readers (setup/region_shapes/) share: what a region may refer to,
// and the readers of a laminate's layers, of a PMB material and of a whole count of spacings.
// A region shape is a struct with its deck name, its parameters' schema and a reader that fills
// a Region (geometry/region.hpp) for the node generator.
#include <string>
#include <vector>

#include "pdimpact/geometry/region.hpp"
#include "pdimpact/input/schema.hpp"
#include "pdimpact/input/section.hpp"
#include "pdimpact/material/laminate_definition.hpp"

namespace pdimpact {

/// What a region may name: the PMB materials, the laminates, the regions given before it.
struct RegionContext {
  const std::vector<std::string>& material_names;
  const std::vector<LaminateDefinition>& laminates;
  const std::vector<Region>& earlier;
  double grid_spacing;
};

namespace region_input {

constexpr double kPi = 3.14159265358979323846;

/// More nodes along one axis than a model may hold (node indices are int).
constexpr double kMostNodesAlong = 2147483647.0;

/// Nodes along an extent: it must be a whole number of spacings h within 1 %, and fewer than
/// kMostNodesAlong.
int whole_count(const input::Section& s, const std::string& name, double extent, double h);
/// Center, Length and Width of a plate in the x-y plane (Plate, Laminate).
input::Schema& in_plane(input::Schema& s);
/// Laminate, Interface Material and Layers Per Sublaminate (Laminate, Hat Stringer).
input::Schema& laminate_parameters(input::Schema& s);

struct LaminateLayers {
  double thickness = 0;  // the whole stack [m]
  double thinnest = 0;   // the thinnest node layer [m]
};
/// A laminate region's laminate, interface material and node layers into r (its Material must
/// be empty: the laminate's lamina is the region's).
LaminateLayers read_laminate_layers(const input::Section& s, const RegionContext& c, Region& r);
/// A PMB region's Material (required) into r.
void read_pmb_material(const input::Section& s, const RegionContext& c, Region& r);

}  // namespace region_input
}  // namespace pdimpact
