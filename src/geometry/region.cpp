#include "pdimpact/geometry/region.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "pdimpact/core/error.hpp"
#include "pdimpact/geometry/node_writer.hpp"

namespace pdimpact {

void check_regions(const std::vector<Region>& regions, const std::string& file) {
  for (std::size_t a = 0; a < regions.size(); ++a) {
    for (std::size_t b = a + 1; b < regions.size(); ++b) {
      if (regions[b].stringer == static_cast<int>(a)) continue;  // a noodle in its hat's corners
      bool overlap = true;
      for (int d = 0; d < 3; ++d) {
        const double lo = std::max(regions[a].lower[d], regions[b].lower[d]);
        const double hi = std::min(regions[a].lower[d] + regions[a].extent(d),
                                   regions[b].lower[d] + regions[b].extent(d));
        overlap = overlap && hi > lo + 1e-12;
      }
      if (overlap) {
        throw InputError(file, "Regions/" + regions[b].name,
                         "overlaps region '" + regions[a].name + "'; regions must not overlap");
      }
    }
  }
  double total_real = 0;
  for (const auto& r : regions) total_real += r.node_count_real();
  if (!(total_real < 2147483648.0)) throw InputError(file, "Regions", "more than 2^31 nodes");
}

Nodes generate_nodes(const std::vector<Region>& regions, const std::string& file) {
  check_regions(regions, file);
  long long total = 0;
  for (const auto& r : regions) total += r.node_count();
  NodeWriter nodes(static_cast<int>(total));
  int n = 0;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const Region& g = regions[r];
    const bool laminate = g.laminate >= 0;
    // Node layers: uniform for Box and Plate; a laminate's layers from the top (largest z) down.
    // (A hat's layers stack from its base; its extent is the hat's height.)
    double z_above = g.lower[2];
    for (int k = 0; k < g.counts[2]; ++k) z_above += laminate ? g.layer_thickness[k] : g.spacing[2];
    // x fastest, z slowest: neighbours in memory are neighbours in space.
    for (int k = 0; k < g.counts[2]; ++k) {
      const double thickness = laminate ? g.layer_thickness[k] : g.spacing[2];
      const double z = laminate ? z_above - 0.5 * thickness : g.lower[2] + (k + 0.5) * g.spacing[2];
      z_above -= thickness;
      const double cell_volume = g.spacing[0] * g.spacing[1] * thickness;
      auto place_at = [&](double px, double py, double pz, double v, double p0, double p1) {
        nodes.set(n, {px, py, pz, v, g.material, static_cast<int>(r), laminate ? k : -1,
                      laminate ? g.layer_angle[k] : 0.0, p0, p1, n});
        ++n;
      };
      auto place = [&](double px, double py) { place_at(px, py, z, cell_volume, px, py); };
      if (g.is_noodle()) {
        const double centre = g.lower[1] + 0.5 * g.plate_size[1];
        const double share =
            g.noodle.area / static_cast<double>(g.noodle.points.size() / 2) * g.spacing[0];
        for (const auto& p : g.noodle.points) {
          for (int i = 0; i < g.counts[0]; ++i) {
            const double px = g.lower[0] + (i + 0.5) * g.spacing[0];
            place_at(px, centre + p[0], g.lower[2] + p[1], share, px, centre + p[0]);
          }
        }
        continue;
      }
      if (g.hat()) {
        // Layer k's offset from the inner mould line along the normal n = x cross t; a cell's
        // width along the profile scales by 1 - curvature x offset.
        const double offset = z_above - g.lower[2] + 0.5 * thickness;
        const double centre = g.lower[1] + 0.5 * g.plate_size[1];
        for (const auto& p : g.profile) {
          for (int i = 0; i < g.counts[0]; ++i) {
            const double px = g.lower[0] + (i + 0.5) * g.spacing[0];
            place_at(px, centre + p.y - offset * p.tz, g.lower[2] + p.z + offset * p.ty,
                     cell_volume * (1 - p.curvature * offset), px, p.s);
          }
        }
        continue;
      }
      if (g.rotated()) {
        for (const auto& p : g.rotated_points) place(p[0], p[1]);
        continue;
      }
      for (int j = 0; j < g.counts[1]; ++j) {
        for (int i = 0; i < g.counts[0]; ++i) {
          place(g.lower[0] + (i + 0.5) * g.spacing[0], g.lower[1] + (j + 0.5) * g.spacing[1]);
        }
      }
    }
  }
  return nodes.finish();
}

}  // namespace pdimpact
