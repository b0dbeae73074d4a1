#include "pdimpact/parallel/gather.hpp"

#include <algorithm>

#include "pdimpact/parallel/comm.hpp"

namespace pdimpact {

RowBlock even_block(std::int64_t rows, int rank, int ranks) {
  const std::int64_t first = rows * rank / ranks, end = rows * (rank + 1) / ranks;
  return {first, end - first};
}

namespace {

/// The rank whose even block holds global row `row`.
int block_rank(std::int64_t row, std::int64_t global_rows, int ranks) {
  int q = static_cast<int>(row * ranks / global_rows);  // a guess within one of the answer
  while (q > 0 && even_block(global_rows, q, ranks).first > row) --q;
  while (q + 1 < ranks && even_block(global_rows, q + 1, ranks).first <= row) ++q;
  return q;
}

}  // namespace

std::vector<double> collect_rows(const double* data, int components,
                                 const std::vector<std::int64_t>& global_row,
                                 std::int64_t global_rows) {
  const int ranks = comm::size(), rank = comm::rank();
  const std::size_t width = components;
  if (ranks == 1) {
    std::vector<double> whole(global_rows * width);
    for (std::size_t k = 0; k < global_row.size(); ++k) {
      std::copy(data + k * width, data + (k + 1) * width, whole.begin() + global_row[k] * width);
    }
    return whole;
  }
  // To each block's rank: (global row, values) per row.
  std::vector<std::vector<double>> send(ranks);
  for (std::size_t k = 0; k < global_row.size(); ++k) {
    const int q = block_rank(global_row[k], global_rows, ranks);
    send[q].push_back(static_cast<double>(global_row[k]));
    send[q].insert(send[q].end(), data + k * width, data + (k + 1) * width);
  }
  const auto received = comm::exchange(send);
  const RowBlock mine = even_block(global_rows, rank, ranks);
  std::vector<double> block(mine.count * width);
  for (const auto& from : received) {
    for (std::size_t at = 0; at < from.size(); at += width + 1) {
      const auto row = static_cast<std::int64_t>(from[at]) - mine.first;
      std::copy(from.begin() + at + 1, from.begin() + at + 1 + width, block.begin() + row * width);
    }
  }
  return block;
}

std::vector<double> fetch_rows(const std::vector<double>& block, int components,
                               std::int64_t global_rows, const std::vector<std::int64_t>& wanted) {
  const int ranks = comm::size();
  const std::size_t width = components;
  const RowBlock mine = even_block(global_rows, comm::rank(), ranks);
  // Ask each block's rank for its rows, in the order they are wanted.
  std::vector<std::vector<std::int64_t>> asks(ranks);
  std::vector<int> from(wanted.size());
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    from[k] = block_rank(wanted[k], global_rows, ranks);
    asks[from[k]].push_back(wanted[k]);
  }
  const auto asked = comm::exchange(asks);
  std::vector<std::vector<double>> answers(ranks);
  for (int q = 0; q < ranks; ++q) {
    for (const auto row : asked[q]) {
      const auto at = block.begin() + (row - mine.first) * width;
      answers[q].insert(answers[q].end(), at, at + width);
    }
  }
  const auto answered = comm::exchange(answers);
  std::vector<double> values(wanted.size() * width);
  std::vector<std::size_t> next(ranks, 0);
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    const auto at = answered[from[k]].begin() + next[from[k]]++ * width;
    std::copy(at, at + width, values.begin() + k * width);
  }
  return values;
}

}  // namespace pdimpact
