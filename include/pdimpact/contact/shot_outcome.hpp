#pragma once
// What a shot did. The rules (documented in README "Shot outcomes"):
//   perforation: the impactor's rear has passed the target's far face (its largest reference
//                coordinate along the flight axis, plus one grid spacing) while moving forward,
//                after it touched the target;
//   rebound:     it moves backwards (velocity along the axis < 0), touches no node now and
//                touched the target before;
//   missed:      it passed the far face, or turned back, without ever touching the target;
//   embedded:    at the end of the run it touched the target and is at rest in it: its speed
//                along the axis at most `rest_fraction` of the impact speed;
//   undecided:   none of these at the end (still moving through, or free of the target but not
//                yet past it). The run extends an undecided shot before it gives up.
// Perforation, rebound and missed are final, so a run may stop as soon as one is reached.
#include <string>

#include "pdimpact/contact/rigid_impactor.hpp"
#include "pdimpact/core/types.hpp"

namespace pdimpact {

enum class Outcome { Undecided, Perforation, Rebound, Embedded, Missed };
std::string to_string(Outcome o);
/// The outcome named `name` (as to_string writes it); false when there is none.
bool outcome_from_string(const std::string& name, Outcome& outcome);
/// Perforation, rebound and embedded: the outcomes a ballistic limit is made of.
inline bool counts_for_ballistic_limit(Outcome o) {
  return o == Outcome::Perforation || o == Outcome::Rebound || o == Outcome::Embedded;
}

class ShotTracker {
 public:
  /// `x` the reference node positions; `clearance` the margin past the far face [m];
  /// `rebound_at_reversal`: a rebound as soon as the impactor moves backwards;
  /// `rest_fraction`: the speed, as a fraction of the impact speed, below which it is at rest.
  ShotTracker(const RigidImpactor& impactor, const VectorField& x, double clearance,
              bool rebound_at_reversal, double rest_fraction);
  /// Records the peak contact force; call after every step.
  void update(const RigidImpactor& impactor);
  /// Perforation, Rebound or Missed once reached; at the `final` step Embedded when at rest;
  /// else Undecided.
  Outcome decide(const RigidImpactor& impactor, bool final) const;

  double impact_speed() const { return impact_speed_; }
  double peak_force() const { return peak_force_; }
  /// Whether the impactor has touched the target (a contact force) since t = 0.
  bool touched() const { return peak_force_ > 0; }
  /// A restarted run goes on with the peak force of the run it continues.
  void restore_peak_force(double f) { peak_force_ = f; }
  /// Velocity along the flight axis: > 0 forward (perforation), < 0 back (rebound).
  double residual_velocity(const RigidImpactor& impactor) const;
  /// Distance along the axis the impactor's rear still has to fly to pass the far face [m].
  double distance_to_exit(const RigidImpactor& impactor) const;

 private:
  double impact_speed_ = 0;  // initial velocity along the axis
  double far_face_ = 0;      // along the axis, plus clearance
  double rear_offset_ = 0;   // from the nose centre back to the impactor's rear
  double peak_force_ = 0;
  bool rebound_at_reversal_ = false;
  double rest_fraction_ = 0;
};

}  // namespace pdimpact
