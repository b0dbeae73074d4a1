#include "pdimpact/contact/shot_outcome.hpp"

#include <algorithm>
#include <cmath>

#include "pdimpact/parallel/comm.hpp"

namespace pdimpact {

std::string to_string(Outcome o) {
  switch (o) {
    case Outcome::Perforation:
      return "perforation";
    case Outcome::Rebound:
      return "rebound";
    case Outcome::Embedded:
      return "embedded";
    case Outcome::Missed:
      return "missed";
    case Outcome::Undecided:
      break;
  }
  return "undecided";
}

bool outcome_from_string(const std::string& name, Outcome& outcome) {
  for (Outcome o : {Outcome::Undecided, Outcome::Perforation, Outcome::Rebound, Outcome::Embedded,
                    Outcome::Missed}) {
    if (name == to_string(o)) {
      outcome = o;
      return true;
    }
  }
  return false;
}

namespace {
double along(const std::array<double, 3>& v, const std::array<double, 3>& axis) {
  return v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2];
}
}  // namespace

ShotTracker::ShotTracker(const RigidImpactor& imp, const VectorField& x, double clearance,
                         bool rebound_at_reversal, double rest_fraction, bool path_clear_rule)
    : clearance_(clearance),
      path_clear_rule_(path_clear_rule && imp.friction == 0),
      rebound_at_reversal_(rebound_at_reversal),
      rest_fraction_(rest_fraction) {
  impact_speed_ = along(imp.velocity, imp.axis);
  const double a0 = imp.axis[0], a1 = imp.axis[1], a2 = imp.axis[2];
  double far = -1e300;
  Kokkos::parallel_reduce(
      "pdimpact::target_far_face", NodeRange(0, static_cast<int>(x.extent(0))),
      KOKKOS_LAMBDA(int i, double& m) {
        const double t = x(i, 0) * a0 + x(i, 1) * a1 + x(i, 2) * a2;
        m = t > m ? t : m;
      },
      Kokkos::Max<double>(far));
  far_face_ = comm::max(far) + clearance;
  rear_offset_ = shape_rear(imp.shape);
  // The widest section: the foremost profile point at the largest radius. Behind it the
  // surface is parallel to the axis or faces back.
  const ImpactorProfile profile = shape_profile(imp.shape);
  for (const auto& point : profile) radius_ = std::max(radius_, point.second);
  front_offset_ = -1e300;
  for (const auto& [t, r] : profile) {
    if (r >= radius_ * (1 - 1e-9)) front_offset_ = std::max(front_offset_, t);
  }
}

void ShotTracker::update(const RigidImpactor& imp) {
  const double f = std::sqrt(imp.force[0] * imp.force[0] + imp.force[1] * imp.force[1] +
                             imp.force[2] * imp.force[2]);
  peak_force_ = f > peak_force_ ? f : peak_force_;
}

double ShotTracker::residual_velocity(const RigidImpactor& imp) const {
  return along(imp.velocity, imp.axis);
}

double ShotTracker::distance_to_exit(const RigidImpactor& imp) const {
  return far_face_ - (along(imp.position, imp.axis) - rear_offset_);
}

bool ShotTracker::may_clear(const RigidImpactor& imp) const {
  return path_clear_rule_ && touched() && residual_velocity(imp) > 0 &&
         along(imp.position, imp.axis) + front_offset_ > far_face_;
}

ShotTracker::PathRegion ShotTracker::path_region(const RigidImpactor& imp) const {
  PathRegion r;
  for (int d = 0; d < 3; ++d) {
    r.axis[d] = imp.axis[d];
    r.centre[d] = imp.position[d] + (front_offset_ - clearance_) * imp.axis[d];
  }
  r.radius = radius_ + clearance_;
  r.speed = residual_velocity(imp);
  return r;
}

Outcome ShotTracker::decide(const RigidImpactor& imp, bool final, bool path_clear,
                            PerforationRule* rule) const {
  const double speed = residual_velocity(imp);
  const bool rear_past = distance_to_exit(imp) < 0;
  if (speed > 0 && (rear_past || (path_clear && touched()))) {
    if (rule) *rule = rear_past ? PerforationRule::RearPastFarFace : PerforationRule::PathClear;
    return touched() ? Outcome::Perforation : Outcome::Missed;
  }
  if (speed < 0 && (imp.contact_energy == 0 || rebound_at_reversal_)) {
    return touched() ? Outcome::Rebound : Outcome::Missed;
  }
  if (final && touched() && std::fabs(speed) <= rest_fraction_ * impact_speed_) {
    return Outcome::Embedded;
  }
  return Outcome::Undecided;
}

PathBlockers count_path_blockers(const ShotTracker::PathRegion& r, const VectorField& y,
                                 const VectorField& v, const ScalarField& damage, int count) {
  const double c0 = r.centre[0], c1 = r.centre[1], c2 = r.centre[2];
  const double a0 = r.axis[0], a1 = r.axis[1], a2 = r.axis[2];
  const double radius2 = r.radius * r.radius, speed = r.speed;
  const bool with_damage = damage.data() != nullptr;
  std::int64_t slower = 0, faster = 0;
  Kokkos::parallel_reduce(
      "pdimpact::path_blockers", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, std::int64_t& slow, std::int64_t& fast) {
        const double d0 = y(i, 0) - c0, d1 = y(i, 1) - c1, d2 = y(i, 2) - c2;
        const double t = d0 * a0 + d1 * a1 + d2 * a2;
        if (!(t > 0) || d0 * d0 + d1 * d1 + d2 * d2 - t * t >= radius2) return;
        if (v(i, 0) * a0 + v(i, 1) * a1 + v(i, 2) * a2 <= speed) {
          ++slow;
        } else if (!with_damage || damage(i) < 1) {
          ++fast;
        }
      },
      slower, faster);
  return {comm::sum(slower), comm::sum(faster)};
}

}  // namespace pdimpact
