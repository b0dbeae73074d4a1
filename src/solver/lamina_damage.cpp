#include "pdimpact/solver/lamina_damage.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

#include "pdimpact/parallel/comm.hpp"

namespace pdimpact {

namespace {

// A bond's kind of damage: its BondFamily, or kBondline for an interply bond across a
// skin-stringer bondline (the families start at 1, so slot 0 is free for it).
constexpr int kBondline = 0;

KOKKOS_INLINE_FUNCTION int damage_kind(const LaminaModel& m, int i, std::int64_t b) {
  const int f = m.family(b);
  if (f != kInterplyBond) return f;
  const int pair = m.interply_pair(m.interply_slot(i) + (b - m.interply_begin(i)));
  return m.pair_bondline(pair) ? kBondline : f;
}

}  // namespace

void compute_lamina_damage(const LaminaModel& model, const FamilyDamage& damage, int count) {
  const LaminaModel m = model;
  const FamilyDamage d = damage;
  const bool disbond = d.disbond.extent(0) > 0;
  Kokkos::parallel_for(
      "pdimpact::lamina_damage", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        int total[4] = {0, 0, 0, 0}, broken[4] = {0, 0, 0, 0};  // indexed by damage_kind
        for (auto b = m.bonds.offsets(i); b < m.bonds.offsets(i + 1); ++b) {
          const int k = damage_kind(m, i, b);
          ++total[k];
          broken[k] += m.bonds.broken(b);
        }
        auto fraction = [&](int k) {
          return total[k] > 0 ? static_cast<double>(broken[k]) / total[k] : 0.0;
        };
        d.fiber(i) = fraction(kFiberBond);
        d.matrix(i) = fraction(kMatrixBond);
        d.delamination(i) = fraction(kInterplyBond);
        if (disbond) d.disbond(i) = fraction(kBondline);
      });
}

namespace {

/// Running x-y bounds of a set of node positions.
struct Bounds {
  double low[2] = {std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::infinity()};
  double high[2] = {-low[0], -low[1]};
  void add(double px, double py) {
    low[0] = std::min(low[0], px);
    low[1] = std::min(low[1], py);
    high[0] = std::max(high[0], px);
    high[1] = std::max(high[1], py);
  }
  /// Extent along axis a, counting each node's own cell of width dx; 0 when empty.
  double extent(int a, double dx) const { return high[a] >= low[a] ? high[a] - low[a] + dx : 0; }
};

/// Each stored bond's damage_kind, on the host.
Kokkos::View<int*, HostSpace> damage_kinds(const LaminaModel& model, int count) {
  const LaminaModel m = model;
  Kokkos::View<int*, MemSpace> kind("pdimpact::damage_kind", m.family.extent(0));
  Kokkos::parallel_for(
      "pdimpact::damage_kinds", NodeRange(0, count), KOKKOS_LAMBDA(int i) {
        for (auto b = m.bonds.offsets(i); b < m.bonds.offsets(i + 1); ++b) {
          kind(b) = damage_kind(m, i, b);
        }
      });
  return Kokkos::create_mirror_view_and_copy(HostSpace(), kind);
}

}  // namespace

LaminaDamageSummary summarize_lamina_damage(const LaminaModel& model, const VectorField& x,
                                            int count, double in_plane_spacing) {
  const auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), model.bonds.offsets);
  const auto broken = Kokkos::create_mirror_view_and_copy(HostSpace(), model.bonds.broken);
  const auto kind = damage_kinds(model, count);
  const auto xh = Kokkos::create_mirror_view_and_copy(HostSpace(), x);
  LaminaDamageSummary s;
  Bounds damaged, delaminated, fiber, matrix, disbonded;
  // In-plane cells with a broken interply bond. The cells are centred on the lattice of the node
  // lowest in x and in y (the plate's, on a stringer panel), so that no node of that lattice
  // sits on a cell's edge, where round-off would choose its cell.
  std::set<std::pair<long long, long long>> columns;
  double origin[2] = {std::numeric_limits<double>::infinity(),
                      std::numeric_limits<double>::infinity()};
  for (int i = 0; i < count; ++i) {
    for (int a = 0; a < 2; ++a) origin[a] = std::min(origin[a], xh(i, a));
  }
  for (int a = 0; a < 2; ++a) origin[a] = comm::min(origin[a]) - 0.5 * in_plane_spacing;
  std::int64_t stored[4] = {0, 0, 0, 0};
  for (int i = 0; i < count; ++i) {
    bool here[4] = {false, false, false, false};  // a broken bond of each kind
    for (auto b = offsets(i); b < offsets(i + 1); ++b) {
      if (!broken(b)) continue;
      ++stored[kind(b)];
      here[kind(b)] = true;
    }
    const bool delaminated_here = here[kInterplyBond];
    if (here[kFiberBond] || here[kMatrixBond] || delaminated_here || here[kBondline]) {
      damaged.add(xh(i, 0), xh(i, 1));
    }
    if (here[kFiberBond]) fiber.add(xh(i, 0), xh(i, 1));
    if (here[kMatrixBond]) matrix.add(xh(i, 0), xh(i, 1));
    if (here[kBondline]) disbonded.add(xh(i, 0), xh(i, 1));
    if (delaminated_here) {
      delaminated.add(xh(i, 0), xh(i, 1));
      columns.insert(
          {static_cast<long long>(std::floor((xh(i, 0) - origin[0]) / in_plane_spacing)),
           static_cast<long long>(std::floor((xh(i, 1) - origin[1]) / in_plane_spacing))});
    }
  }
  // Over all ranks: bond copies summed, bounds combined, columns merged.
  s.fiber_bonds = comm::sum(stored[kFiberBond]) / 2;
  s.matrix_bonds = comm::sum(stored[kMatrixBond]) / 2;
  s.interply_bonds = comm::sum(stored[kInterplyBond]) / 2;
  s.bondline_bonds = comm::sum(stored[kBondline]) / 2;
  for (Bounds* b : {&damaged, &delaminated, &fiber, &matrix, &disbonded}) {
    for (int a = 0; a < 2; ++a) {
      b->low[a] = comm::min(b->low[a]);
      b->high[a] = comm::max(b->high[a]);
    }
  }
  std::vector<std::int64_t> mine;
  for (const auto& [cx, cy] : columns) {
    mine.push_back(cx);
    mine.push_back(cy);
  }
  const std::vector<std::int64_t> all = comm::all_gather(mine);
  for (std::size_t k = 0; k + 1 < all.size(); k += 2) columns.insert({all[k], all[k + 1]});
  const double cell = in_plane_spacing * in_plane_spacing;
  s.delaminated_area = static_cast<double>(s.interply_bonds) * cell;
  s.projected_delaminated_area = static_cast<double>(columns.size()) * cell;
  s.disbonded_area = static_cast<double>(s.bondline_bonds) * cell;
  for (int a = 0; a < 2; ++a) {
    s.damage_extent[a] = damaged.extent(a, in_plane_spacing);
    s.delamination_extent[a] = delaminated.extent(a, in_plane_spacing);
    s.fiber_extent[a] = fiber.extent(a, in_plane_spacing);
    s.matrix_extent[a] = matrix.extent(a, in_plane_spacing);
    s.disbond_extent[a] = disbonded.extent(a, in_plane_spacing);
  }
  return s;
}

}  // namespace pdimpact
