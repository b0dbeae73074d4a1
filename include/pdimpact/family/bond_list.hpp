#pragma once
// Families as a full CSR bond list: every bond is stored at both of its ends, so each node sums
// only its own force (no atomics, results independent of the thread count).
#include <cstdint>

#include "pdimpact/core/types.hpp"

namespace pdimpact {

struct BondList {
  OffsetField offsets;     // bonds of node i: [offsets(i), offsets(i+1))
  IndexField neighbors;    // the other end of each bond
  ScalarField inv_length;  // 1 / |xi|, the reference bond length's inverse [1/m]
  FlagField broken;        // 1 once the bond has failed; never reset

  std::int64_t count() const { return static_cast<std::int64_t>(neighbors.extent(0)); }
};

/// How the cells are laid out: over all nodes' bounding box (families at set-up), or over the
/// bulk of the nodes (contact pair lists of a deformed body, whose fragments may fly far).
enum class Binning { WholeBox, Bulk };

/// Cubic cells of edge `1 / inv_cell` from `origin`, `dims` along each axis; a position outside
/// falls into the nearest boundary cell (which keeps two nodes within one edge in the same or
/// adjacent cells, so no pair is missed).
struct CellLayout {
  double origin[3] = {0, 0, 0};
  double inv_cell = 1;
  int dims[3] = {1, 1, 1};

  KOKKOS_INLINE_FUNCTION int axis_cell(double v, int d) const {
    int c = static_cast<int>((v - origin[d]) * inv_cell);
    return c < 0 ? 0 : (c >= dims[d] ? dims[d] - 1 : c);
  }
};

/// The cells for `nodes` nodes whose positions span [lo, hi]: edge >= horizon, and never many
/// more cells than nodes.
CellLayout cell_layout(const double lo[3], const double hi[3], std::int64_t nodes, double horizon);

/// All pairs closer than `horizon` at positions x, by cell binning: O(N). Row order is
/// deterministic (cells in fixed order, nodes sorted within a cell) for a given binning.
BondList build_bond_list(const VectorField& x, double horizon, Binning binning = Binning::WholeBox);

/// The bonds of the first `rows` nodes (the other rows empty) to any of nodes x, closer than
/// `horizon`, binned in `layout` and ordered as build_bond_list orders them, with nodes sorted
/// by `key` instead of their row within a cell: given the whole body's layout and global ids as
/// keys, a rank that holds a node and every node within a horizon of it finds that node's bonds
/// in the order the whole body's search does.
BondList build_bond_list(const VectorField& x, const IndexField& key, int rows, double horizon,
                         const CellLayout& layout);

}  // namespace pdimpact
