#include "pdimpact/parallel/gather.hpp"

#include <algorithm>

#include "pdimpact/parallel/comm.hpp"

namespace pdimpact {

RowBlock even_block(std::int64_t rows, int rank, int ranks) {
  const std::int64_t first = rows * rank / ranks, end = rows * (rank + 1) / ranks;
  return {first, end - first};
}

std::vector<double> collect_rows(const double* data, int components,
                                 const std::vector<std::int64_t>& global_row,
                                 std::int64_t global_rows, bool to_root) {
  const int ranks = comm::size(), rank = comm::rank();
  const std::size_t width = components;
  if (ranks == 1) {
    std::vector<double> whole(global_rows * width);
    for (std::size_t k = 0; k < global_row.size(); ++k) {
      std::copy(data + k * width, data + (k + 1) * width, whole.begin() + global_row[k] * width);
    }
    return whole;
  }
  std::vector<std::int64_t> ends(ranks);  // of the even blocks
  for (int q = 0; q < ranks; ++q) {
    const RowBlock b = even_block(global_rows, q, ranks);
    ends[q] = b.first + b.count;
  }
  // To each block's rank: (global row, values) per row.
  std::vector<std::vector<double>> send(ranks);
  for (std::size_t k = 0; k < global_row.size(); ++k) {
    const int q = to_root
                      ? 0
                      : static_cast<int>(std::upper_bound(ends.begin(), ends.end(), global_row[k]) -
                                         ends.begin());
    send[q].push_back(static_cast<double>(global_row[k]));
    send[q].insert(send[q].end(), data + k * width, data + (k + 1) * width);
  }
  const auto received = comm::exchange(send);
  const RowBlock mine =
      to_root ? RowBlock{0, rank == 0 ? global_rows : 0} : even_block(global_rows, rank, ranks);
  std::vector<double> block(mine.count * width);
  for (const auto& from : received) {
    for (std::size_t at = 0; at < from.size(); at += width + 1) {
      const auto row = static_cast<std::int64_t>(from[at]) - mine.first;
      std::copy(from.begin() + at + 1, from.begin() + at + 1 + width, block.begin() + row * width);
    }
  }
  return block;
}

}  // namespace pdimpact
