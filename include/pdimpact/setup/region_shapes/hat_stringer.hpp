#pragma once
// Region shape: a hat stringer along x whose laminate follows the hat's profile in y-z
// (geometry/hat_profile.hpp).
#include <stdexcept>
#include <string>

#include "pdimpact/setup/region_shape.hpp"

namespace pdimpact {

struct HatStringerRegion {
  static const char* name() { return "Hat Stringer"; }
  static input::SchemaPtr schema() {
    using units::kLength;
    auto s = std::make_shared<input::Schema>(
        "A hat stringer along x: the laminate follows the hat's profile in y-z (flange, web, "
        "crown, web, flange, rounded corners), node layers offset along the profile normal from "
        "its inner mould line (the cavity side, on the flanges the underside), sampled every "
        "grid spacing of arc length. Fibre angles are in the local ply frame: 0 along x, 90 "
        "along the profile. Layers are listed from the outer surface in; the innermost layer's "
        "flange nodes bond to the top layer of a laminate region right below them (the "
        "skin-stringer bondline, with the laminate's G_Ic and G_IIc).");
    s->vector("Center", kLength, 3,
              "x and y of the stringer's centre line, z of its base (the flanges' underside)",
              "0 0 0 m")
        .quantity("Length", kLength, "Extent along x; a whole number of grid spacings", "",
                  input::positive(), true);
    region_input::laminate_parameters(*s)
        .quantity("Width", kLength, "Flange tip to flange tip", "5.4 in", input::positive())
        .quantity("Height", kLength, "Base to the crown's outer surface", "1.4 in",
                  input::positive())
        .quantity("Flange Width", kLength,
                  "Each flange, from its tip to the web's foot (corners taken sharp)", "1.4 in",
                  input::positive())
        .quantity("Crown Width", kLength, "Inner mould line of the crown (corners taken sharp)",
                  "1.2 in", input::positive())
        .quantity("Corner Radius", kLength, "Inner mould line radius of the four corners",
                  "0.25 in", input::non_negative());
    return s;
  }
  static void read(const input::Section& s, const RegionContext& c, Region& r) {
    const region_input::LaminateLayers layers = region_input::read_laminate_layers(s, c, r);
    HatDimensions hat;
    hat.width = s.quantity("Width", units::kLength);
    hat.height = s.quantity("Height", units::kLength);
    hat.flange_width = s.quantity("Flange Width", units::kLength);
    hat.crown_width = s.quantity("Crown Width", units::kLength);
    hat.corner_radius = s.quantity("Corner Radius", units::kLength);
    hat.thickness = layers.thickness;
    r.hat_dimensions = hat;
    try {
      r.profile = sample_hat_profile(hat, c.grid_spacing);
    } catch (const std::invalid_argument& e) {
      const std::string message = e.what();
      const auto colon = message.find(':');
      s.fail(message.substr(0, colon), message.substr(colon + 2));
    }
    // The innermost layer must not fold onto itself at the crown's corners (which turn the
    // other way): its offset must stay inside the corners' radius.
    if (hat.corner_radius > 0 && !(layers.thickness < hat.corner_radius)) {
      s.fail("Corner Radius", "must exceed the laminate's thickness " +
                                  units::format(layers.thickness, units::kLength));
    }
    const auto center = s.vector3("Center", units::kLength);
    const double length = s.quantity("Length", units::kLength);
    r.counts = {region_input::whole_count(s, "Length", length, c.grid_spacing), 0,
                static_cast<int>(r.layer_thickness.size())};
    r.spacing = {length / r.counts[0], c.grid_spacing, layers.thinnest};
    r.lower = {center[0] - 0.5 * length, center[1] - 0.5 * hat.width, center[2]};
    r.plate_size = {length, hat.width};
    r.hat_height = hat.height;
  }
};

}  // namespace pdimpact
