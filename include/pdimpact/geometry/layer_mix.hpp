#pragma once
// The make-up of a homogeneously smeared laminate layer: each fibre angle's share of its
// thickness (material/laminate.hpp computes it from a layup; geometry/region.hpp stores it per
// layer).

namespace pdimpact::laminate {

/// A fibre angle's share of a laminate's thickness.
struct AngleShare {
  double angle = 0;     // [rad]
  double fraction = 0;  // of the total thickness
};

}  // namespace pdimpact::laminate
