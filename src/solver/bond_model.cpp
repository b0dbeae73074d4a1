#include "pdimpact/solver/bond_model.hpp"

namespace pdimpact {

std::int64_t BondModel::broken_bond_copies() const {
  const FlagField broken = bonds().broken;
  std::int64_t count = 0;
  Kokkos::parallel_reduce(
      "pdimpact::broken_bonds", Kokkos::RangePolicy<ExecSpace>(0, broken.extent(0)),
      KOKKOS_LAMBDA(std::int64_t b, std::int64_t & sum) { sum += broken(b); }, count);
  return count;
}

void BondModel::count_bonds(const IndexField& broken, const IndexField& stored, int count) const {
  const OffsetField offsets = bonds().offsets;
  const FlagField flags = bonds().broken;
  Kokkos::parallel_for(
      "pdimpact::count_bonds", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        int n = 0;
        for (auto b = offsets(i); b < offsets(i + 1); ++b) n += flags(b);
        broken(i) += n;
        stored(i) += static_cast<int>(offsets(i + 1) - offsets(i));
      });
}

}  // namespace pdimpact
