#include "pdimpact/setup/bond_filter_input.hpp"

#include <cmath>

namespace pdimpact {

std::vector<BondFilter> read_bond_filters(const input::Section& list) {
  std::vector<BondFilter> filters;
  for (const auto& name : list.sublist_names()) {
    const input::Section f = list.sublist(name);
    BondFilter filter{name, f.vector3("Corner", units::kLength),
                      f.vector3("Edge A", units::kLength), f.vector3("Edge B", units::kLength)};
    const auto& a = filter.edge_a;
    const auto& b = filter.edge_b;
    const double aa = a[0] * a[0] + a[1] * a[1] + a[2] * a[2],
                 bb = b[0] * b[0] + b[1] * b[1] + b[2] * b[2],
                 ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    if (!(aa > 0)) f.fail("Edge A", "must not be zero");
    if (!(bb > 0)) f.fail("Edge B", "must not be zero");
    if (std::fabs(ab) > 1e-9 * std::sqrt(aa * bb)) {
      f.fail("Edge B", "must be perpendicular to Edge A (the filter is a rectangle)");
    }
    filters.push_back(filter);
  }
  return filters;
}

}  // namespace pdimpact
