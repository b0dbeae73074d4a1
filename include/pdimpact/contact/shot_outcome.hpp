#pragma once
// What a shot did. The rule (documented in README):
//   perforation: the impactor's rear has passed the target's far face (its largest reference
//                coordinate along the flight axis, plus one grid spacing) while moving forward;
//   rebound:     the impactor moves backwards (velocity along the axis < 0) and touches no node;
//   embedded:    neither when the run ends.
// Perforation and rebound are final, so a run may stop as soon as one is reached.
#include <string>

#include "pdimpact/contact/rigid_impactor.hpp"
#include "pdimpact/core/types.hpp"

namespace pdimpact {

enum class Outcome { Undecided, Perforation, Rebound, Embedded };
std::string to_string(Outcome o);

class ShotTracker {
 public:
  /// `x` the reference node positions; `clearance` the margin past the far face [m];
  /// `rebound_at_reversal`: a rebound as soon as the impactor moves backwards.
  ShotTracker(const RigidImpactor& impactor, const VectorField& x, double clearance,
              bool rebound_at_reversal = false);
  /// Records the peak contact force; call after every step.
  void update(const RigidImpactor& impactor);
  /// Perforation or Rebound once reached, else Undecided (or Embedded when `final`).
  Outcome decide(const RigidImpactor& impactor, bool final) const;

  double impact_speed() const { return impact_speed_; }
  double peak_force() const { return peak_force_; }
  /// A restarted run goes on with the peak force of the run it continues.
  void restore_peak_force(double f) { peak_force_ = f; }
  /// Velocity along the flight axis: > 0 forward (perforation), < 0 back (rebound).
  double residual_velocity(const RigidImpactor& impactor) const;

 private:
  double impact_speed_ = 0;  // initial velocity along the axis
  double far_face_ = 0;      // along the axis, plus clearance
  double rear_offset_ = 0;   // from the nose centre back to the impactor's rear
  double peak_force_ = 0;
  bool rebound_at_reversal_ = false;
};

}  // namespace pdimpact
