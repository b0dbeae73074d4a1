#include "pdimpact/family/bond_list.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "pdimpact/core/error.hpp"
#include "pdimpact/core/math.hpp"

namespace pdimpact {
namespace {

/// Nodes binned into cubic cells of edge >= horizon: the family of a node lies in the 27 cells
/// around its own. The grid may be a window (`offset`, `dims`) of a larger layout (a rank's part
/// of the whole body's cells), so that every rank bins a node into the same cell.
struct CellGrid {
  CellLayout layout;
  int offset[3] = {0, 0, 0};                // the window's first cell along each axis
  int dims[3] = {0, 0, 0};                  // the window's cells along each axis
  Kokkos::View<int*, MemSpace> cell_start;  // members of cell c: [cell_start(c), cell_start(c+1))
  Kokkos::View<int*, MemSpace> members;     // node indices, sorted by key within each cell
  Kokkos::View<int*, MemSpace> cell_of;     // cell of each node

  KOKKOS_INLINE_FUNCTION int axis_cell(double v, int d) const {
    return layout.axis_cell(v, d) - offset[d];
  }
};

/// The box the cells cover: all nodes, or (Binning::Bulk) the 0.1 % to 99.9 % quantiles of
/// each coordinate, so that a few fragments flung far away do not stretch the cells over the
/// whole body. Nodes outside the box fall into its boundary cells (CellGrid::axis_cell clamps):
/// clamping keeps two nodes within one cell edge in the same or adjacent cells, so no pair is
/// missed.
void cell_box(const VectorField& x, Binning binning, double lo[3], double hi[3]) {
  const int n = static_cast<int>(x.extent(0));
  if (binning == Binning::Bulk && n >= 1000) {
    const auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), x);
    std::vector<double> values(n);
    const int k_lo = n / 1000, k_hi = n - 1 - n / 1000;
    for (int d = 0; d < 3; ++d) {
      for (int i = 0; i < n; ++i) values[i] = host(i, d);
      std::nth_element(values.begin(), values.begin() + k_lo, values.end());
      lo[d] = values[k_lo];
      std::nth_element(values.begin(), values.begin() + k_hi, values.end());
      hi[d] = values[k_hi];
    }
    return;
  }
  for (int d = 0; d < 3; ++d) {
    Kokkos::parallel_reduce(
        "pdimpact::bounding_box_min", NodeRange(0, n),
        KOKKOS_LAMBDA(int i, double& m) { m = x(i, d) < m ? x(i, d) : m; },
        Kokkos::Min<double>(lo[d]));
    Kokkos::parallel_reduce(
        "pdimpact::bounding_box_max", NodeRange(0, n),
        KOKKOS_LAMBDA(int i, double& m) { m = x(i, d) > m ? x(i, d) : m; },
        Kokkos::Max<double>(hi[d]));
  }
}

/// The smallest window of `layout` that holds the cells of nodes x.
CellGrid window(const CellLayout& layout, const VectorField& x) {
  const int n = static_cast<int>(x.extent(0));
  CellGrid grid;
  grid.layout = layout;
  for (int d = 0; d < 3; ++d) {
    int lo = layout.dims[d], hi = -1;
    Kokkos::parallel_reduce(
        "pdimpact::window_min", NodeRange(0, n),
        KOKKOS_LAMBDA(int i, int& m) {
          const int c = layout.axis_cell(x(i, d), d);
          m = c < m ? c : m;
        },
        Kokkos::Min<int>(lo));
    Kokkos::parallel_reduce(
        "pdimpact::window_max", NodeRange(0, n),
        KOKKOS_LAMBDA(int i, int& m) {
          const int c = layout.axis_cell(x(i, d), d);
          m = c > m ? c : m;
        },
        Kokkos::Max<int>(hi));
    grid.offset[d] = n > 0 ? lo : 0;
    grid.dims[d] = n > 0 ? hi - lo + 1 : 1;
  }
  return grid;
}

/// Nodes x binned into `layout`'s cells, sorted within each cell by key(i).
CellGrid bin_nodes(const VectorField& x, const CellLayout& layout, const IndexField& key) {
  const int n = static_cast<int>(x.extent(0));
  CellGrid grid = window(layout, x);
  long long cells = 1;
  for (int d = 0; d < 3; ++d) cells *= grid.dims[d];
  if (cells > 0x7fffffffLL) throw RunError("neighbour search: too many cells for this horizon");
  const int ncell = static_cast<int>(cells);

  grid.cell_of = Kokkos::View<int*, MemSpace>("pdimpact::cell_of", n);
  Kokkos::View<int*, MemSpace> fill("pdimpact::cell_fill", ncell + 1);
  const CellGrid g = grid;
  auto cell_of = grid.cell_of;
  Kokkos::parallel_for(
      "pdimpact::bin_count", NodeRange(0, n), KOKKOS_LAMBDA(int i) {
        const int c = g.axis_cell(x(i, 0), 0) +
                      g.dims[0] * (g.axis_cell(x(i, 1), 1) + g.dims[1] * g.axis_cell(x(i, 2), 2));
        cell_of(i) = c;
        Kokkos::atomic_fetch_add(&fill(c), 1);
      });
  grid.cell_start = Kokkos::View<int*, MemSpace>("pdimpact::cell_start", ncell + 1);
  auto start = grid.cell_start;
  Kokkos::parallel_scan(
      "pdimpact::bin_offsets", Kokkos::RangePolicy<ExecSpace>(0, ncell + 1),
      KOKKOS_LAMBDA(int c, int& update, bool final) {
        const int count = fill(c);
        if (final) start(c) = update;
        update += count;
      });
  Kokkos::deep_copy(fill, 0);
  grid.members = Kokkos::View<int*, MemSpace>("pdimpact::cell_members", n);
  auto members = grid.members;
  Kokkos::parallel_for(
      "pdimpact::bin_fill", NodeRange(0, n), KOKKOS_LAMBDA(int i) {
        const int c = cell_of(i);
        members(start(c) + Kokkos::atomic_fetch_add(&fill(c), 1)) = i;
      });
  // The fill order above depends on thread timing; sorting each (small) cell by key makes it
  // not, and makes it the same on every rank that holds the cell's nodes.
  Kokkos::parallel_for(
      "pdimpact::bin_sort", Kokkos::RangePolicy<ExecSpace>(0, ncell), KOKKOS_LAMBDA(int c) {
        for (int a = start(c) + 1; a < start(c + 1); ++a) {
          const int v = members(a);
          int b = a - 1;
          while (b >= start(c) && key(members(b)) > key(v)) {
            members(b + 1) = members(b);
            --b;
          }
          members(b + 1) = v;
        }
      });
  return grid;
}

/// Visits every node within `horizon` of node i, in deterministic order.
template <class Visit>
KOKKOS_INLINE_FUNCTION void for_each_neighbor(const CellGrid& g, const VectorField& x, int i,
                                              double horizon2, const Visit& visit) {
  const int c = g.cell_of(i);
  const int cx = c % g.dims[0];
  const int cy = (c / g.dims[0]) % g.dims[1];
  const int cz = c / (g.dims[0] * g.dims[1]);
  for (int kz = cz - 1; kz <= cz + 1; ++kz) {
    if (kz < 0 || kz >= g.dims[2]) continue;
    for (int ky = cy - 1; ky <= cy + 1; ++ky) {
      if (ky < 0 || ky >= g.dims[1]) continue;
      for (int kx = cx - 1; kx <= cx + 1; ++kx) {
        if (kx < 0 || kx >= g.dims[0]) continue;
        const int cell = kx + g.dims[0] * (ky + g.dims[1] * kz);
        for (int m = g.cell_start(cell); m < g.cell_start(cell + 1); ++m) {
          const int j = g.members(m);
          if (j == i) continue;
          const double dx = x(j, 0) - x(i, 0), dy = x(j, 1) - x(i, 1), dz = x(j, 2) - x(i, 2);
          const double r2 = dx * dx + dy * dy + dz * dz;
          if (r2 <= horizon2) visit(j, r2);
        }
      }
    }
  }
}

}  // namespace

CellLayout cell_layout(const double lo[3], const double hi[3], std::int64_t nodes, double horizon) {
  // The edge grows where the horizon is small against the node spacing (a short-range contact
  // distance in a thin-layered laminate), so that there are never many more cells than nodes:
  // the binning costs O(nodes), however far the body has deformed.
  CellLayout layout;
  double box_volume = 1;
  for (int d = 0; d < 3; ++d) box_volume *= hi[d] - lo[d] + horizon;
  const double cell = std::max(horizon, std::cbrt(box_volume / static_cast<double>(nodes)));
  layout.inv_cell = 1.0 / cell;
  for (int d = 0; d < 3; ++d) {
    layout.origin[d] = lo[d];
    const double span = std::floor((hi[d] - lo[d]) * layout.inv_cell) + 1;
    if (!(span < 2147483647.0)) throw RunError("neighbour search: too many cells for this horizon");
    layout.dims[d] = static_cast<int>(span);
  }
  return layout;
}

BondList build_bond_list(const VectorField& x, double horizon, Binning binning) {
  const int n = static_cast<int>(x.extent(0));
  if (n == 0) return build_bond_list(x, IndexField("pdimpact::bond_key", 0), 0, horizon, {});
  double lo[3], hi[3];
  cell_box(x, binning, lo, hi);
  IndexField key(Kokkos::view_alloc("pdimpact::bond_key", Kokkos::WithoutInitializing), n);
  Kokkos::parallel_for(
      "pdimpact::bond_key", NodeRange(0, n), KOKKOS_LAMBDA(int i) { key(i) = i; });
  return build_bond_list(x, key, n, horizon, cell_layout(lo, hi, n, horizon));
}

BondList build_bond_list(const VectorField& x, const IndexField& key, int rows, double horizon,
                         const CellLayout& layout) {
  const int n = static_cast<int>(x.extent(0));
  BondList bonds;
  bonds.offsets = OffsetField("pdimpact::bond_offsets", n + 1);
  if (n == 0) {
    bonds.neighbors = IndexField("pdimpact::bond_neighbors", 0);
    bonds.inv_length = ScalarField("pdimpact::bond_inv_length", 0);
    bonds.broken = FlagField("pdimpact::bond_broken", 0);
    return bonds;
  }
  const CellGrid grid = bin_nodes(x, layout, key);
  const double horizon2 = horizon * horizon;

  OffsetField counts("pdimpact::bond_counts", n + 1);
  Kokkos::parallel_for(
      "pdimpact::bond_count", NodeRange(0, rows), KOKKOS_LAMBDA(int i) {
        std::int64_t c = 0;
        for_each_neighbor(grid, x, i, horizon2, [&](int, double) { ++c; });
        counts(i) = c;
      });
  auto offsets = bonds.offsets;
  Kokkos::parallel_scan(
      "pdimpact::bond_offsets", Kokkos::RangePolicy<ExecSpace>(0, n + 1),
      KOKKOS_LAMBDA(int i, std::int64_t& update, bool final) {
        const std::int64_t c = counts(i);
        if (final) offsets(i) = update;
        update += c;
      });
  std::int64_t total = 0;
  Kokkos::deep_copy(total, Kokkos::subview(offsets, n));

  bonds.neighbors = IndexField(
      Kokkos::view_alloc("pdimpact::bond_neighbors", Kokkos::WithoutInitializing), total);
  bonds.inv_length = ScalarField(
      Kokkos::view_alloc("pdimpact::bond_inv_length", Kokkos::WithoutInitializing), total);
  bonds.broken = FlagField("pdimpact::bond_broken", total);
  auto neighbors = bonds.neighbors;
  auto inv_length = bonds.inv_length;
  Kokkos::parallel_for(
      "pdimpact::bond_fill", NodeRange(0, rows), KOKKOS_LAMBDA(int i) {
        std::int64_t b = offsets(i);
        for_each_neighbor(grid, x, i, horizon2, [&](int j, double r2) {
          neighbors(b) = j;
          inv_length(b) = 1.0 / sqrt_(r2);
          ++b;
        });
      });
  return bonds;
}

}  // namespace pdimpact
