#pragma once
// Bond filters (pre-cracks, as Peridigm's bond filters and CabanaPD's pre-notches): planar
// rectangles across which no bond is made. A bond is cut when its reference segment crosses
// the rectangle: its two ends lie on opposite sides of the rectangle's plane and the segment
// meets the plane inside it. Cut bonds are left out of the families before anything is
// calibrated, so the rectangle's two sides are free surfaces from the start (the surface
// corrections see them as such) and count as no damage.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "pdimpact/core/types.hpp"
#include "pdimpact/family/bond_list.hpp"

namespace pdimpact {

/// The rectangle {corner + s edge_a + t edge_b : s, t in [0, 1]}, edges perpendicular.
struct BondFilter {
  std::string name;
  std::array<double, 3> corner{}, edge_a{}, edge_b{};  // [m]
};

/// Whether the segment p-q crosses the filter. A point exactly on the plane counts as lying on
/// the side that edge_a x edge_b points away from; the test is symmetric in p and q.
bool crosses(const BondFilter& filter, const double p[3], const double q[3]);

/// `bonds` without every bond (both stored copies) that crosses a filter, in the same order.
/// `cut[f]`: the stored bonds filter f cut, each bond at both its ends where both are rows of
/// `bonds` (a bond crossing several filters is counted for the first).
BondList remove_filtered_bonds(const BondList& bonds, const VectorField& x,
                               const std::vector<BondFilter>& filters,
                               std::vector<std::int64_t>& cut);

}  // namespace pdimpact
