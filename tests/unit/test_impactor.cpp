// Rigid impactor in penalty contact with a free elastic PMB plate at low speed:
// - momentum: what the impactor loses the plate gains (round-off);
// - energy: plate kinetic + strain + impactor kinetic + contact energy stays within 1 % of the
//   initial kinetic energy;
// - after the rebound no node lies inside the impactor;
// - impactor shapes: penetration depths at hand-checked points.
#include <gtest/gtest.h>

#include <cmath>

#include "deck_text.hpp"
#include "pdimpact/driver/ballistic_limit.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

TEST(Impactor, SphereOnFreePlateConservesMomentumAndEnergy) {
  // A 5 mm steel ball 0.01 mm above the top node layer (z = 1.5 mm), falling at 2 m/s.
  const std::string ball = param("Shape", "Sphere") + param("Radius", "5 mm") +
                           param("Density", "7850 kg/m^3") + param("Position", "0 0 6.51 mm") +
                           param("Velocity", "0 0 -2 m/s");
  test::PlateDeck deck;
  deck.extra = list("Impactor", ball);
  Simulation sim(deck.deck());
  const RigidImpactor& imp = *sim.impactor();
  const double e0 =
      sim.kinetic_energy() + sim.strain_energy() + imp.kinetic_energy() + imp.contact_energy;
  const double p0 = imp.mass * imp.velocity[2];
  double max_error = 0, max_contact = 0;
  bool touched = false, released = false;
  for (int s = 0; s < 3000 && !released; ++s) {
    sim.step();
    const double e =
        sim.kinetic_energy() + sim.strain_energy() + imp.kinetic_energy() + imp.contact_energy;
    max_error = std::max(max_error, std::fabs(e - e0) / e0);
    max_contact = std::max(max_contact, imp.contact_energy);
    touched = touched || imp.contact_energy > 0;
    released = touched && imp.contact_energy == 0 && imp.velocity[2] > 0;
  }
  ASSERT_TRUE(released) << "the ball should rebound within 3000 steps";
  EXPECT_GT(max_contact, 0.01 * e0);
  EXPECT_LT(max_error, 0.01);
  const auto plate = sim.linear_momentum();
  const double impactor = imp.mass * imp.velocity[2];
  EXPECT_NEAR(plate[2] + impactor, p0, 1e-10 * std::fabs(p0));
  EXPECT_NEAR(plate[0], 0, 1e-10 * std::fabs(p0));

  auto y = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.bond_data().y);
  for (int i = 0; i < sim.nodes().count; ++i) {
    const double p[3] = {y(i, 0) - imp.position[0], y(i, 1) - imp.position[1],
                         y(i, 2) - imp.position[2]};
    double n[3];
    ASSERT_LE(imp.shape.penetration(p, imp.axis.data(), n), 0.0) << "node " << i;
  }
  std::printf("rebound: energy error %.2e, impactor %.3f -> %.3f m/s\n", max_error, p0 / imp.mass,
              impactor / imp.mass);
}

TEST(Impactor, ShapesPenetrationDepths) {
  const double axis[3] = {0, 0, -1};  // flying down
  double n[3];
  ImpactorShape sphere{ImpactorShape::Type::Sphere, 1.0, 0, 0};
  const double below[3] = {0, 0, -0.75};
  EXPECT_DOUBLE_EQ(sphere.penetration(below, axis, n), 0.25);
  EXPECT_DOUBLE_EQ(n[2], -1.0);
  ImpactorShape nose{ImpactorShape::Type::HemisphericalCylinder, 1.0, 3.0, 0};
  const double side[3] = {0.9, 0, 1.5};  // on the cylinder, behind the nose centre
  EXPECT_NEAR(nose.penetration(side, axis, n), 0.1, 1e-15);
  EXPECT_NEAR(n[0], 1.0, 1e-15);
  const double behind[3] = {0, 0, 3.5};
  EXPECT_LT(nose.penetration(behind, axis, n), 0);
  ImpactorShape flat{ImpactorShape::Type::FlatCylinder, 1.0, 2.0, 0.2};
  const double face[3] = {0.1, 0, 0.05};  // 0.05 behind the face, near the axis
  EXPECT_NEAR(flat.penetration(face, axis, n), 0.05, 1e-15);
  EXPECT_NEAR(n[2], -1.0, 1e-15);
  const double corner[3] = {0.99, 0, 0.01};  // outside the rounded edge
  EXPECT_LT(flat.penetration(corner, axis, n), 0);
  const double fillet[3] = {0.85, 0, 0.1};  // inside the fillet: 0.2 - |(0.05, 0.1)|
  EXPECT_NEAR(flat.penetration(fillet, axis, n), 0.2 - std::sqrt(0.05 * 0.05 + 0.1 * 0.1), 1e-14);
}

TEST(BallisticLimit, LambertJonasFitRecoversItsCurve) {
  // Residual velocities on v_r = 0.8 sqrt(v^2 - 300^2), bracketed by a stop at 290 m/s.
  BallisticLimit r;
  for (double v : {290.0, 310.0, 350.0, 420.0}) {
    Shot s;
    s.impact_velocity = v;
    s.outcome = v > 300 ? Outcome::Perforation : Outcome::Rebound;
    s.residual_velocity = v > 300 ? 0.8 * std::sqrt(v * v - 300.0 * 300.0) : -5;
    r.shots.push_back(s);
  }
  r.highest_stopped = 290;
  r.lowest_perforated = 310;
  fit_lambert_jonas(r);
  ASSERT_TRUE(r.fitted);
  EXPECT_NEAR(r.fit_vbl, 300, 0.01);  // the search grid is 0.01 m/s
  EXPECT_NEAR(r.fit_a, 0.8, 1e-3);
}

}  // namespace
}  // namespace pdimpact
