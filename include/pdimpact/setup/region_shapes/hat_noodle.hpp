#pragma once
// Region shape: the noodle (radius filler) of a hat stringer given before it, a PMB region
// (geometry/hat_noodle.hpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "pdimpact/setup/region_shape.hpp"

namespace pdimpact {

struct HatNoodleRegion {
  static const char* name() { return "Hat Noodle"; }
  static input::SchemaPtr schema() {
    auto s = std::make_shared<input::Schema>(
        "The noodle (radius filler) of a Hat Stringer region given before it: at each web foot "
        "the wedge between the rounded inner mould line and the skin's plane (bounded by the "
        "flange's and the web's planes, corners taken sharp), along the stringer's length with "
        "its spacing. A PMB region (Material: the resin); its bonds to the laminates are PMB "
        "bonds by the laminates' Interface Material rule.");
    s->text("Stringer", "Name of the Hat Stringer region whose web feet it fills", "", true)
        .quantity("Section Spacing", units::kLength,
                  "Spacing of the square lattice that samples each wedge's section; its points "
                  "share the section's area, and a wedge holding no lattice point is one node at "
                  "its centroid. Empty: the Grid Spacing (the paper hat's 0.0037 in^2 wedge is "
                  "then one node column per web foot)",
                  "", input::positive());
    return s;
  }
  static void read(const input::Section& s, const RegionContext& c, Region& r) {
    region_input::read_pmb_material(s, c, r);
    std::vector<std::string> names;
    for (const auto& g : c.earlier) names.push_back(g.hat() ? g.name : std::string());
    const std::string wanted = s.text("Stringer");
    const auto it = std::find(names.begin(), names.end(), wanted);
    if (wanted.empty() || it == names.end()) {
      std::string known;
      for (const auto& n : names) known += n.empty() ? "" : (known.empty() ? "" : ", ") + n;
      s.fail("Stringer", "'" + wanted + "' is not a Hat Stringer region given before this one" +
                             (known.empty() ? " (the deck has none before it)"
                                            : " (those given before: " + known + ")"));
    }
    r.stringer = static_cast<int>(it - names.begin());
    const Region& hat = c.earlier[r.stringer];
    const double h =
        s.has("Section Spacing") ? s.quantity("Section Spacing", units::kLength) : c.grid_spacing;
    try {
      r.noodle = sample_hat_noodle(hat.hat_dimensions, h);
    } catch (const std::invalid_argument& e) {
      s.fail("Stringer", "region '" + hat.name + "': " + e.what());
    }
    const double centre = hat.lower[1] + 0.5 * hat.plate_size[1];
    r.counts = {hat.counts[0], 0, 1};
    const double per_wedge = static_cast<double>(r.noodle.points.size() / 2);
    // A node's size across: the lattice's, or the section's for a wedge of one node.
    const double across = per_wedge > 1 ? h : std::sqrt(r.noodle.area);
    r.spacing = {hat.spacing[0], across, across};
    r.lower = {hat.lower[0], centre - r.noodle.half_width, hat.lower[2]};
    r.plate_size = {hat.plate_size[0], 2 * r.noodle.half_width};
  }
};

}  // namespace pdimpact
