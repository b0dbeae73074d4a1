#include "pdimpact/material/pmb_properties.hpp"

#include <cmath>
#include <limits>

namespace pdimpact {

double continuum_family_moment(double horizon) {
  return 3.14159265358979323846 * std::pow(horizon, 4);
}

double lattice_family_moment(const std::array<double, 3>& h, double horizon) {
  int reach[3];
  for (int d = 0; d < 3; ++d) reach[d] = static_cast<int>(std::floor(horizon / h[d]));
  const double cell = h[0] * h[1] * h[2];
  double sum = 0;
  for (int c = -reach[2]; c <= reach[2]; ++c) {
    for (int b = -reach[1]; b <= reach[1]; ++b) {
      for (int a = -reach[0]; a <= reach[0]; ++a) {
        const double x = a * h[0], y = b * h[1], z = c * h[2];
        const double r2 = x * x + y * y + z * z;
        if (r2 > 0 && r2 <= horizon * horizon) sum += std::sqrt(r2) * cell;
      }
    }
  }
  return sum;
}

NodeProperties assign_properties(const Nodes& nodes, const BondList& bonds,
                                 const std::vector<PmbMaterial>& materials,
                                 const std::vector<Region>& regions, double horizon) {
  const auto material = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.material);
  return assign_properties(nodes, bonds, materials, regions, horizon,
                           std::vector<int>(material.data(), material.data() + nodes.count));
}

NodeProperties assign_properties(const Nodes& nodes, const BondList& bonds,
                                 const std::vector<PmbMaterial>& materials,
                                 const std::vector<Region>& regions, double horizon,
                                 const std::vector<int>& material_of) {
  const int n = nodes.count;
  NodeProperties p;
  p.density = ScalarField("pdimpact::density", n);
  p.stiffness = ScalarField("pdimpact::stiffness", n);
  p.critical_stretch = ScalarField("pdimpact::critical_stretch", n);

  // The family moment sum_j |xi_j| V_j of each node's actual family.
  ScalarField moment("pdimpact::family_moment", n);
  const auto offsets = bonds.offsets;
  const auto neighbors = bonds.neighbors;
  const auto inv_length = bonds.inv_length;
  const auto volume = nodes.volume;
  Kokkos::parallel_for(
      "pdimpact::family_moment", NodeRange(0, n), KOKKOS_LAMBDA(int i) {
        double sum = 0;
        for (auto b = offsets(i); b < offsets(i + 1); ++b)
          sum += volume(neighbors(b)) / inv_length(b);
        moment(i) = sum;
      });

  auto density = Kokkos::create_mirror_view(p.density);
  auto stiffness = Kokkos::create_mirror_view(p.stiffness);
  auto stretch = Kokkos::create_mirror_view(p.critical_stretch);
  auto h_moment = Kokkos::create_mirror_view_and_copy(HostSpace(), moment);
  auto h_region = Kokkos::create_mirror_view_and_copy(HostSpace(), nodes.region);
  const double continuum = continuum_family_moment(horizon);
  std::vector<double> lattice_factor(regions.size());
  for (std::size_t r = 0; r < regions.size(); ++r) {
    lattice_factor[r] = continuum / lattice_family_moment(regions[r].spacing, horizon);
  }
  for (int i = 0; i < n; ++i) {
    if (material_of[i] < 0) {  // no PMB constants: bonds never reach this node
      density(i) = 0;
      stiffness(i) = 0;
      stretch(i) = std::numeric_limits<double>::infinity();
      continue;
    }
    const PmbMaterial& m = materials[material_of[i]];
    double factor = 1.0;
    if (m.micromodulus == Micromodulus::Lattice) factor = lattice_factor[h_region(i)];
    if (m.micromodulus == Micromodulus::NodeFamily && h_moment(i) > 0)
      factor = continuum / h_moment(i);
    density(i) = m.density;
    stiffness(i) = m.continuum_micromodulus(horizon) * factor;
    stretch(i) = m.critical_stretch_for(horizon);
  }
  Kokkos::deep_copy(p.density, density);
  Kokkos::deep_copy(p.stiffness, stiffness);
  Kokkos::deep_copy(p.critical_stretch, stretch);
  return p;
}

}  // namespace pdimpact
