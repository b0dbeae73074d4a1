#pragma once
// Region shape: a laminate plate in the x-y plane, its laminate's node layers through the
// thickness, on an axis-aligned lattice or one turned about z.
#include <cmath>
#include <vector>

#include "pdimpact/setup/region_shape.hpp"

namespace pdimpact {

struct LaminateRegion {
  static const char* name() { return "Laminate"; }
  static input::SchemaPtr schema() {
    auto s = std::make_shared<input::Schema>(
        "A laminate plate in the x-y plane: grid spacing in plane, and through the thickness "
        "(z, top down) the laminate's sublaminates with `Layers Per Sublaminate` node layers "
        "each; each node carries its layer's fibre angle.");
    region_input::laminate_parameters(region_input::in_plane(*s))
        .real("Lattice Angle",
              "Turns the in-plane lattice about z by this many degrees, so that fibres at any "
              "angle (layup angle minus this one a multiple of 45) lie along lattice bonds; the "
              "plate keeps its rectangle, filled with the lattice points inside it (Length and "
              "Width then need not be whole numbers of grid spacings)",
              "0", input::Range{-90.0, 90.0, true, true});
    return s;
  }
  static void read(const input::Section& s, const RegionContext& c, Region& r) {
    const region_input::LaminateLayers layers = region_input::read_laminate_layers(s, c, r);
    const double h = c.grid_spacing;
    const auto center = s.vector3("Center", units::kLength);
    const double length = s.quantity("Length", units::kLength),
                 width = s.quantity("Width", units::kLength);
    r.lower = {center[0] - 0.5 * length, center[1] - 0.5 * width,
               center[2] - 0.5 * layers.thickness};
    r.lattice_angle = s.real("Lattice Angle") * region_input::kPi / 180;
    if (r.lattice_angle != 0) {
      r.rotated_points = rotated_lattice(center, length, width, r.lattice_angle, h);
      if (r.rotated_points.empty()) s.fail("Length", "the plate holds no lattice point");
      r.plate_size = {length, width};
      r.counts = {0, 0, static_cast<int>(r.layer_thickness.size())};
      r.spacing = {h, h, layers.thinnest};
      return;
    }
    r.counts = {region_input::whole_count(s, "Length", length, h),
                region_input::whole_count(s, "Width", width, h),
                static_cast<int>(r.layer_thickness.size())};
    r.spacing = {length / r.counts[0], width / r.counts[1], layers.thinnest};
  }

  /// The points of a square lattice of spacing h turned by `angle` about the plate's centre
  /// (cell-centred, so symmetric about it) that lie inside the length x width rectangle, in
  /// lattice order (along the turned x axis fastest).
  static std::vector<std::array<double, 2>> rotated_lattice(const std::array<double, 3>& center,
                                                            double length, double width,
                                                            double angle, double h) {
    const double c = std::cos(angle), sn = std::sin(angle);
    const int reach = static_cast<int>(std::ceil(0.5 * std::hypot(length, width) / h)) + 1;
    std::vector<std::array<double, 2>> points;
    for (int j = -reach; j < reach; ++j) {
      for (int i = -reach; i < reach; ++i) {
        const double a = (i + 0.5) * h, b = (j + 0.5) * h;
        const double px = c * a - sn * b, py = sn * a + c * b;
        if (std::fabs(px) < 0.5 * length && std::fabs(py) < 0.5 * width) {
          points.push_back({center[0] + px, center[1] + py});
        }
      }
    }
    return points;
  }
};

}  // namespace pdimpact
