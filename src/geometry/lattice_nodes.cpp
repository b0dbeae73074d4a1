#include "pdimpact/geometry/lattice_nodes.hpp"

#include <stdexcept>

#include "pdimpact/geometry/node_writer.hpp"

namespace pdimpact {

bool is_plain_lattice(const Region& region) {
  return !region.hat() && !region.is_noodle() && !region.rotated();
}

std::array<std::vector<double>, 3> lattice_axes(const Region& g) {
  std::array<std::vector<double>, 3> axes;
  for (int d = 0; d < 2; ++d) {
    for (int i = 0; i < g.counts[d]; ++i) axes[d].push_back(g.lower[d] + (i + 0.5) * g.spacing[d]);
  }
  // Layer centres as generate_nodes finds them: a laminate's from its top down, by subtraction.
  const bool laminate = g.laminate >= 0;
  double z_above = g.lower[2];
  for (int k = 0; k < g.counts[2]; ++k) z_above += laminate ? g.layer_thickness[k] : g.spacing[2];
  for (int k = 0; k < g.counts[2]; ++k) {
    const double thickness = laminate ? g.layer_thickness[k] : g.spacing[2];
    axes[2].push_back(laminate ? z_above - 0.5 * thickness : g.lower[2] + (k + 0.5) * g.spacing[2]);
    z_above -= thickness;
  }
  return axes;
}

Nodes generate_nodes_in_box(const std::vector<Region>& regions, const std::array<double, 3>& lo,
                            const std::array<double, 3>& hi) {
  // Per region: its lattice axes and the indices along each within [lo, hi].
  std::vector<std::array<std::vector<double>, 3>> axes;
  std::vector<std::array<std::vector<int>, 3>> inside(regions.size());
  long long total = 0;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    if (!is_plain_lattice(regions[r])) {
      throw std::logic_error("generate_nodes_in_box: region '" + regions[r].name +
                             "' is not a lattice");
    }
    axes.push_back(lattice_axes(regions[r]));
    long long count = 1;
    for (int d = 0; d < 3; ++d) {
      const auto& a = axes[r][d];
      for (int i = 0; i < static_cast<int>(a.size()); ++i) {
        if (a[i] >= lo[d] && a[i] <= hi[d]) inside[r][d].push_back(i);
      }
      count *= static_cast<long long>(inside[r][d].size());
    }
    total += count;
  }
  NodeWriter nodes(static_cast<int>(total));
  int n = 0;
  long long first_id = 0;  // the region's first global id
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const Region& g = regions[r];
    const auto& a = axes[r];
    const bool laminate = g.laminate >= 0;
    for (int k : inside[r][2]) {
      const double thickness = laminate ? g.layer_thickness[k] : g.spacing[2];
      const double cell_volume = g.spacing[0] * g.spacing[1] * thickness;
      for (int j : inside[r][1]) {
        for (int i : inside[r][0]) {
          const auto id =
              static_cast<int>(first_id + (1LL * k * g.counts[1] + j) * g.counts[0] + i);
          nodes.set(n++,
                    {a[0][i], a[1][j], a[2][k], cell_volume, g.material, static_cast<int>(r),
                     laminate ? k : -1, laminate ? g.layer_angle[k] : 0.0, a[0][i], a[1][j], id});
        }
      }
    }
    first_id += g.node_count();
  }
  return nodes.finish();
}

}  // namespace pdimpact
