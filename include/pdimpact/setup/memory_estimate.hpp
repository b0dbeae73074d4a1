#pragma once
// The memory a model will need, estimated from the regions' lattice counts and the horizon before
// anything is allocated, so that a deck asking for too much is refused in milliseconds instead
// of ending in an allocation failure minutes later.
#include <cstddef>
#include <vector>

#include "pdimpact/geometry/region.hpp"

namespace pdimpact {

struct MemoryEstimate {
  double nodes = 0;
  double stored_bonds = 0;  // of the full neighbour list built at set-up (both ends)
  double bytes = 0;         // peak set-up memory of one rank (every rank builds the whole model)
};

/// Each region's nodes times the neighbours an interior node of its lattice has within the
/// horizon (the lattice's own spacing and extent), with the per-node and per-bond set-up costs
/// set on the shipped decks (an upper estimate: 1.3-1.7 x their peak resident memory).
MemoryEstimate estimate_memory(const std::vector<Region>& regions, double horizon);

/// The memory one rank may use: `limit_mib` if > 0, else the host's available memory
/// (MemAvailable of /proc/meminfo) shared among this host's ranks (collective). 0 when unknown.
double memory_limit_bytes(int limit_mib);

}  // namespace pdimpact
