#include "pdimpact/family/bond_filter.hpp"

namespace pdimpact {
namespace {

double dot(const double* a, const double* b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

}  // namespace

bool crosses(const BondFilter& f, const double p[3], const double q[3]) {
  const double* a = f.edge_a.data();
  const double* b = f.edge_b.data();
  const double normal[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                            a[0] * b[1] - a[1] * b[0]};
  double from_p[3], from_q[3];
  for (int d = 0; d < 3; ++d) {
    from_p[d] = p[d] - f.corner[d];
    from_q[d] = q[d] - f.corner[d];
  }
  const double side_p = dot(normal, from_p), side_q = dot(normal, from_q);
  if ((side_p > 0) == (side_q > 0)) return false;
  // From the end on the non-positive side, so that p-q and q-p meet the plane at the same point.
  const bool p_low = side_p <= 0;
  const double* low = p_low ? from_p : from_q;
  const double* high = p_low ? from_q : from_p;
  const double side_low = p_low ? side_p : side_q, side_high = p_low ? side_q : side_p;
  const double along = side_low / (side_low - side_high);
  double meet[3];
  for (int d = 0; d < 3; ++d) meet[d] = low[d] + along * (high[d] - low[d]);
  const double s = dot(meet, a) / dot(a, a), t = dot(meet, b) / dot(b, b);
  return s >= 0 && s <= 1 && t >= 0 && t <= 1;
}

BondList remove_filtered_bonds(const BondList& bonds, const VectorField& x,
                               const std::vector<BondFilter>& filters,
                               std::vector<std::int64_t>& cut) {
  cut.assign(filters.size(), 0);
  if (filters.empty()) return bonds;
  // Set-up work, once: a serial pass keeps the cut counts and the order simple.
  const auto offsets = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), bonds.offsets);
  const auto neighbors = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), bonds.neighbors);
  const auto inv_length =
      Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), bonds.inv_length);
  const auto broken = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), bonds.broken);
  const auto y = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x);
  const int n = static_cast<int>(offsets.extent(0)) - 1;
  std::vector<std::int64_t> kept_offsets(n + 1, 0);
  std::vector<std::int64_t> kept;  // indices of the kept bonds
  kept.reserve(bonds.count());
  for (int i = 0; i < n; ++i) {
    const double p[3] = {y(i, 0), y(i, 1), y(i, 2)};
    for (auto k = offsets(i); k < offsets(i + 1); ++k) {
      const int j = neighbors(k);
      const double q[3] = {y(j, 0), y(j, 1), y(j, 2)};
      std::size_t f = 0;
      while (f < filters.size() && !crosses(filters[f], p, q)) ++f;
      if (f < filters.size()) {
        ++cut[f];
      } else {
        kept.push_back(k);
      }
    }
    kept_offsets[i + 1] = static_cast<std::int64_t>(kept.size());
  }
  const auto m = static_cast<std::int64_t>(kept.size());
  BondList out{OffsetField("pdimpact::bond_offsets", n + 1),
               IndexField("pdimpact::bond_neighbors", m),
               ScalarField("pdimpact::bond_inv_length", m), FlagField("pdimpact::bond_broken", m)};
  auto out_offsets = Kokkos::create_mirror_view(out.offsets);
  auto out_neighbors = Kokkos::create_mirror_view(out.neighbors);
  auto out_inv_length = Kokkos::create_mirror_view(out.inv_length);
  auto out_broken = Kokkos::create_mirror_view(out.broken);
  for (int i = 0; i <= n; ++i) out_offsets(i) = kept_offsets[i];
  for (std::int64_t b = 0; b < m; ++b) {
    out_neighbors(b) = neighbors(kept[b]);
    out_inv_length(b) = inv_length(kept[b]);
    out_broken(b) = broken(kept[b]);
  }
  Kokkos::deep_copy(out.offsets, out_offsets);
  Kokkos::deep_copy(out.neighbors, out_neighbors);
  Kokkos::deep_copy(out.inv_length, out_inv_length);
  Kokkos::deep_copy(out.broken, out_broken);
  return out;
}

}  // namespace pdimpact
