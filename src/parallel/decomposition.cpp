#include "pdimpact/parallel/decomposition.hpp"

#include <algorithm>
#include <array>
#include <numeric>

namespace pdimpact {
namespace {

using Point = std::array<double, 3>;

void bisect(const std::vector<Point>& p, std::vector<int>::iterator first,
            std::vector<int>::iterator last, int first_rank, int ranks, std::vector<int>& owner) {
  if (ranks == 1 || last - first <= 1) {
    for (auto it = first; it != last; ++it) owner[*it] = first_rank;
    return;
  }
  Point lo = p[*first], hi = p[*first];
  for (auto it = first; it != last; ++it) {
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], p[*it][d]);
      hi[d] = std::max(hi[d], p[*it][d]);
    }
  }
  int axis = 0;
  for (int d = 1; d < 3; ++d) axis = hi[d] - lo[d] > hi[axis] - lo[axis] ? d : axis;
  const int left_ranks = ranks / 2;
  const auto count = last - first;
  const auto cut = first + count * left_ranks / ranks;
  std::nth_element(first, cut, last, [&](int a, int b) {
    return p[a][axis] < p[b][axis] || (p[a][axis] == p[b][axis] && a < b);
  });
  bisect(p, first, cut, first_rank, left_ranks, owner);
  bisect(p, cut, last, first_rank + left_ranks, ranks - left_ranks, owner);
}

}  // namespace

std::vector<int> bisect_nodes(const VectorField& x, int ranks) {
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), x);
  const int n = static_cast<int>(h.extent(0));
  std::vector<Point> p(n);
  for (int i = 0; i < n; ++i) p[i] = {h(i, 0), h(i, 1), h(i, 2)};
  std::vector<int> order(n), owner(n, 0);
  std::iota(order.begin(), order.end(), 0);
  bisect(p, order.begin(), order.end(), 0, ranks, owner);
  return owner;
}

}  // namespace pdimpact
