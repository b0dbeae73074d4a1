#pragma once
// Whole-model arrays in global order for parallel HDF5: the ranks' rows redistributed into one
// contiguous block of global rows per rank (each rank writes its block of a dataset), and back,
// for a restart: the rows a rank needs, from the blocks the ranks read. Collective.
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
/// `global_row[k]`; returns the values of this rank's even_block, `components` doubles per row.
std::vector<double> collect_rows(const double* data, int components,
                                 const std::vector<std::int64_t>& global_row,
                                 std::int64_t global_rows);

/// The inverse: each rank holds `block`, its even_block of `global_rows` (`components` doubles
/// per row); returns the values of the global rows `wanted`, in that order.
std::vector<double> fetch_rows(const std::vector<double>& block, int components,
                               std::int64_t global_rows, const std::vector<std::int64_t>& wanted);

/// The owned rows of a per-node field (rank 1 or 2 LayoutRight view of doubles or ints) by
/// global id: this rank's even block.
template <class View>
std::vector<double> collect_nodes(const View& field, const Partition& p, int global_count) {
  auto host = Kokkos::create_mirror_view_and_copy(HostSpace(), field);
  const std::size_t width = field.extent(0) ? field.span() / field.extent(0) : 1;
  std::vector<double> values(static_cast<std::size_t>(p.owned) * width);
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = static_cast<double>(host.data()[k]);
  const std::vector<std::int64_t> ids(p.local_to_global.begin(),
                                      p.local_to_global.begin() + p.owned);
  return collect_rows(values.data(), static_cast<int>(width), ids, global_count);
}

}  // namespace pdimpact
