#include "pdimpact/setup/memory_estimate.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include "pdimpact/parallel/comm.hpp"
#include "pdimpact/parallel/lattice_partition.hpp"
#include "pdimpact/parallel/local_lattice_model.hpp"

namespace pdimpact {

namespace {
// Set against `pdimpact check`'s peak resident set (/usr/bin/time -v) on the shipped decks, so
// that the estimate is 1.3-1.7 times it (an upper estimate, as a guard should be):
// the process itself (Kokkos, MPI, HDF5), each node's arrays, each stored bond with the
// neighbour search's temporaries.
constexpr double kProcessBytes = 32.0 * (1 << 20);
constexpr double kBytesPerNode = 1536;
constexpr double kBytesPerStoredBond = 24;
// Neighbour offsets searched per axis (bounds the estimate's own time for huge horizons).
constexpr int kMostOffsets = 150;
}  // namespace

MemoryEstimate estimate_memory(const std::vector<Region>& regions, double horizon, int ranks) {
  MemoryEstimate e;
  for (const Region& r : regions) {
    const double n = r.node_count_real();
    // A hat's second lattice axis runs along its profile, sampled at the in-plane spacing.
    const double spacing[3] = {r.spacing[0], r.hat() ? r.spacing[0] : r.spacing[1], r.spacing[2]};
    const double counts[3] = {double(r.counts[0]), r.hat() ? double(r.profile.size()) : r.counts[1],
                              double(r.counts[2])};
    int reach[3];
    for (int d = 0; d < 3; ++d) {
      const double cells = std::floor(horizon / spacing[d] + 1e-9);
      reach[d] = static_cast<int>(std::min<double>({cells, counts[d] - 1.0, kMostOffsets}));
    }
    // Lattice offsets within the horizon, for an interior node (in each direction as far as
    // the region reaches).
    double neighbours = 0;
    for (int i = -reach[0]; i <= reach[0]; ++i) {
      for (int j = -reach[1]; j <= reach[1]; ++j) {
        for (int k = -reach[2]; k <= reach[2]; ++k) {
          const double a = i * spacing[0], b = j * spacing[1], c = k * spacing[2];
          if ((i || j || k) && a * a + b * b + c * c <= horizon * horizon * (1 + 1e-12)) {
            ++neighbours;
          }
        }
      }
    }
    e.nodes += n;
    e.stored_bonds += n * neighbours;
  }
  if (ranks > 1 && builds_local_part(regions) && e.nodes > 0) {
    const LatticePartition parts(regions, ranks);
    double most_near = 0, most_owned = 0;
    for (int r = 0; r < ranks; ++r) {
      most_near = std::max(most_near, static_cast<double>(parts.nodes_near(r, horizon)));
      most_owned = std::max(most_owned, static_cast<double>(parts.nodes(r)));
    }
    e.stored_bonds *= most_owned / e.nodes;
    e.nodes = most_near;
  }
  e.bytes = kProcessBytes + e.nodes * kBytesPerNode + e.stored_bonds * kBytesPerStoredBond;
  return e;
}

double memory_limit_bytes(int limit_mib) {
  const int ranks = comm::ranks_on_this_host();  // collective
  if (limit_mib > 0) return limit_mib * double(1 << 20);
  std::ifstream info("/proc/meminfo");
  std::string key;
  double kib = 0;
  while (info >> key) {
    if (key == "MemAvailable:") {
      info >> kib;
      break;
    }
    info.ignore(1 << 10, '\n');
  }
  return kib * 1024 / std::max(ranks, 1);
}

}  // namespace pdimpact
