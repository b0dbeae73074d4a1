#pragma once
// Where the impactor is and goes relative to the target at t = 0: nodes inside it (the impactor
// overlaps the target) and nodes in the tube it sweeps along its velocity (none: it misses).
// Both are refused before a run, so that no shot is labelled from a set-up that makes no sense.
#include <cstdint>

#include "pdimpact/contact/rigid_impactor.hpp"
#include "pdimpact/core/types.hpp"

namespace pdimpact {

struct ImpactorPath {
  std::int64_t nodes_inside = 0;  // reference positions inside the impactor's surface
  double deepest = 0;             // the largest of their depths [m]
  bool moving = false;            // a non-zero velocity (an impactor at rest sweeps nothing)
  std::int64_t nodes_ahead = 0;   // in the swept tube, ahead of the impactor's rear
  double sweep_radius = 0;        // the tube's radius [m]
};

/// Over the first `count` (owned) nodes of every rank (collective).
ImpactorPath survey_impactor_path(const RigidImpactor& impactor, const VectorField& x, int count);

}  // namespace pdimpact
