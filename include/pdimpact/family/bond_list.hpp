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

/// All pairs closer than `horizon` at positions x, by cell binning: O(N). Row order is
/// deterministic (cells in fixed order, nodes sorted within a cell) for a given binning.
BondList build_bond_list(const VectorField& x, double horizon, Binning binning = Binning::WholeBox);

}  // namespace pdimpact
