#pragma once
// The memory a model will need, estimated from the regions' lattice counts and the horizon before
// anything is allocated, so that a deck asking for too much is refused in milliseconds instead
// of ending in an allocation failure minutes later.
#include <cstddef>
#include <vector>

#include "pdimpact/geometry/region.hpp"

namespace pdimpact {

struct MemoryEstimate {
  double nodes = 0;         // that one rank holds at set-up
  double stored_bonds = 0;  // of its neighbour list built at set-up (both ends)
  double bytes = 0;         // peak set-up memory of one rank
};

/// Each region's nodes times the neighbours an interior node of its lattice has within the
/// horizon (the lattice's own spacing and extent), with the per-node and per-bond set-up costs
/// set on the shipped decks (an upper estimate: 1.3-1.7 x their peak resident memory). On
/// `ranks` ranks, for a model each rank builds only its part of (parallel/
/// local_lattice_model.hpp): the largest part's nodes within a horizon of it and its owned
/// nodes' share of the bonds; otherwise every rank builds the whole model.
MemoryEstimate estimate_memory(const std::vector<Region>& regions, double horizon, int ranks = 1);

/// The memory one rank may use: `limit_mib` if > 0, else the host's available memory
/// (MemAvailable of /proc/meminfo) shared among this host's ranks (collective). 0 when unknown.
double memory_limit_bytes(int limit_mib);

}  // namespace pdimpact
