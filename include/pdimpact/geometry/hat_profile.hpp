#pragma once
// The cross-section of a hat stringer in the y-z plane: flange, web, crown, web, flange, with
// rounded corners, sampled along its inner mould line (the cavity side, which on the flanges
// rests on the skin). The stringer's node layers are offset from these samples along the
// profile normal; extruded along x they make the Hat Stringer region.
#include <vector>

namespace pdimpact {

struct HatDimensions {
  double width = 0;          // flange tip to flange tip [m]
  double height = 0;         // base (flange underside) to the crown's outer surface [m]
  double flange_width = 0;   // each flange, tip to the corner of the sharp-cornered profile [m]
  double crown_width = 0;    // crown of the sharp-cornered inner mould line [m]
  double corner_radius = 0;  // inner mould line radius of all four corners [m]
  double thickness = 0;      // laminate thickness [m]
};

/// A sample of the inner mould line: position (y from the centre line, z from the base),
/// unit tangent (direction of increasing arc length, from the left flange tip), signed
/// curvature (positive where the profile turns counter-clockwise in y-z) and arc length.
struct ProfilePoint {
  double y, z, ty, tz, curvature, s;
};

/// The inner mould line sampled every `spacing` of arc length, cell-centred and symmetric
/// about the centre line. Throws std::invalid_argument, naming the dimension, when the
/// dimensions do not make a hat (webs of no length, corners that do not fit).
std::vector<ProfilePoint> sample_hat_profile(const HatDimensions& hat, double spacing);

}  // namespace pdimpact
