#include "pdimpact/material/mixed_model.hpp"

#include "pdimpact/core/device_array.hpp"

namespace pdimpact {

PmbPart build_pmb_part(const Nodes& nodes, const BondList& full,
                       const std::vector<PmbMaterial>& materials,
                       const std::vector<Region>& regions, double horizon) {
  const int n = nodes.count;
  const auto layer = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.layer);
  const auto region = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.region);
  const auto material = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.material);
  const auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), full.offsets);
  const auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), full.neighbors);
  const auto inv_length = Kokkos::create_mirror_view_and_copy(HostSpace(), full.inv_length);

  std::vector<int> material_of(n);
  for (int i = 0; i < n; ++i) {
    material_of[i] = layer(i) < 0 ? material(i) : regions[region(i)].interface_material;
  }
  PmbPart part;
  part.constants = assign_properties(nodes, full, materials, regions, horizon, material_of);

  std::vector<std::int64_t> kept_offsets(n + 1, 0);
  std::vector<int> kept_neighbors;
  std::vector<double> kept_inv_length;
  for (int i = 0; i < n; ++i) {
    for (auto b = offsets(i); b < offsets(i + 1); ++b) {
      const int j = neighbors(b);
      const bool pmb_i = layer(i) < 0, pmb_j = layer(j) < 0;
      if (!pmb_i && !pmb_j) continue;
      kept_neighbors.push_back(j);
      kept_inv_length.push_back(inv_length(b));
      if (pmb_i != pmb_j) ++part.interface_bonds;
    }
    kept_offsets[i + 1] = static_cast<std::int64_t>(kept_neighbors.size());
  }
  part.bonds.offsets = to_device(kept_offsets, full.offsets.label());
  part.bonds.neighbors = to_device(kept_neighbors, "pdimpact::pmb_neighbors");
  part.bonds.inv_length = to_device(kept_inv_length, "pdimpact::pmb_inv_length");
  part.bonds.broken = FlagField("pdimpact::pmb_broken", kept_neighbors.size());
  return part;
}

void merge_pmb_properties(NodeProperties& properties, const PmbPart& pmb, const Nodes& nodes) {
  const auto layer = nodes.layer;
  const auto density = properties.density, stiffness = properties.stiffness;
  const auto pmb_density = pmb.constants.density, pmb_stiffness = pmb.constants.stiffness;
  Kokkos::parallel_for(
      "pdimpact::merge_pmb_properties", NodeRange(0, nodes.count), KOKKOS_LAMBDA(int i) {
        if (layer(i) >= 0) return;
        density(i) = pmb_density(i);
        stiffness(i) = pmb_stiffness(i);
      });
}

}  // namespace pdimpact
