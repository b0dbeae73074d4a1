#include "pdimpact/material/strength_scatter.hpp"

#include <algorithm>

#include "pdimpact/core/random.hpp"

namespace pdimpact {

namespace {
constexpr std::uint64_t kNodeStream = 1, kBondStream = 2;
}

void scatter_critical_stretch(const ScalarField& critical_stretch, const IndexField& global_id,
                              int count, const StrengthScatter& scatter) {
  auto s0 = Kokkos::create_mirror_view_and_copy(HostSpace(), critical_stretch);
  auto id = Kokkos::create_mirror_view_and_copy(HostSpace(), global_id);
  for (int i = 0; i < count; ++i) {
    const double z = random::normal(scatter.seed, kNodeStream, static_cast<std::uint64_t>(id(i)));
    s0(i) *= random::unit_mean_lognormal(z, scatter.coefficient_of_variation);
  }
  Kokkos::deep_copy(critical_stretch, s0);
}

void scatter_failure_strains(LaminaModel& model, const IndexField& global_id, int count,
                             const StrengthScatter& scatter) {
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), model.bonds.offsets);
  auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), model.bonds.neighbors);
  auto family = Kokkos::create_mirror_view_and_copy(HostSpace(), model.family);
  auto tension = Kokkos::create_mirror_view_and_copy(HostSpace(), model.limit_tension);
  auto compression = Kokkos::create_mirror_view_and_copy(HostSpace(), model.limit_compression);
  auto id = Kokkos::create_mirror_view_and_copy(HostSpace(), global_id);
  for (int i = 0; i < count; ++i) {
    for (auto b = offsets(i); b < offsets(i + 1); ++b) {
      if (family(b) == kInterplyBond) continue;
      const auto a = static_cast<std::uint64_t>(id(i));
      const auto c = static_cast<std::uint64_t>(id(neighbors(b)));
      const std::uint64_t bond = std::min(a, c) * 0x100000000ULL + std::max(a, c);
      const double z = random::normal(scatter.seed, kBondStream, bond);
      const double factor = random::unit_mean_lognormal(z, scatter.coefficient_of_variation);
      tension(b) *= factor;
      compression(b) *= factor;
    }
  }
  Kokkos::deep_copy(model.limit_tension, tension);
  Kokkos::deep_copy(model.limit_compression, compression);
}

}  // namespace pdimpact
