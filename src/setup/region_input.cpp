#include "pdimpact/setup/region_input.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pdimpact {

input::SchemaPtr region_schema() {
  using namespace input;
  using units::kLength;
  auto box = std::make_shared<Schema>("A rectangular block filled with the grid spacing.");
  box->vector("Lower Corner", kLength, 3, "Minimum x, y, z of the block", "", true)
      .vector("Upper Corner", kLength, 3,
              "Maximum x, y, z; each extent must be a whole number of grid spacings", "", true);
  auto plate = std::make_shared<Schema>(
      "A plate in the x-y plane: grid spacing in plane, `Layers` node layers through the "
      "thickness (z).");
  // Plates and laminates share their in-plane placement.
  auto in_plane = [&](Schema& s) -> Schema& {
    return s.vector("Center", kLength, 3, "Centre of the plate", "0 0 0 m")
        .quantity("Length", kLength, "Extent along x; a whole number of grid spacings", "",
                  positive(), true)
        .quantity("Width", kLength, "Extent along y; a whole number of grid spacings", "",
                  positive(), true);
  };
  in_plane(*plate)
      .quantity("Thickness", kLength, "Extent along z", "", positive(), true)
      .integer("Layers", "Node layers through the thickness; 0 takes thickness / grid spacing", "0",
               non_negative());
  auto laminate = std::make_shared<Schema>(
      "A laminate plate in the x-y plane: grid spacing in plane, and through the thickness "
      "(z, top down) the laminate's sublaminates with `Layers Per Sublaminate` node layers each; "
      "each node carries its layer's fibre angle.");
  const std::string interface_doc =
      "PMB material (a sublist of Materials) whose constants this region's nodes take in bonds "
      "to nodes of PMB regions (Box, Plate, Hat Noodle): each such bond is a PMB bond with the "
      "mean of the PMB node's and this material's micromodulus and the smaller critical stretch. "
      "Empty: the deck's only PMB material (a deck with several must name one)";
  in_plane(*laminate)
      .text("Laminate", "Name of the laminate (a sublist of Laminates)", "", true)
      .text("Interface Material", interface_doc, "")
      .integer("Layers Per Sublaminate", "Node layers through each sublaminate (at most 100)", "1",
               between(1, 100))
      .real("Lattice Angle",
            "Turns the in-plane lattice about z by this many degrees, so that fibres at any angle "
            "(layup angle minus this one a multiple of 45) lie along lattice bonds; the plate "
            "keeps its rectangle, filled with the lattice points inside it (Length and Width then "
            "need not be whole numbers of grid spacings)",
            "0", Range{-90.0, 90.0, true, true});
  auto hat = std::make_shared<Schema>(
      "A hat stringer along x: the laminate follows the hat's profile in y-z (flange, web, "
      "crown, web, flange, rounded corners), node layers offset along the profile normal from "
      "its inner mould line (the cavity side, on the flanges the underside), sampled every grid "
      "spacing of arc length. Fibre angles are in the local ply frame: 0 along x, 90 along the "
      "profile. Layers are listed from the outer surface in; the innermost layer's flange nodes "
      "bond to the top layer of a laminate region right below them (the skin-stringer "
      "bondline, with the laminate's G_Ic and G_IIc).");
  hat->vector("Center", kLength, 3,
              "x and y of the stringer's centre line, z of its base (the flanges' underside)",
              "0 0 0 m")
      .quantity("Length", kLength, "Extent along x; a whole number of grid spacings", "",
                positive(), true)
      .text("Laminate", "Name of the laminate (a sublist of Laminates)", "", true)
      .text("Interface Material", interface_doc, "")
      .integer("Layers Per Sublaminate", "Node layers through each sublaminate (at most 100)", "1",
               between(1, 100))
      .quantity("Width", kLength, "Flange tip to flange tip", "5.4 in", positive())
      .quantity("Height", kLength, "Base to the crown's outer surface", "1.4 in", positive())
      .quantity("Flange Width", kLength,
                "Each flange, from its tip to the web's foot (corners taken sharp)", "1.4 in",
                positive())
      .quantity("Crown Width", kLength, "Inner mould line of the crown (corners taken sharp)",
                "1.2 in", positive())
      .quantity("Corner Radius", kLength, "Inner mould line radius of the four corners", "0.25 in",
                non_negative());
  auto noodle = std::make_shared<Schema>(
      "The noodle (radius filler) of a Hat Stringer region given before it: at each web foot "
      "the wedge between the rounded inner mould line and the skin's plane (bounded by the "
      "flange's and the web's planes, corners taken sharp), along the stringer's length with "
      "its spacing. A PMB region (Material: the resin); its bonds to the laminates are PMB "
      "bonds by the laminates' Interface Material rule.");
  noodle->text("Stringer", "Name of the Hat Stringer region whose web feet it fills", "", true)
      .quantity("Section Spacing", kLength,
                "Spacing of the square lattice that samples each wedge's section; its points "
                "share the section's area, and a wedge holding no lattice point is one node at "
                "its centroid. Empty: the Grid Spacing (the paper hat's 0.0037 in^2 wedge is "
                "then one node column per web foot)",
                "", positive());
  auto region = std::make_shared<Schema>("One block of nodes of one material.");
  region
      ->text("Material",
             "Name of the material (a sublist of Materials); Box, Plate and Hat Noodle only", "")
      .variant("Shape", "Lattice generator",
               {{"Box", box},
                {"Plate", plate},
                {"Laminate", laminate},
                {"Hat Stringer", hat},
                {"Hat Noodle", noodle}},
               "Box");
  return region;
}

namespace {
/// Nodes along an extent: it must be a whole number of spacings within 1 %.
int whole_count(const input::Section& s, const std::string& name, double extent, double h) {
  const double n = extent / h;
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

constexpr double kPi = 3.14159265358979323846;

/// The points of a square lattice of spacing h turned by `angle` about the plate's centre
/// (cell-centred, so symmetric about it) that lie inside the length x width rectangle, in
/// lattice order (along the turned x axis fastest).
std::vector<std::array<double, 2>> rotated_lattice(const std::array<double, 3>& center,
                                                   double length, double width, double angle,
                                                   double h) {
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

/// The Hat Stringer part of read_region: r holds the laminate's layers.
Region read_hat(const input::Section& s, Region& r, double thickness, double thinnest,
                double grid_spacing) {
  HatDimensions hat;
  hat.width = s.quantity("Width", units::kLength);
  hat.height = s.quantity("Height", units::kLength);
  hat.flange_width = s.quantity("Flange Width", units::kLength);
  hat.crown_width = s.quantity("Crown Width", units::kLength);
  hat.corner_radius = s.quantity("Corner Radius", units::kLength);
  hat.thickness = thickness;
  r.hat_dimensions = hat;
  try {
    r.profile = sample_hat_profile(hat, grid_spacing);
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    const auto colon = message.find(':');
    s.fail(message.substr(0, colon), message.substr(colon + 2));
  }
  // The innermost layer must not fold onto itself at the crown's corners (which turn the
  // other way): its offset must stay inside the corners' radius.
  if (hat.corner_radius > 0 && !(thickness < hat.corner_radius)) {
    s.fail("Corner Radius",
           "must exceed the laminate's thickness " + units::format(thickness, units::kLength));
  }
  const auto center = s.vector3("Center", units::kLength);
  const double length = s.quantity("Length", units::kLength);
  r.counts = {whole_count(s, "Length", length, grid_spacing), 0,
              static_cast<int>(r.layer_thickness.size())};
  r.spacing = {length / r.counts[0], grid_spacing, thinnest};
  r.lower = {center[0] - 0.5 * length, center[1] - 0.5 * hat.width, center[2]};
  r.plate_size = {length, hat.width};
  r.hat_height = hat.height;
  return r;
}

/// The Hat Noodle part of read_region (r holds its material).
Region read_noodle(const input::Section& s, Region& r, const std::vector<Region>& earlier,
                   double grid_spacing) {
  std::vector<std::string> names;
  for (const auto& g : earlier) names.push_back(g.hat() ? g.name : std::string());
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
  const Region& hat = earlier[r.stringer];
  const double h =
      s.has("Section Spacing") ? s.quantity("Section Spacing", units::kLength) : grid_spacing;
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
  return r;
}

}  // namespace

Region read_region(const input::Section& s, const std::vector<std::string>& material_names,
                   const std::vector<LaminateDefinition>& laminates,
                   const std::vector<Region>& earlier, double grid_spacing) {
  Region r;
  r.name = s.name();
  const std::string shape = s.text("Shape");
  if (shape == "Laminate" || shape == "Hat Stringer") {
    if (!s.text("Material").empty())
      s.fail("Material", "a Laminate region takes its laminate's material");
    std::vector<std::string> names;
    for (const auto& l : laminates) names.push_back(l.name);
    r.laminate = s.resolve("Laminate", names, "laminate");
    const LaminateDefinition& l = laminates[r.laminate];
    r.material = l.material;
    r.layer_mix = l.mix;
    if (!s.text("Interface Material").empty()) {
      r.interface_material = s.resolve("Interface Material", material_names, "material");
    }
    const int per = s.integer("Layers Per Sublaminate");
    double thickness = 0;
    for (const auto& sub : l.sublaminates) {
      for (int k = 0; k < per; ++k) {
        r.layer_thickness.push_back(sub.thickness / per);
        r.layer_angle.push_back(sub.angle);
      }
      thickness += sub.thickness;
    }
    const double thinnest = *std::min_element(r.layer_thickness.begin(), r.layer_thickness.end());
    if (shape == "Hat Stringer") return read_hat(s, r, thickness, thinnest, grid_spacing);
    const auto center = s.vector3("Center", units::kLength);
    const double length = s.quantity("Length", units::kLength),
                 width = s.quantity("Width", units::kLength);
    r.lower = {center[0] - 0.5 * length, center[1] - 0.5 * width, center[2] - 0.5 * thickness};
    r.lattice_angle = s.real("Lattice Angle") * kPi / 180;
    if (r.lattice_angle != 0) {
      r.rotated_points = rotated_lattice(center, length, width, r.lattice_angle, grid_spacing);
      if (r.rotated_points.empty()) s.fail("Length", "the plate holds no lattice point");
      r.plate_size = {length, width};
      r.counts = {0, 0, static_cast<int>(r.layer_thickness.size())};
      r.spacing = {grid_spacing, grid_spacing, thinnest};
      return r;
    }
    r.counts = {whole_count(s, "Length", length, grid_spacing),
                whole_count(s, "Width", width, grid_spacing),
                static_cast<int>(r.layer_thickness.size())};
    r.spacing = {length / r.counts[0], width / r.counts[1], thinnest};
    return r;
  }
  if (s.text("Material").empty())
    s.fail("Material", "missing required parameter (string): the region's material");
  r.material = s.resolve("Material", material_names, "material");
  if (shape == "Hat Noodle") return read_noodle(s, r, earlier, grid_spacing);
  std::array<double, 3> extent{};
  std::array<double, 3> lower{};
  if (shape == "Box") {
    lower = s.vector3("Lower Corner", units::kLength);
    const auto upper = s.vector3("Upper Corner", units::kLength);
    for (int d = 0; d < 3; ++d) {
      extent[d] = upper[d] - lower[d];
      if (!(extent[d] > 0)) s.fail("Upper Corner", "must exceed Lower Corner in x, y and z");
    }
    for (int d = 0; d < 3; ++d)
      r.counts[d] = whole_count(s, "Upper Corner", extent[d], grid_spacing);
  } else {
    const auto center = s.vector3("Center", units::kLength);
    extent = {s.quantity("Length", units::kLength), s.quantity("Width", units::kLength),
              s.quantity("Thickness", units::kLength)};
    for (int d = 0; d < 3; ++d) lower[d] = center[d] - 0.5 * extent[d];
    r.counts[0] = whole_count(s, "Length", extent[0], grid_spacing);
    r.counts[1] = whole_count(s, "Width", extent[1], grid_spacing);
    const int layers = s.integer("Layers");
    r.counts[2] = layers > 0
                      ? layers
                      : static_cast<int>(std::max(1LL, std::llround(extent[2] / grid_spacing)));
  }
  r.lower = lower;
  for (int d = 0; d < 3; ++d) r.spacing[d] = extent[d] / r.counts[d];
  return r;
}

}  // namespace pdimpact
