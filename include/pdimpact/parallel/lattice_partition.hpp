#pragma once
// Recursive coordinate bisection of a body made of plain lattice regions, computed from the
// regions' lattice axes alone (node counts in a box are products of counts along its axes):
// every rank finds the same cuts without a node array, and the owner of any position.
#include <array>
#include <vector>

#include "pdimpact/geometry/region.hpp"

namespace pdimpact {

class LatticePartition {
 public:
  /// Cuts the nodes of `regions` (plain lattices) into `ranks` parts of near-equal node counts:
  /// each cut along the longest extent of its part's nodes, between two node planes.
  LatticePartition(const std::vector<Region>& regions, int ranks);

  /// The rank that owns a node at p.
  int owner(const std::array<double, 3>& p) const;
  /// Rank r's part of space: [lower, upper) along each axis (infinite at the body's sides).
  const std::array<double, 3>& lower(int r) const { return lower_[r]; }
  const std::array<double, 3>& upper(int r) const { return upper_[r]; }
  /// The nodes rank r owns.
  long long nodes(int r) const { return nodes_[r]; }
  /// The nodes within `distance` of rank r's part along each axis, its own included: the
  /// candidates it generates for its ghosts.
  long long nodes_near(int r, double distance) const;

 private:
  struct Cut {
    int axis = 0;
    double at = 0;  // nodes with p[axis] < at go to the first child
    int first = 0;  // a child: a cut's index, or -(rank + 1) for a rank's part
    int second = 0;
  };
  int bisect(std::array<double, 3> lo, std::array<double, 3> hi, int first_rank, int ranks);
  long long count(const std::array<double, 3>& lo, const std::array<double, 3>& hi) const;

  std::vector<std::array<std::vector<double>, 3>> axes_;  // per region, ascending
  std::vector<Cut> cuts_;
  std::vector<std::array<double, 3>> lower_, upper_;
  std::vector<long long> nodes_;
};

}  // namespace pdimpact
