#pragma once
// Reads the Bond Filters section: each filter's rectangle.
#include <vector>

#include "pdimpact/family/bond_filter.hpp"
#include "pdimpact/input/section.hpp"

namespace pdimpact {

/// Throws InputError for a zero edge or edges that are not perpendicular.
std::vector<BondFilter> read_bond_filters(const input::Section& list);

}  // namespace pdimpact
