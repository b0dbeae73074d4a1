#pragma once
// Regions: lattice blocks of nodes, each of one material. A Box is filled with the grid spacing in
// every direction; a Plate uses the grid spacing in plane and a number of node layers through its
// thickness; a Laminate is a plate of laminate layers; a Hat Stringer is a laminate that follows
// a hat profile in y-z, extruded along x; a Hat Noodle fills a hat stringer's web feet.
#include <array>
#include <string>
#include <vector>

#include "pdimpact/geometry/hat_noodle.hpp"
#include "pdimpact/geometry/hat_profile.hpp"
#include "pdimpact/geometry/layer_mix.hpp"
#include "pdimpact/geometry/nodes.hpp"

namespace pdimpact {

struct Region {
  std::string name;
  int material = 0;   // PMB material, or the laminate's lamina when laminate >= 0
  int laminate = -1;  // a Laminate region: index of its laminate
  // Laminate regions: the PMB material whose constants their nodes take in bonds to PMB
  // regions (-1: none named; the deck's only PMB material then, see Simulation).
  int interface_material = -1;
  std::array<double, 3> lower{};    // [m]
  std::array<double, 3> spacing{};  // lattice spacing per axis [m]; z: the thinnest layer
  std::array<int, 3> counts{};      // nodes per axis
  // Laminate regions, per node layer from the top: thickness and fibre angle.
  std::vector<double> layer_thickness;
  std::vector<double> layer_angle;
  // Homogeneously smeared laminates: every layer's mix of fibre angles (its layer_angle is 0,
  // the frame's axis). Empty where each layer has the one fibre angle layer_angle.
  std::vector<laminate::AngleShare> layer_mix;
  // Laminate regions on a lattice turned by lattice_angle about z [rad] (so that fibres at any
  // angle can lie along a lattice direction): the in-plane node positions of every layer, the
  // lattice points inside the plate's rectangle. Empty for axis-aligned lattices, which fill
  // counts[0] x counts[1] x counts[2].
  double lattice_angle = 0;
  std::vector<std::array<double, 2>> rotated_points;
  std::array<double, 2> plate_size{};  // x, y extents of a rotated-lattice plate or a hat [m]
  // Hat Stringer regions: the inner mould line's samples (y from the region's centre line, z
  // from its base `lower[2]`), counts[0] nodes along x on each, and the hat's height.
  std::vector<ProfilePoint> profile;
  double hat_height = 0;
  HatDimensions hat_dimensions;
  // Hat Noodle regions: the hat stringer region they fill (an index into the deck's regions),
  // and the section's points, each node standing for noodle.area / (points per wedge) x the
  // hat's spacing along x. plate_size holds the x and y extents; noodle.height the z extent.
  int stringer = -1;
  NoodleSection noodle;

  bool rotated() const { return !rotated_points.empty(); }
  bool hat() const { return !profile.empty(); }
  bool is_noodle() const { return stringer >= 0; }
  long long nodes_per_layer() const {
    if (hat()) return 1LL * counts[0] * static_cast<long long>(profile.size());
    if (is_noodle()) return 1LL * counts[0] * static_cast<long long>(noodle.points.size());
    return rotated() ? static_cast<long long>(rotated_points.size()) : 1LL * counts[0] * counts[1];
  }
  long long node_count() const { return nodes_per_layer() * counts[2]; }
  /// The same in floating point, which cannot overflow (for size checks before generating).
  double node_count_real() const { return static_cast<double>(nodes_per_layer()) * counts[2]; }
  /// Size along axis d [m].
  double extent(int d) const {
    if (hat()) return d == 2 ? hat_height : plate_size[d];
    if (is_noodle()) return d == 2 ? noodle.height : plate_size[d];
    if (d == 2 && laminate >= 0) {
      double t = 0;
      for (double layer : layer_thickness) t += layer;
      return t;
    }
    return rotated() ? plate_size[d] : counts[d] * spacing[d];
  }
};

/// Throws InputError when two regions overlap (a noodle lies inside its stringer's bounding box
/// by design) or the model has 2^31 nodes or more.
void check_regions(const std::vector<Region>& regions, const std::string& file);

/// Fills the regions' lattices, in deck order (check_regions first).
Nodes generate_nodes(const std::vector<Region>& regions, const std::string& file);

}  // namespace pdimpact
