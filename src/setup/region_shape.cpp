#include "pdimpact/setup/region_shape.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pdimpact::region_input {

int whole_count(const input::Section& s, const std::string& name, double extent, double h) {
  const double n = extent / h;
  if (!(n < kMostNodesAlong)) {
    std::ostringstream os;
    os << "extent " << units::format(extent, units::kLength) << " is " << n
       << " grid spacings; a model holds fewer than 2^31 nodes in all";
    s.fail(name, os.str());
  }
  const long long rounded = std::llround(n);
  if (rounded < 1 || std::fabs(n - rounded) > 0.01 * n) {
    std::ostringstream os;
    os << "extent " << units::format(extent, units::kLength) << " is " << n
       << " grid spacings; expected a whole number (grid spacing "
       << units::format(h, units::kLength) << ")";
    s.fail(name, os.str());
  }
  return static_cast<int>(rounded);
}

input::Schema& in_plane(input::Schema& s) {
  using units::kLength;
  return s.vector("Center", kLength, 3, "Centre of the plate", "0 0 0 m")
      .quantity("Length", kLength, "Extent along x; a whole number of grid spacings", "",
                input::positive(), true)
      .quantity("Width", kLength, "Extent along y; a whole number of grid spacings", "",
                input::positive(), true);
}

input::Schema& laminate_parameters(input::Schema& s) {
  const std::string interface_doc =
      "PMB material (a sublist of Materials) whose constants this region's nodes take in bonds "
      "to nodes of PMB regions (Box, Plate, Hat Noodle): each such bond is a PMB bond with the "
      "mean of the PMB node's and this material's micromodulus and the smaller critical stretch. "
      "Empty: the deck's only PMB material (a deck with several must name one)";
  return s.text("Laminate", "Name of the laminate (a sublist of Laminates)", "", true)
      .text("Interface Material", interface_doc, "")
      .integer("Layers Per Sublaminate", "Node layers through each sublaminate (at most 100)", "1",
               input::between(1, 100));
}

LaminateLayers read_laminate_layers(const input::Section& s, const RegionContext& c, Region& r) {
  if (!s.text("Material").empty())
    s.fail("Material", "a Laminate region takes its laminate's material");
  std::vector<std::string> names;
  for (const auto& l : c.laminates) names.push_back(l.name);
  r.laminate = s.resolve("Laminate", names, "laminate");
  const LaminateDefinition& l = c.laminates[r.laminate];
  r.material = l.material;
  r.layer_mix = l.mix;
  if (!s.text("Interface Material").empty()) {
    r.interface_material = s.resolve("Interface Material", c.material_names, "material");
  }
  const int per = s.integer("Layers Per Sublaminate");
  LaminateLayers layers;
  for (const auto& sub : l.sublaminates) {
    for (int k = 0; k < per; ++k) {
      r.layer_thickness.push_back(sub.thickness / per);
      r.layer_angle.push_back(sub.angle);
    }
    layers.thickness += sub.thickness;
  }
  layers.thinnest = *std::min_element(r.layer_thickness.begin(), r.layer_thickness.end());
  return layers;
}

void read_pmb_material(const input::Section& s, const RegionContext& c, Region& r) {
  if (s.text("Material").empty())
    s.fail("Material", "missing required parameter (string): the region's material");
  r.material = s.resolve("Material", c.material_names, "material");
}

}  // namespace pdimpact::region_input
