#include "pdimpact/setup/model_description.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/setup/laminate_input.hpp"
#include "pdimpact/setup/material_input.hpp"
#include "pdimpact/setup/region_input.hpp"

namespace pdimpact {
namespace {

/// A warning for each axis along which a region's lattice spacing is not the Grid Spacing.
void note_adjusted_spacing(const input::Section& section, const Region& region, double grid_spacing,
                           std::vector<std::string>& warnings) {
  // An extent within 1 % of a whole number of spacings is accepted with the lattice spacing
  // that fills it; say so where that is not the Grid Spacing. Through the thickness a Plate with
  // Layers and a laminate have their own spacing by design.
  if (region.is_noodle()) return;  // its section's lattice is its own by design
  const bool own_thickness_spacing =
      region.laminate >= 0 || (section.text("Shape") == "Plate" && section.integer("Layers") > 0);
  for (int d = 0; d < (own_thickness_spacing ? 2 : 3); ++d) {
    const double h = region.spacing[d];
    if (std::fabs(h - grid_spacing) <= 1e-9 * grid_spacing) continue;
    std::ostringstream os;
    os << std::setprecision(4) << section.path() << ": its extent along "
       << "xyz"[d] << " is " << region.counts[d] << " spacings of "
       << units::format(h, units::kLength) << ", not of the Grid Spacing "
       << units::format(grid_spacing, units::kLength) << " (" << std::showpos
       << 100 * (h / grid_spacing - 1) << std::noshowpos << " %)";
    warnings.push_back(os.str());
  }
}

/// A warning for a horizon larger than the whole body.
void note_horizon_beyond_body(const std::vector<Region>& regions, double horizon,
                              const input::Section& discretization,
                              std::vector<std::string>& warnings) {
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Region& r : regions) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], r.lower[d]);
      hi[d] = std::max(hi[d], r.lower[d] + r.extent(d));
    }
  }
  const double largest = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (horizon > largest) {
    warnings.push_back(discretization.path_of("Horizon") + ": the horizon " +
                       units::format(horizon, units::kLength) +
                       " is larger than the whole body (its largest extent " +
                       units::format(largest, units::kLength) +
                       "): every node bonds to almost every other, and no part is bulk");
  }
}

/// A mixed deck: each laminate region without an Interface Material takes the deck's only PMB
/// material; with several, the region must name one.
void resolve_interface_materials(std::vector<Region>& all, const input::Section& regions,
                                 const std::vector<std::string>& pmb_names) {
  for (Region& r : all) {
    if (r.laminate < 0 || r.interface_material >= 0) continue;
    if (pmb_names.size() != 1) {
      std::string names;
      for (const auto& n : pmb_names) names += (names.empty() ? "'" : ", '") + n + "'";
      regions.sublist(r.name).fail(
          "Interface Material", "the deck bonds PMB regions to this laminate region and has " +
                                    std::to_string(pmb_names.size()) + " PMB materials (" + names +
                                    "): name the one whose constants the bonds between them take");
    }
    r.interface_material = 0;
  }
}

}  // namespace

ModelDescription describe_model(const input::Section& root) {
  ModelDescription m;
  m.title = root.text("Title");

  const input::Section disc = root.sublist("Discretization");
  m.grid_spacing = disc.quantity("Grid Spacing", units::kLength);
  m.horizon = disc.length_or_grid_multiple("Horizon", m.grid_spacing);

  DeckMaterials deck_materials = read_materials(root.sublist("Materials"));
  m.materials = std::move(deck_materials.pmb);
  m.laminae = std::move(deck_materials.laminae);
  const std::vector<std::string> pmb_names = std::move(deck_materials.pmb_names);
  const input::Section laminates = root.sublist("Laminates");
  for (const auto& name : laminates.sublist_names()) {
    m.laminates.push_back(read_laminate(laminates.sublist(name), m.laminae));
  }

  const input::Section regions = root.sublist("Regions");
  if (regions.sublist_names().empty()) regions.fail("", "the deck defines no region");
  for (const auto& name : regions.sublist_names()) {
    const input::Section r = regions.sublist(name);
    for (const auto& lamina : m.laminae) {
      if (r.text("Material") == lamina.name) {
        r.fail("Material", "'" + lamina.name +
                               "' is a Lamina material: use it through a laminate, in a region "
                               "with Shape = Laminate");
      }
    }
    m.regions.push_back(read_region(r, pmb_names, m.laminates, m.regions, m.grid_spacing));
    note_adjusted_spacing(r, m.regions.back(), m.grid_spacing, m.warnings);
    for (int d = 0; d < 3; ++d) {
      if (!(m.horizon > m.regions.back().spacing[d])) {
        std::ostringstream os;
        os << "horizon " << units::format(m.horizon, units::kLength)
           << " must be larger than the lattice spacing "
           << units::format(m.regions.back().spacing[d], units::kLength) << " of region '" << name
           << "' (axis "
           << "xyz"[d] << ")";
        disc.fail("Horizon", os.str());
      }
    }
  }
  note_horizon_beyond_body(m.regions, m.horizon, disc, m.warnings);
  for (const auto& r : m.regions) (r.laminate >= 0 ? m.any_laminate : m.any_pmb) = true;
  if (m.any_laminate && m.any_pmb) resolve_interface_materials(m.regions, regions, pmb_names);
  m.memory_estimate = estimate_memory(m.regions, m.horizon, comm::size());
  m.memory_limit = memory_limit_bytes(disc.integer("Memory Limit MiB"));
  if (m.memory_limit > 0 && m.memory_estimate.bytes > m.memory_limit) {
    std::ostringstream os;
    os << std::setprecision(3) << "the model would need about "
       << m.memory_estimate.bytes / (1 << 30) << " GiB per rank (" << m.memory_estimate.nodes
       << " nodes, " << m.memory_estimate.stored_bonds << " stored bonds at set-up), more than the "
       << m.memory_limit / (1 << 30)
       << " GiB it may use; coarsen the Grid Spacing, shrink the regions or the Horizon, or set "
          "Memory Limit MiB if more memory is really there";
    disc.fail("Memory Limit MiB", os.str());
  }
  return m;
}

}  // namespace pdimpact
