#pragma once
// Whole-model arrays from the ranks' rows, in global order, for output: either one contiguous
// block of global rows per rank (each rank writes its block of a parallel HDF5 dataset) or all
// rows on rank 0 (files rank 0 writes alone). Collective.
#include <cstdint>
#include <vector>

#include "pdimpact/core/types.hpp"
#include "pdimpact/parallel/partition.hpp"

namespace pdimpact {

/// Global rows [first, first + count).
struct RowBlock {
  std::int64_t first = 0, count = 0;
};
/// Rank `rank`'s share of `rows` global rows, contiguous blocks in rank order.
RowBlock even_block(std::int64_t rows, int rank, int ranks);

/// Redistributes rows: local row k (`components` doubles at data + k components) is global row
/// `global_row[k]`; returns the values of this rank's block (rank 0: all rows when `to_root`,
/// the others nothing; else even_block), `components` doubles per row.
std::vector<double> collect_rows(const double* data, int components,
                                 const std::vector<std::int64_t>& global_row,
                                 std::int64_t global_rows, bool to_root);

/// The owned rows of a per-node field (rank 1 or 2 LayoutRight view of doubles or ints) by
/// global id: this rank's even block, or everything on rank 0 when `to_root`.
template <class View>
std::vector<double> collect_nodes(const View& field, const Partition& p, int global_count,
                                  bool to_root) {
  auto host = Kokkos::create_mirror_view_and_copy(HostSpace(), field);
  const std::size_t width = field.extent(0) ? field.span() / field.extent(0) : 1;
  std::vector<double> values(static_cast<std::size_t>(p.owned) * width);
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = static_cast<double>(host.data()[k]);
  const std::vector<std::int64_t> ids(p.local_to_global.begin(),
                                      p.local_to_global.begin() + p.owned);
  return collect_rows(values.data(), static_cast<int>(width), ids, global_count, to_root);
}

}  // namespace pdimpact
