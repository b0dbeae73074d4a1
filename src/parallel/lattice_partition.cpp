#include "pdimpact/parallel/lattice_partition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "pdimpact/geometry/lattice_nodes.hpp"

namespace pdimpact {
namespace {

/// How many of the ascending values v lie in [lo, hi).
long long in_range(const std::vector<double>& v, double lo, double hi) {
  return std::lower_bound(v.begin(), v.end(), hi) - std::lower_bound(v.begin(), v.end(), lo);
}

}  // namespace

LatticePartition::LatticePartition(const std::vector<Region>& regions, int ranks)
    : lower_(ranks), upper_(ranks), nodes_(ranks, 0) {
  for (const Region& r : regions) {
    auto axes = lattice_axes(r);
    for (auto& a : axes) std::sort(a.begin(), a.end());
    axes_.push_back(std::move(axes));
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  bisect({-inf, -inf, -inf}, {inf, inf, inf}, 0, ranks);
}

long long LatticePartition::count(const std::array<double, 3>& lo,
                                  const std::array<double, 3>& hi) const {
  long long total = 0;
  for (const auto& axes : axes_) {
    long long n = 1;
    for (int d = 0; d < 3; ++d) n *= in_range(axes[d], lo[d], hi[d]);
    total += n;
  }
  return total;
}

int LatticePartition::bisect(std::array<double, 3> lo, std::array<double, 3> hi, int first_rank,
                             int ranks) {
  if (ranks == 1) {
    lower_[first_rank] = lo;
    upper_[first_rank] = hi;
    nodes_[first_rank] = count(lo, hi);
    return -(first_rank + 1);
  }
  // The node planes inside the part along each axis, and its nodes' extent.
  std::array<std::vector<double>, 3> planes;
  for (const auto& axes : axes_) {
    bool occupied = true;
    for (int d = 0; d < 3; ++d) occupied = occupied && in_range(axes[d], lo[d], hi[d]) > 0;
    if (!occupied) continue;
    for (int d = 0; d < 3; ++d) {
      for (double v : axes[d]) {
        if (v >= lo[d] && v < hi[d]) planes[d].push_back(v);
      }
    }
  }
  int axis = 0;
  auto extent = [&](int d) {
    return planes[d].empty() ? 0.0 : planes[d].back() - planes[d].front();
  };
  for (int d = 0; d < 3; ++d) {
    std::sort(planes[d].begin(), planes[d].end());
    planes[d].erase(std::unique(planes[d].begin(), planes[d].end()), planes[d].end());
  }
  for (int d = 1; d < 3; ++d) axis = extent(d) > extent(axis) ? d : axis;
  const int first_ranks = ranks / 2;
  const long long target = count(lo, hi) * first_ranks / ranks;
  // The plane whose left side holds the node count nearest the target (the lower on a tie).
  auto left_of = [&](double at) {
    std::array<double, 3> h = hi;
    h[axis] = at;
    return count(lo, h);
  };
  const auto& p = planes[axis];
  double at = p.empty() ? 0.0 : p.back();
  if (!p.empty()) {
    const auto it =
        std::partition_point(p.begin(), p.end(), [&](double v) { return left_of(v) < target; });
    at = it == p.end() ? p.back() : *it;
    if (it != p.begin() &&
        (it == p.end() || target - left_of(*(it - 1)) <= left_of(*it) - target)) {
      at = *(it - 1);
    }
  }
  const int index = static_cast<int>(cuts_.size());
  cuts_.push_back({axis, at, 0, 0});
  std::array<double, 3> split_hi = hi, split_lo = lo;
  split_hi[axis] = at;
  split_lo[axis] = at;
  const int first = bisect(lo, split_hi, first_rank, first_ranks);
  const int second = bisect(split_lo, hi, first_rank + first_ranks, ranks - first_ranks);
  cuts_[index].first = first;
  cuts_[index].second = second;
  return index;
}

long long LatticePartition::nodes_near(int r, double distance) const {
  std::array<double, 3> lo = lower_[r], hi = upper_[r];
  const double margin = distance * (1 + 1e-9);
  for (int d = 0; d < 3; ++d) {
    lo[d] -= margin;
    hi[d] = std::nextafter(hi[d] + margin, std::numeric_limits<double>::infinity());
  }
  return count(lo, hi);  // [lo, hi): the closed box the candidates fill
}

int LatticePartition::owner(const std::array<double, 3>& p) const {
  if (cuts_.empty()) return 0;
  int at = 0;
  for (;;) {
    const Cut& c = cuts_[at];
    at = p[c.axis] < c.at ? c.first : c.second;
    if (at < 0) return -at - 1;
  }
}

}  // namespace pdimpact
