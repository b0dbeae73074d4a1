#include "pdimpact/geometry/region.hpp"

#include <cmath>
#include <sstream>

#include "pdimpact/core/error.hpp"

namespace pdimpact {

input::SchemaPtr region_schema() {
  using namespace input;
  using units::kLength;
  auto box = std::make_shared<Schema>("A rectangular block filled with the grid spacing.");
  box->vector("Lower Corner", kLength, 3, "Minimum x, y, z of the block", "", true)
      .vector("Upper Corner", kLength, 3,
              "Maximum x, y, z; each extent must be a whole number of grid spacings", "", true);
  auto plate = std::make_shared<Schema>(
      "A plate in the x-y plane: grid spacing in plane, `Layers` node layers through the "
      "thickness (z).");
  plate->vector("Center", kLength, 3, "Centre of the plate", "0 0 0 m")
      .quantity("Length", kLength, "Extent along x; a whole number of grid spacings", "",
                positive(), true)
      .quantity("Width", kLength, "Extent along y; a whole number of grid spacings", "", positive(),
                true)
      .quantity("Thickness", kLength, "Extent along z", "", positive(), true)
      .integer("Layers", "Node layers through the thickness; 0 takes thickness / grid spacing", "0",
               non_negative());
  auto region = std::make_shared<Schema>("One block of nodes of one material.");
  region->text("Material", "Name of the material (a sublist of Materials)", "", true)
      .variant("Shape", "Lattice generator", {{"Box", box}, {"Plate", plate}}, "Box");
  return region;
}

namespace {
/// Nodes along an extent: it must be a whole number of spacings within 1 %.
int whole_count(const input::Section& s, const std::string& name, double extent, double h) {
  const double n = extent / h;
  const long long rounded = std::llround(n);
  if (rounded < 1 || std::fabs(n - rounded) > 0.01 * n) {
    std::ostringstream os;
    os << "extent " << units::format(extent, units::kLength) << " is " << n
       << " grid spacings; expected a whole number (grid spacing "
       << units::format(h, units::kLength) << ")";
    s.fail(name, os.str());
  }
  return static_cast<int>(rounded);
}
}  // namespace

Region read_region(const input::Section& s, const std::vector<std::string>& material_names,
                   double grid_spacing) {
  Region r;
  r.name = s.name();
  r.material = s.resolve("Material", material_names, "material");
  std::array<double, 3> extent{};
  std::array<double, 3> lower{};
  if (s.text("Shape") == "Box") {
    lower = s.vector3("Lower Corner", units::kLength);
    const auto upper = s.vector3("Upper Corner", units::kLength);
    for (int d = 0; d < 3; ++d) {
      extent[d] = upper[d] - lower[d];
      if (!(extent[d] > 0)) s.fail("Upper Corner", "must exceed Lower Corner in x, y and z");
    }
    for (int d = 0; d < 3; ++d)
      r.counts[d] = whole_count(s, "Upper Corner", extent[d], grid_spacing);
  } else {
    const auto center = s.vector3("Center", units::kLength);
    extent = {s.quantity("Length", units::kLength), s.quantity("Width", units::kLength),
              s.quantity("Thickness", units::kLength)};
    for (int d = 0; d < 3; ++d) lower[d] = center[d] - 0.5 * extent[d];
    r.counts[0] = whole_count(s, "Length", extent[0], grid_spacing);
    r.counts[1] = whole_count(s, "Width", extent[1], grid_spacing);
    const int layers = s.integer("Layers");
    r.counts[2] = layers > 0
                      ? layers
                      : static_cast<int>(std::max(1LL, std::llround(extent[2] / grid_spacing)));
  }
  r.lower = lower;
  for (int d = 0; d < 3; ++d) r.spacing[d] = extent[d] / r.counts[d];
  return r;
}

Nodes generate_nodes(const std::vector<Region>& regions, const std::string& file) {
  for (std::size_t a = 0; a < regions.size(); ++a) {
    for (std::size_t b = a + 1; b < regions.size(); ++b) {
      bool overlap = true;
      for (int d = 0; d < 3; ++d) {
        const double lo = std::max(regions[a].lower[d], regions[b].lower[d]);
        const double hi =
            std::min(regions[a].lower[d] + regions[a].counts[d] * regions[a].spacing[d],
                     regions[b].lower[d] + regions[b].counts[d] * regions[b].spacing[d]);
        overlap = overlap && hi > lo + 1e-12;
      }
      if (overlap) {
        throw InputError(file, "Regions/" + regions[b].name,
                         "overlaps region '" + regions[a].name + "'; regions must not overlap");
      }
    }
  }
  long long total = 0;
  for (const auto& r : regions) total += r.node_count();
  if (total > 0x7fffffffLL) throw InputError(file, "Regions", "more than 2^31 nodes");
  Nodes nodes;
  nodes.count = static_cast<int>(total);
  nodes.x = VectorField("pdimpact::x", nodes.count);
  nodes.volume = ScalarField("pdimpact::volume", nodes.count);
  nodes.material = IndexField("pdimpact::material", nodes.count);
  nodes.region = IndexField("pdimpact::region", nodes.count);
  auto x = Kokkos::create_mirror_view(nodes.x);
  auto volume = Kokkos::create_mirror_view(nodes.volume);
  auto material = Kokkos::create_mirror_view(nodes.material);
  auto region = Kokkos::create_mirror_view(nodes.region);
  int n = 0;
  for (std::size_t r = 0; r < regions.size(); ++r) {
    const Region& g = regions[r];
    const double cell_volume = g.spacing[0] * g.spacing[1] * g.spacing[2];
    // x fastest, z slowest: neighbours in memory are neighbours in space.
    for (int k = 0; k < g.counts[2]; ++k) {
      for (int j = 0; j < g.counts[1]; ++j) {
        for (int i = 0; i < g.counts[0]; ++i, ++n) {
          x(n, 0) = g.lower[0] + (i + 0.5) * g.spacing[0];
          x(n, 1) = g.lower[1] + (j + 0.5) * g.spacing[1];
          x(n, 2) = g.lower[2] + (k + 0.5) * g.spacing[2];
          volume(n) = cell_volume;
          material(n) = g.material;
          region(n) = static_cast<int>(r);
        }
      }
    }
  }
  Kokkos::deep_copy(nodes.x, x);
  Kokkos::deep_copy(nodes.volume, volume);
  Kokkos::deep_copy(nodes.material, material);
  Kokkos::deep_copy(nodes.region, region);
  return nodes;
}

}  // namespace pdimpact
