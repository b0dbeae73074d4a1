// Rigid impactor in penalty contact with a free elastic PMB plate at low speed:
// - momentum: what the impactor loses the plate gains (round-off), also with the contact in
//   substeps (Solver/Contact Substeps), whose step leaves the spring out;
// - energy: plate kinetic + strain + impactor kinetic + contact energy stays within 1 % of the
//   initial kinetic energy;
// - after the rebound no node lies inside the impactor;
// - impactor shapes: penetration depths at hand-checked points.
#include <gtest/gtest.h>

#include <cmath>

#include "deck_text.hpp"
#include "pdimpact/core/error.hpp"
#include "pdimpact/driver/ballistic_limit.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

/// The rebound of a 5 mm steel ball, 0.01 mm above the top node layer (z = 1.5 mm), falling at
/// 2 m/s onto a free plate, with `solver` added to the Solver list and `ball` to the
/// Impactor's; returns the step taken.
double sphere_rebound_conserves_momentum_and_energy(const std::string& solver,
                                                    const std::string& extra_ball = "") {
  const std::string ball = param("Shape", "Sphere") + param("Radius", "5 mm") +
                           param("Density", "7850 kg/m^3") + param("Position", "0 0 6.51 mm") +
                           param("Velocity", "0 0 -2 m/s") + extra_ball;
  test::PlateDeck deck;
  deck.extra = list("Impactor", ball);
  deck.solver = param("Number of Steps", "3000", "int") + solver;  // the steps taken, at most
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
  EXPECT_TRUE(released) << "the ball should rebound within 3000 steps";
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
    EXPECT_LE(imp.shape.penetration(p, imp.axis.data(), n), 0.0) << "node " << i;
  }
  std::printf("rebound: dt %.3e s, energy error %.2e, impactor %.3f -> %.3f m/s\n", sim.time_step(),
              max_error, p0 / imp.mass, impactor / imp.mass);
  return sim.time_step();
}

TEST(Impactor, SphereOnFreePlateConservesMomentumAndEnergy) {
  sphere_rebound_conserves_momentum_and_energy("");
}

TEST(Impactor, ContactInSubstepsLeavesTheStepToTheBondsAndConservesMomentumAndEnergy) {
  // The same rebound with the paper decks' softer penalty (a tenth of the default, whose
  // omega dt at the bonds' step is 2.2, beyond the 1.5 where substeps resonate: refused), the
  // contact in 3 substeps (Solver/Contact Substeps): the step is the bonds' alone, longer than
  // with the spring in it, and the balance holds within the same 1 %.
  const std::string soft = param("Contact Stiffness Factor", "0.1", "double");
  const double one = sphere_rebound_conserves_momentum_and_energy("", soft);
  const double three =
      sphere_rebound_conserves_momentum_and_energy(param("Contact Substeps", "3", "int"), soft);
  EXPECT_GT(three, 1.05 * one);
  EXPECT_THROW(sphere_rebound_conserves_momentum_and_energy(param("Contact Substeps", "3", "int")),
               InputError);
}

TEST(Impactor, ShapesPenetrationDepths) {
  const double axis[3] = {0, 0, -1};  // flying down
  double n[3];
  ImpactorShape sphere{shape_index<SphereShape>(), 1.0, 0, 0};
  const double below[3] = {0, 0, -0.75};
  EXPECT_DOUBLE_EQ(sphere.penetration(below, axis, n), 0.25);
  EXPECT_DOUBLE_EQ(n[2], -1.0);
  const double rear[3] = {0, 0.6, 0.6};  // behind the centre: the ball has no "behind"
  EXPECT_NEAR(sphere.penetration(rear, axis, n), 1 - 0.6 * std::sqrt(2.0), 1e-15);
  ImpactorShape nose{shape_index<HemisphericalCylinderShape>(), 1.0, 3.0, 0};
  const double side[3] = {0.9, 0, 1.5};  // on the cylinder, behind the nose centre
  EXPECT_NEAR(nose.penetration(side, axis, n), 0.1, 1e-15);
  EXPECT_NEAR(n[0], 1.0, 1e-15);
  const double behind[3] = {0, 0, 3.5};
  EXPECT_LT(nose.penetration(behind, axis, n), 0);
  ImpactorShape flat{shape_index<FlatCylinderShape>(), 1.0, 2.0, 0.2};
  const double face[3] = {0.1, 0, 0.05};  // 0.05 behind the face, near the axis
  EXPECT_NEAR(flat.penetration(face, axis, n), 0.05, 1e-15);
  EXPECT_NEAR(n[2], -1.0, 1e-15);
  const double corner[3] = {0.99, 0, 0.01};  // outside the rounded edge
  EXPECT_LT(flat.penetration(corner, axis, n), 0);
  const double fillet[3] = {0.85, 0, 0.1};  // inside the fillet: 0.2 - |(0.05, 0.1)|
  EXPECT_NEAR(flat.penetration(fillet, axis, n), 0.2 - std::sqrt(0.05 * 0.05 + 0.1 * 0.1), 1e-14);
}

TEST(Impactor, ChamferedCylinderPenetrationDepths) {
  const double axis[3] = {0, 0, -1};  // flying down: t = -z
  double n[3];
  ImpactorShape fsp{shape_index<ChamferedCylinderShape>(), 1.0, 2.0, 0.2};
  const double face[3] = {0.1, 0, 0.05};  // near the axis, 0.05 behind the face
  EXPECT_NEAR(fsp.penetration(face, axis, n), 0.05, 1e-15);
  EXPECT_NEAR(n[2], -1.0, 1e-15);
  // On the chamfer's bisector, 0.01 inside it: the chamfer plane r + t = 0.8 (t = -z).
  const double h = 0.01 / std::sqrt(2.0);
  const double cut[3] = {0.9 - h, 0, 0.1 + h};
  EXPECT_NEAR(fsp.penetration(cut, axis, n), 0.01, 1e-14);
  EXPECT_NEAR(n[0], 1 / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(n[2], -1 / std::sqrt(2.0), 1e-14);
  const double corner[3] = {0.95, 0, 0.02};  // cut away by the chamfer
  EXPECT_LT(fsp.penetration(corner, axis, n), 0);
  const double side[3] = {0.95, 0, 1.0};  // behind the chamfer, 0.05 in from the side
  EXPECT_NEAR(fsp.penetration(side, axis, n), 0.05, 1e-15);
  EXPECT_NEAR(n[0], 1.0, 1e-15);
  const double behind[3] = {0, 0, 2.5};
  EXPECT_LT(fsp.penetration(behind, axis, n), 0);
}

TEST(Impactor, ChamferedCylinderFromADeck) {
  auto deck = [](const std::string& chamfer) {
    test::PlateDeck d;
    d.extra =
        list("Impactor", param("Shape", "Chamfered Cylinder") + param("Radius", "5.5 mm") +
                             param("Length", "6.4 mm") + param("Chamfer", chamfer) +
                             param("Density", "7850 kg/m^3") + param("Position", "0 0 8.5 mm") +
                             param("Velocity", "0 0 -500 m/s"));
    d.solver = param("Number of Steps", "100", "int");  // long enough to reach the plate
    return d.deck();
  };
  const Simulation sim(deck("1.2 mm"));
  const RigidImpactor& imp = *sim.impactor();
  EXPECT_EQ(shape_name(imp.shape), "Chamfered Cylinder");
  EXPECT_NEAR(imp.mass, 7850 * shape_volume(imp.shape), 1e-15);
  EXPECT_NEAR(shape_rear(imp.shape), 0.0064, 1e-15);
  try {
    const Simulation bad(deck("6 mm"));
    FAIL() << "a chamfer wider than the radius must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Impactor/Chamfer"), std::string::npos) << e.what();
  }
}

// A 1 cm sphere flying along -z at a target whose nodes span z in [-1, 0] mm: the far face
// along the axis is at z = -1 mm, the exit plane one clearance (1 mm) beyond it.
struct TrackerCase {
  RigidImpactor ball;
  VectorField x{"x", 2};
  TrackerCase() {
    ball.shape.radius = 0.005;
    ball.mass = 1;
    ball.axis = {0, 0, -1};
    ball.velocity = {0, 0, -100};
    ball.position = {0, 0, 0.01};
    auto h = Kokkos::create_mirror_view(x);
    h(0, 2) = 0;
    h(1, 2) = -0.001;
    Kokkos::deep_copy(x, h);
  }
};

TEST(ShotOutcome, EmbeddedOnlyAtRestAfterContactAndMissedWithoutContact) {
  TrackerCase c;
  ShotTracker tracker(c.ball, c.x, 0.001, false, 0.05, false);
  c.ball.position = {0, 0, -0.004};  // rear at z = 1 mm, 3 mm before the exit plane
  c.ball.velocity = {0, 0, -9};      // forward, free of the target
  EXPECT_EQ(tracker.decide(c.ball, true, false), Outcome::Undecided);  // not yet touched
  c.ball.force = {0, 0, 10};
  tracker.update(c.ball);  // it touched the target
  EXPECT_EQ(tracker.decide(c.ball, false, false), Outcome::Undecided);
  // Still moving forward at 9 % of its impact speed at the end: undecided, not embedded.
  EXPECT_EQ(tracker.decide(c.ball, true, false), Outcome::Undecided);
  c.ball.velocity = {0, 0, -4};  // 4 %: at rest in the target
  EXPECT_EQ(tracker.decide(c.ball, true, false), Outcome::Embedded);
  EXPECT_EQ(tracker.decide(c.ball, false, false), Outcome::Undecided);  // only at the end
  c.ball.position = {0, 0, -0.008};                                     // rear past the exit plane
  EXPECT_EQ(tracker.decide(c.ball, false, false), Outcome::Perforation);
  c.ball.velocity = {0, 0, 4};  // backwards, no contact: a rebound
  c.ball.position = {0, 0, 0.01};
  EXPECT_EQ(tracker.decide(c.ball, false, false), Outcome::Rebound);

  TrackerCase untouched;
  ShotTracker never(untouched.ball, untouched.x, 0.001, false, 0.05, false);
  untouched.ball.position = {0, 0, -0.008};
  EXPECT_EQ(never.decide(untouched.ball, false, false), Outcome::Missed);
  untouched.ball.velocity = {0, 0, 4};
  EXPECT_EQ(never.decide(untouched.ball, false, false), Outcome::Missed);
}

// The path-clear rule on the same sphere (its widest section, the centre, at z = 0.01 m):
// may_clear once it moves forward after a touch with its centre past the exit plane; the
// blockers are the nodes ahead of its centre less the clearance within its radius plus the
// clearance, the slower ones always, the faster ones unless detached.
TEST(ShotOutcome, PathClearRuleCountsWhatCouldStillBrakeTheImpactor) {
  TrackerCase c;
  ShotTracker tracker(c.ball, c.x, 0.001, false, 0.05, true);
  c.ball.force = {0, 0, 10};
  tracker.update(c.ball);
  c.ball.position = {0, 0, -0.0015};  // centre 0.5 mm short of the exit plane at z = -2 mm
  EXPECT_FALSE(tracker.may_clear(c.ball));
  c.ball.position = {0, 0, -0.0025};
  EXPECT_TRUE(tracker.may_clear(c.ball));
  c.ball.velocity = {0, 0, 1};  // backwards
  EXPECT_FALSE(tracker.may_clear(c.ball));
  c.ball.velocity = {0, 0, -10};
  RigidImpactor rough = c.ball;
  rough.friction = 0.1;  // a rough surface brakes it at its side: the rule is off
  EXPECT_FALSE(ShotTracker(rough, c.x, 0.001, false, 0.05, true).may_clear(c.ball));
  EXPECT_FALSE(ShotTracker(c.ball, c.x, 0.001, false, 0.05, false).may_clear(c.ball));

  const ShotTracker::PathRegion r = tracker.path_region(c.ball);
  EXPECT_NEAR(r.centre[2], -0.0015, 1e-15);  // the centre moved back by the clearance
  EXPECT_NEAR(r.radius, 0.006, 1e-15);
  EXPECT_EQ(r.speed, 10);
  // Nodes: ahead and slower; ahead and faster (then detached); behind the region; off the axis
  // by more than the radius and clearance; ahead at the region's rim.
  const double z[5] = {-0.004, -0.004, -0.001, -0.004, -0.002};
  const double x[5] = {0.002, 0.0, 0.0, 0.0061, 0.0059};
  const double vz[5] = {-3, -20, 0, 0, -10};
  VectorField y("y", 5), v("v", 5);
  ScalarField damage("damage", 5);
  auto hy = Kokkos::create_mirror_view(y);
  auto hv = Kokkos::create_mirror_view(v);
  auto hd = Kokkos::create_mirror_view(damage);
  for (int i = 0; i < 5; ++i) {
    hy(i, 0) = x[i];
    hy(i, 2) = z[i];
    hv(i, 2) = vz[i];
    hd(i) = i == 1 ? 1.0 : 0.5;
  }
  Kokkos::deep_copy(y, hy);
  Kokkos::deep_copy(v, hv);
  Kokkos::deep_copy(damage, hd);
  PathBlockers b = count_path_blockers(r, y, v, ScalarField(), 5);
  EXPECT_EQ(b.slower, 2);  // nodes 0 and 4 (as fast as it: not away from it)
  EXPECT_EQ(b.faster, 1);  // node 1
  b = count_path_blockers(r, y, v, damage, 5);
  EXPECT_EQ(b.slower, 2);
  EXPECT_EQ(b.faster, 0);                       // node 1 is a fragment flying away
  b = count_path_blockers(r, y, v, damage, 1);  // only node 0 owned
  EXPECT_EQ(b.slower, 1);

  PerforationRule rule = PerforationRule::None;
  EXPECT_EQ(tracker.decide(c.ball, false, false, &rule), Outcome::Undecided);
  EXPECT_EQ(tracker.decide(c.ball, false, true, &rule), Outcome::Perforation);
  EXPECT_EQ(rule, PerforationRule::PathClear);
  c.ball.position = {0, 0, -0.008};  // rear past the exit plane: that rule first
  EXPECT_EQ(tracker.decide(c.ball, false, true, &rule), Outcome::Perforation);
  EXPECT_EQ(rule, PerforationRule::RearPastFarFace);
}

/// Shots at `speeds` with residual velocities on v_r = 0.8 sqrt(v^2 - 300^2) above 300 m/s.
BallisticLimit lambert_jonas_shots(std::initializer_list<double> speeds) {
  BallisticLimit r;
  for (double v : speeds) {
    Shot s;
    s.impact_velocity = v;
    s.outcome = v > 300 ? Outcome::Perforation : Outcome::Rebound;
    s.residual_velocity = v > 300 ? 0.8 * std::sqrt(v * v - 300.0 * 300.0) : -5;
    r.shots.push_back(s);
  }
  return r;
}

TEST(BallisticLimit, LambertJonasFitRecoversItsCurve) {
  // Bracketed by a stop at 290 m/s.
  BallisticLimit r = lambert_jonas_shots({290.0, 310.0, 350.0, 420.0});
  r.highest_stopped = 290;
  r.lowest_perforated = 310;
  fit_lambert_jonas(r);
  ASSERT_TRUE(r.fitted);
  EXPECT_NEAR(r.fit_vbl, 300, 0.01);  // the fine search grid is 1.6e-4 m/s
  EXPECT_NEAR(r.fit_a, 0.8, 1e-3);
}

TEST(BallisticLimit, LambertJonasNeedsThreePerforatingShots) {
  BallisticLimit r = lambert_jonas_shots({290.0, 350.0, 420.0});
  r.highest_stopped = 290;
  r.lowest_perforated = 350;
  fit_lambert_jonas(r);
  EXPECT_FALSE(r.fitted);
  EXPECT_EQ(r.fit_vbl, 0);
}

TEST(BallisticLimit, MilStdMeanOfThePartialAndCompletePenetrationsWithinTheSpread) {
  std::vector<Shot> shots;
  auto add = [&](double v, Outcome o) {
    shots.emplace_back();
    shots.back().impact_velocity = v;
    shots.back().outcome = o;
  };
  add(100, Outcome::Rebound);
  add(104, Outcome::Embedded);
  add(108, Outcome::Perforation);
  add(106, Outcome::Rebound);
  add(112, Outcome::Perforation);
  add(130, Outcome::Perforation);
  add(200, Outcome::Missed);  // neither partial nor complete
  const MilStdEstimate two = mil_std_estimate(shots, 2, 10);
  ASSERT_TRUE(two.determined);  // 104, 106 and 108, 112: spread 8
  EXPECT_DOUBLE_EQ(two.v50, (104 + 106 + 108 + 112) / 4.0);
  EXPECT_DOUBLE_EQ(two.spread, 8);
  const MilStdEstimate three = mil_std_estimate(shots, 3, 10);
  EXPECT_FALSE(three.determined);  // 100 ... 130: spread 30
  EXPECT_DOUBLE_EQ(three.spread, 30);
  EXPECT_FALSE(mil_std_estimate(shots, 4, 100).determined);  // only three partials
}

}  // namespace
}  // namespace pdimpact
