#include "pdimpact/contact/shot_outcome.hpp"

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
                         bool rebound_at_reversal, double rest_fraction)
    : rebound_at_reversal_(rebound_at_reversal), rest_fraction_(rest_fraction) {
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

Outcome ShotTracker::decide(const RigidImpactor& imp, bool final) const {
  const double speed = residual_velocity(imp);
  if (speed > 0 && distance_to_exit(imp) < 0) {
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

}  // namespace pdimpact
