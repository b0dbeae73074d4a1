#pragma once
// Ghost copies of nodes owned by other ranks. Local node arrays hold the owned nodes first,
// then the ghosts grouped by owning rank; exchange() copies the owners' current values of a
// per-node field into the ghost rows. Without neighbours (one rank) it does nothing.
#include <cstdint>
#include <vector>

#include "pdimpact/core/types.hpp"

namespace pdimpact {

class Halo {
 public:
  struct Neighbor {
    int rank = 0;
    std::vector<int> send;  // local rows of owned nodes that rank holds as ghosts, in its order
    int receive_begin = 0;  // first local row of the ghosts it owns
    int receive_count = 0;
  };

  Halo() = default;
  explicit Halo(std::vector<Neighbor> neighbors) : neighbors_(std::move(neighbors)) {}

  /// Ghost rows of a per-node field (rank 1 or rank 2, LayoutRight) get their owners' values.
  template <class View>
  void exchange(const View& field) const {
    if (neighbors_.empty()) return;
    const std::size_t rows = field.extent(0);
    exchange(field.data(), rows ? static_cast<int>(field.span() / rows) : 1);
  }

  const std::vector<Neighbor>& neighbors() const { return neighbors_; }
  /// Doubles sent by this rank so far (all exchanges).
  std::int64_t doubles_sent() const { return doubles_sent_; }

 private:
  void exchange(double* data, int components) const;

  std::vector<Neighbor> neighbors_;
  mutable std::vector<double> buffer_;
  mutable std::int64_t doubles_sent_ = 0;
};

}  // namespace pdimpact
