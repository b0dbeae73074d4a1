#pragma once
// The noodle (radius filler) of a hat stringer: the resin that fills the wedge between each web
// foot's rounded inner mould line and the skin, in the y-z section bounded by the flange's plane,
// the web's plane (corners taken sharp) and the corner's arc. Its section is small (0.0037 in^2
// for the paper's hat: R^2 (tan(theta/2) - theta/2) with R = 0.25 in and a web 61.9 degrees off
// the flange), under a fifth of a 0.141 in cell, so the lattice that samples it has its own
// spacing, and its points share the section's area so that the resin's volume is exact.
#include <array>
#include <vector>

#include "pdimpact/geometry/hat_profile.hpp"

namespace pdimpact {

struct NoodleSection {
  double area = 0;  // of one corner's wedge [m^2]
  // The sample points of both wedges (left, then its mirror image), y from the hat's centre
  // line and z from its base [m]; each stands for area / (points per wedge).
  std::vector<std::array<double, 2>> points;
  double height = 0;      // the wedge's extent above the base [m]
  double half_width = 0;  // the largest |y| of the wedges [m]
};

/// The wedges sampled by the cell centres of a square lattice of spacing `spacing` (cell-centred
/// on each wedge's bounding box) that fall inside; a wedge holding none is represented by one
/// point at its centroid. Throws std::invalid_argument, naming the dimension, when the hat has
/// no rounded web foot (Corner Radius 0 leaves no wedge).
NoodleSection sample_hat_noodle(const HatDimensions& hat, double spacing);

}  // namespace pdimpact
