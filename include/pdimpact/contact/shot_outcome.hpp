#pragma once
// What a shot did. The rules (documented in README "Shot outcomes"):
//   perforation: it moves forward, touched the target before, and either its rear has passed
//                the target's far face (its largest reference coordinate along the flight axis,
//                plus one grid spacing), or (frictionless contact, Perforation When Path Clear)
//                its widest section has passed the far face and its path is clear: no target
//                node lies ahead of that section less one grid spacing within its radius plus
//                one grid spacing of its axis, but fragments (every bond broken) flying faster
//                along the axis. Behind the widest section a frictionless surface faces sideways
//                or back, so contact there can only push it on (path_region,
//                count_path_blockers);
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
/// Which rule decided a perforation.
enum class PerforationRule { None, RearPastFarFace, PathClear };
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
  /// `rest_fraction`: the speed, as a fraction of the impact speed, below which it is at rest;
  /// `path_clear_rule`: a perforation also once its path is clear (only with friction 0).
  ShotTracker(const RigidImpactor& impactor, const VectorField& x, double clearance,
              bool rebound_at_reversal, double rest_fraction, bool path_clear_rule);
  /// Records the peak contact force; call after every step.
  void update(const RigidImpactor& impactor);
  /// Whether the path-clear rule could decide now (moving forward after touching the target,
  /// its widest section past the far face): then count_path_blockers says whether it does.
  bool may_clear(const RigidImpactor& impactor) const;
  /// Perforation, Rebound or Missed once reached (`path_clear`: nothing can brake it any
  /// more, found where may_clear); at the `final` step Embedded when at rest; else Undecided.
  /// `rule` says which rule decided a perforation.
  Outcome decide(const RigidImpactor& impactor, bool final, bool path_clear,
                 PerforationRule* rule = nullptr) const;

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

  /// Where a node could still brake the impactor: ahead of `centre` (its widest section's,
  /// moved back by the clearance) along `axis`, within `radius` of the axis; `speed` its
  /// speed along the axis.
  struct PathRegion {
    double centre[3], axis[3], radius, speed;
  };
  PathRegion path_region(const RigidImpactor& impactor) const;

 private:
  double impact_speed_ = 0;  // initial velocity along the axis
  double far_face_ = 0;      // along the axis, plus clearance
  double rear_offset_ = 0;   // from the nose centre back to the impactor's rear
  double front_offset_ = 0;  // from the nose centre to its widest section (forward > 0)
  double radius_ = 0;        // the widest section's
  double clearance_ = 0;
  bool path_clear_rule_ = false;
  double peak_force_ = 0;
  bool rebound_at_reversal_ = false;
  double rest_fraction_ = 0;
};

/// Among the first `count` (owned) nodes, those in `region` that could still brake the
/// impactor, summed over the ranks (collective): `slower` moving along the axis at most at its
/// speed, `faster` the others, less those `damage` (if given) says are detached (1: every bond
/// broken). Both 0: the path is clear.
struct PathBlockers {
  std::int64_t slower = 0, faster = 0;
};
PathBlockers count_path_blockers(const ShotTracker::PathRegion& region, const VectorField& y,
                                 const VectorField& v, const ScalarField& damage, int count);

}  // namespace pdimpact
