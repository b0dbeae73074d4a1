#pragma once
// A force on the nodes besides the bonds' (solver/bond_model.hpp): body forces, short-range
// repulsion between nodes, an impactor's contact. The time loop evaluates the bond models,
// which write the force, and then adds each term in its list's order.
#include "pdimpact/core/types.hpp"

namespace pdimpact {

/// What a force term reads: this rank's fields (owned nodes, then ghosts) at time `time`.
struct ForceInput {
  VectorField y, v;  // current positions and velocities
  ScalarField volume;
  IndexField global_id;
  int owned = 0;
  double time = 0;  // [s]
};

class ForceTerm {
 public:
  virtual ~ForceTerm() = default;
  /// The phase its time counts under (core/phase_timer.hpp).
  virtual const char* phase() const = 0;
  /// Adds its force densities [N/m^3] to the owned nodes' `force`.
  virtual void add(const ForceInput& in, const VectorField& force) = 0;
};

}  // namespace pdimpact
