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
    case Outcome::Undecided:
      break;
  }
  return "undecided";
}

namespace {
double along(const std::array<double, 3>& v, const std::array<double, 3>& axis) {
  return v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2];
}
}  // namespace

ShotTracker::ShotTracker(const RigidImpactor& imp, const VectorField& x, double clearance,
                         bool rebound_at_reversal)
    : rebound_at_reversal_(rebound_at_reversal) {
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
  rear_offset_ =
      imp.shape.type == ImpactorShape::Type::Sphere ? imp.shape.radius : imp.shape.length;
}

void ShotTracker::update(const RigidImpactor& imp) {
  const double f = std::sqrt(imp.force[0] * imp.force[0] + imp.force[1] * imp.force[1] +
                             imp.force[2] * imp.force[2]);
  peak_force_ = f > peak_force_ ? f : peak_force_;
}

double ShotTracker::residual_velocity(const RigidImpactor& imp) const {
  return along(imp.velocity, imp.axis);
}

Outcome ShotTracker::decide(const RigidImpactor& imp, bool final) const {
  const double speed = residual_velocity(imp);
  if (speed > 0 && along(imp.position, imp.axis) - rear_offset_ > far_face_) {
    return Outcome::Perforation;
  }
  if (speed < 0 && (imp.contact_energy == 0 || rebound_at_reversal_)) return Outcome::Rebound;
  return final ? Outcome::Embedded : Outcome::Undecided;
}

}  // namespace pdimpact
