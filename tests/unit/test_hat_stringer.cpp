// The hat stringer: its profile against closed-form lengths, and the lamina model on a skin
// with a co-cured hat (curved layers described in their own plane coordinates, the
// skin-stringer bondline):
// 1. The sampled profile: arc length = the sharp-cornered polyline's length less 2 R tan(a/2)
//    plus R a per corner (a the corner's turn); flanges at the base, crown at Height - T,
//    symmetric about the centre line.
// 2. The bondline holds one interply bond per flange node of the innermost layer (flange nodes
//    counted from the profile samples at z = 0).
// 3. The reference state is free of force (relative 1e-9 of a 1e-3 stretch's forces): curved
//    layers' interply bonds are measured from their reference pair frames.
// 4. Objectivity: a rigid rotation plus translation gives forces below 1e-8 of those of the
//    stretch.
// 5. Forces are the exact energy gradient (central differences, 1e-6 of the node's largest
//    force) at a node on a corner, on a web and on the bondline, under a 3-D deformation.
// 6. Damage figures keep the bondline apart: with every bond between skin and stringer broken
//    and the skin's first interface opened under the crown only, the disbond spans the panel's
//    length and the hat's width, the delamination only the opened strip; the crown's opened
//    interfaces over that strip add bonds but no projected area (their nodes, off the skin's
//    lattice, fall into the strip's cells).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "deck_text.hpp"
#include "lamina_test_support.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/geometry/hat_noodle.hpp"
#include "pdimpact/geometry/hat_profile.hpp"
#include "pdimpact/solver/lamina_damage.hpp"
#include "pdimpact/solver/lamina_forces.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

constexpr double kInch = 0.0254;

std::string skin_stringer_deck() {
  return list(
      "pdimpact",
      list("Discretization", param("Grid Spacing", "0.141 in") + param("Horizon", "2.015 dx")) +
          list("Materials", list("IM7", param("File", std::string(PDIMPACT_SOURCE_DIR) +
                                                          "/xml/materials/IM7_8552.xml"))) +
          list("Laminates",
               list("skin", param("Material", "IM7") + param("Layup", "[45/0/-45/90]s") +
                                param("Ply Thickness", "0.0216 in") +
                                param("Sublaminates", "8", "int")) +
                   // The paper's stringer plies in 4 sublaminates of 0.0216, 0.0288, 0.0144
                   // and 0.0216 in: node volumes differ across every interface.
                   list("hat", param("Material", "IM7") +
                                   param("Layup", "[45/-45/0/0/90/45/-45/90/0/0/-45/45]") +
                                   param("Ply Thickness", "0.0072 in") +
                                   param("Sublaminates", "4", "int"))) +
          list("Regions",
               list("skin", param("Shape", "Laminate") + param("Laminate", "skin") +
                                param("Length", "1.41 in") + param("Width", "3.102 in")) +
                   list("stringer",
                        param("Shape", "Hat Stringer") + param("Laminate", "hat") +
                            param("Center", "0 0 0.0864 in") + param("Length", "1.41 in") +
                            param("Width", "2.8 in") + param("Height", "0.7 in") +
                            param("Flange Width", "0.7 in") + param("Crown Width", "0.6 in") +
                            param("Corner Radius", "0.15 in"))) +
          list("Solver", param("Number of Steps", "1", "int")) +
          list("Output", param("Snapshots", "0", "int")));
}

HatDimensions test_hat() {
  HatDimensions h;
  h.width = 2.8 * kInch;
  h.height = 0.7 * kInch;
  h.flange_width = 0.7 * kInch;
  h.crown_width = 0.6 * kInch;
  h.corner_radius = 0.15 * kInch;
  h.thickness = 0.0864 * kInch;
  return h;
}

TEST(HatStringer, ProfileLengthAndShape) {
  const HatDimensions h = test_hat();
  const double dx = 0.01 * kInch;  // fine sampling: the arc length to within dx
  const auto samples = sample_hat_profile(h, dx);
  const double run = 0.5 * h.width - h.flange_width - 0.5 * h.crown_width;
  const double rise = h.height - h.thickness;
  const double web = std::hypot(run, rise), web_angle = std::atan2(rise, run);
  // Foot and crown corners both turn by the web angle.
  const double per_corner = h.corner_radius * (web_angle - 2 * std::tan(0.5 * web_angle));
  const double expected = 2 * h.flange_width + h.crown_width + 2 * web + 4 * per_corner;
  const double sampled = samples.size() * dx;
  EXPECT_NEAR(sampled, expected, dx);
  EXPECT_NEAR(samples.front().z, 0, 1e-12);
  EXPECT_NEAR(samples.front().y, -samples.back().y, 1e-12);
  double top = 0;
  for (const auto& p : samples) top = std::max(top, p.z);
  EXPECT_NEAR(top, rise, 1e-12);
  std::printf("profile: %zu samples, arc length %.6f in (closed form %.6f in)\n", samples.size(),
              sampled / kInch, expected / kInch);
  HatDimensions tight = h;
  tight.corner_radius = 2 * kInch;
  EXPECT_THROW(sample_hat_profile(tight, dx), std::invalid_argument);
}

// The noodle's wedge: the kite between the foot's sharp corner and the arc's centre, less the
// arc's sector, R^2 tan(theta/2) - R^2 theta/2 (theta the web's angle to the flange).
TEST(HatStringer, NoodleSectionIsTheWedgeUnderEachWebFoot) {
  const HatDimensions h = test_hat();
  const double run = 0.5 * h.width - h.flange_width - 0.5 * h.crown_width;
  const double theta = std::atan2(h.height - h.thickness, run);
  const double R = h.corner_radius;
  const double wedge = R * R * (std::tan(0.5 * theta) - 0.5 * theta);
  const NoodleSection coarse = sample_hat_noodle(h, 0.141 * kInch);
  EXPECT_NEAR(coarse.area, wedge, 2e-3 * wedge);
  ASSERT_EQ(coarse.points.size(), 2u);  // one node per foot, at the centroid
  const double foot = -0.5 * h.width + h.flange_width;
  const auto& c = coarse.points[0];
  EXPECT_NEAR(c[0], foot, R * std::tan(0.5 * theta));  // within the wedge's reach of the foot
  EXPECT_GT(c[1], 0);
  EXPECT_LT(c[1], coarse.height);
  EXPECT_EQ(coarse.points[1][0], -c[0]);
  EXPECT_EQ(coarse.points[1][1], c[1]);
  // A finer lattice: several points, all in the wedge (outside the arc, under the web line).
  const NoodleSection fine = sample_hat_noodle(h, 0.005 * kInch);
  EXPECT_GT(fine.points.size(), 20u);
  const double cy = foot - R * std::tan(0.5 * theta), cz = R;
  for (std::size_t k = 0; k < fine.points.size() / 2; ++k) {
    const auto& p = fine.points[k];
    EXPECT_GT(std::hypot(p[0] - cy, p[1] - cz), R);
    EXPECT_GT(std::cos(theta) * p[1] - std::sin(theta) * (p[0] - foot), 0);  // under the web
    EXPECT_GT(p[1], 0);
  }
  std::printf(
      "noodle wedge: %.6g in^2 (closed form %.6g in^2), centroid %.4f in off the foot, "
      "%.4f in up\n",
      coarse.area / (kInch * kInch), wedge / (kInch * kInch), (c[0] - foot) / kInch, c[1] / kInch);
  HatDimensions sharp = h;
  sharp.corner_radius = 0;
  EXPECT_THROW(sample_hat_noodle(sharp, 0.141 * kInch), std::invalid_argument);
}

struct Model {
  Simulation sim;
  Model() : sim(input::Deck::parse(skin_stringer_deck(), "hat.xml", *deck_schema())) {}
  template <class Map>
  void deform(Map map) {
    test::deform(sim, map);
  }
  double max_force() const { return test::max_lamina_force(sim); }
};

TEST(HatStringer, BondlineHasOneBondPerFlangeNode) {
  Model m;
  const auto samples = sample_hat_profile(test_hat(), 0.141 * kInch);
  int flange = 0;
  for (const auto& p : samples) flange += std::fabs(p.z) < 1e-12;
  EXPECT_GT(flange, 0);
  EXPECT_EQ(m.sim.lamina()->bondline_bonds, 10LL * flange);  // 10 nodes along x
}

TEST(HatStringer, ReferenceStateAndRigidMotionsGiveNoForce) {
  Model m;
  const double at_rest = m.max_force();
  m.deform([](std::array<double, 3> p) {
    p[0] *= 1 + 1e-3;
    return p;
  });
  const double reference = m.max_force();
  EXPECT_LT(at_rest / reference, 1e-9);
  const double angle = 0.5;
  const double axis[3] = {1 / std::sqrt(3.0), -1 / std::sqrt(3.0), 1 / std::sqrt(3.0)};
  m.deform([&](std::array<double, 3> p) { return test::rigidly_moved(p, axis, angle, 0.01); });
  const double rotated = m.max_force();
  std::printf("max force at rest %.3e, rotated %.3e, stretched %.3e\n", at_rest, rotated,
              reference);
  EXPECT_LT(rotated / reference, 1e-8);
}

TEST(HatStringer, ForcesAreTheEnergyGradient) {
  Model m;
  m.deform([](std::array<double, 3> p) {
    const double x = p[0] / 0.01, y = p[1] / 0.01;  // 1 cm units
    return std::array<double, 3>{
        p[0] * (1 + 2e-3 + 3e-4 * x * y) + 1e-3 * p[1] + 2e-2 * p[2] * (1 + 0.5 * x),
        p[1] * (1 - 1e-3) + 5e-4 * p[0] * x - 3e-2 * p[2] * (1 + 0.5 * y),
        p[2] * (1 + 4e-3) + 1e-3 * p[0] * (x - 0.5 * y) + 2e-4 * p[1] * y};
  });
  const auto& lam = *m.sim.lamina();
  auto y = m.sim.bond_data().y;
  const int n = m.sim.nodes().count;
  VectorField f("f", n);
  for (int pass = 0; pass < 2; ++pass) {
    compute_lamina_forces(lam, m.sim.nodes().x, y, m.sim.nodes().volume, f, n);
  }
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), m.sim.nodes().x);
  auto region = Kokkos::create_mirror_view_and_copy(HostSpace(), m.sim.nodes().region);
  auto layer = Kokkos::create_mirror_view_and_copy(HostSpace(), m.sim.nodes().layer);
  // Stringer nodes near x = 0: the innermost layer on the left flange's end (bondline), in
  // the left foot's corner, and a mid-layer node half-way up the left web.
  const double base = 0.0864 * kInch;
  auto find = [&](int want_layer, double want_y, double want_z) {
    int best = -1;
    double d2 = 1e300;
    for (int i = 0; i < n; ++i) {
      if (region(i) != 1 || layer(i) != want_layer) continue;
      const double r2 =
          hx(i, 0) * hx(i, 0) + std::pow(hx(i, 1) - want_y, 2) + std::pow(hx(i, 2) - want_z, 2);
      if (r2 < d2) {
        d2 = r2;
        best = i;
      }
    }
    return best;
  };
  const int bondline = find(3, -0.9 * kInch, base);
  const int corner = find(3, -0.7 * kInch, base + 0.05 * kInch);
  const int web = find(1, -0.55 * kInch, base + 0.35 * kInch);
  for (int node : {bondline, corner, web}) {
    test::expect_force_is_energy_gradient(lam, m.sim.nodes(), y, f, node);
  }
}

TEST(HatStringer, DamageFiguresKeepTheBondlineApartFromDelamination) {
  Model m;
  const LaminaModel& lam = *m.sim.lamina();
  const int n = m.sim.nodes().count;
  const double dx = 0.141 * kInch;
  auto region = Kokkos::create_mirror_view_and_copy(HostSpace(), m.sim.nodes().region);
  auto layer = Kokkos::create_mirror_view_and_copy(HostSpace(), m.sim.nodes().layer);
  auto hx = Kokkos::create_mirror_view_and_copy(HostSpace(), m.sim.nodes().x);
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), lam.bonds.offsets);
  auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), lam.bonds.neighbors);
  auto broken = Kokkos::create_mirror_view_and_copy(HostSpace(), lam.bonds.broken);
  // Region 0 is the skin, 1 the stringer. Break every bond between them (the bondline), the
  // skin's interface between layers 0 and 1 under the crown (|y| < 0.3 in), and the crown's
  // interfaces over the middle of that strip (|y| < 0.2 in: its nodes, off the skin's lattice,
  // project into the strip's cells).
  std::int64_t strip = 0, crown = 0;  // interface bonds broken, each counted once
  for (int i = 0; i < n; ++i) {
    for (auto b = offsets(i); b < offsets(i + 1); ++b) {
      const int j = neighbors(b);
      const bool across = region(i) != region(j);
      const bool under_crown = region(i) == 0 && region(j) == 0 && layer(i) + layer(j) == 1 &&
                               std::fabs(hx(i, 1)) < 0.3 * kInch;
      const bool in_crown = region(i) == 1 && region(j) == 1 && layer(j) == layer(i) + 1 &&
                            std::fabs(hx(i, 1)) < 0.2 * kInch && std::fabs(hx(j, 1)) < 0.2 * kInch;
      const bool in_crown_mirror = region(i) == 1 && region(j) == 1 && layer(i) == layer(j) + 1 &&
                                   std::fabs(hx(i, 1)) < 0.2 * kInch &&
                                   std::fabs(hx(j, 1)) < 0.2 * kInch;
      broken(b) = across || under_crown || in_crown || in_crown_mirror;
      strip += under_crown && layer(i) == 0;
      crown += in_crown;
    }
  }
  Kokkos::deep_copy(lam.bonds.broken, broken);
  ASSERT_GT(strip, 0);
  ASSERT_GT(crown, 0);
  const LaminaDamageSummary s = summarize_lamina_damage(lam, m.sim.nodes().x, n, dx);
  EXPECT_EQ(s.bondline_bonds, lam.bondline_bonds);
  EXPECT_EQ(s.interply_bonds, strip + crown);
  EXPECT_EQ(s.fiber_bonds + s.matrix_bonds, 0);
  EXPECT_NEAR(s.disbonded_area, static_cast<double>(lam.bondline_bonds) * dx * dx, 1e-15);
  EXPECT_NEAR(s.projected_delaminated_area, static_cast<double>(strip) * dx * dx, 1e-15);
  // Along x the panel's 10 nodes (1.41 in); across, the flanges' outer edges are the hat's
  // width apart (2.8 in), to within a node's cell.
  EXPECT_NEAR(s.disbond_extent[0], 1.41 * kInch, 1e-12);
  EXPECT_NEAR(s.disbond_extent[1], 2.8 * kInch, dx);
  EXPECT_NEAR(s.delamination_extent[0], 1.41 * kInch, 1e-12);
  EXPECT_LE(s.delamination_extent[1], 0.6 * kInch + dx);
  EXPECT_NEAR(s.damage_extent[1], s.disbond_extent[1], 1e-12);
  std::printf(
      "bondline %lld bonds broken, disbond %.3f x %.3f in; delamination %lld bonds, "
      "%.3f x %.3f in\n",
      static_cast<long long>(s.bondline_bonds), s.disbond_extent[0] / kInch,
      s.disbond_extent[1] / kInch, static_cast<long long>(s.interply_bonds),
      s.delamination_extent[0] / kInch, s.delamination_extent[1] / kInch);

  // Per node: where a node has a bondline bond its disbond is 1; the flange's own interfaces
  // are intact, so no flange node is delaminated.
  const FamilyDamage d{ScalarField("fiber", n), ScalarField("matrix", n),
                       ScalarField("delamination", n), ScalarField("disbond", n)};
  compute_lamina_damage(lam, d, n);
  auto disbond = Kokkos::create_mirror_view_and_copy(HostSpace(), d.disbond);
  auto delamination = Kokkos::create_mirror_view_and_copy(HostSpace(), d.delamination);
  int flange_nodes = 0;  // one bondline bond each
  for (int i = 0; i < n; ++i) {
    bool across = false;
    for (auto b = offsets(i); b < offsets(i + 1); ++b) across |= region(neighbors(b)) != region(i);
    EXPECT_EQ(disbond(i), across ? 1.0 : 0.0) << "node " << i;
    if (across) {
      flange_nodes += region(i) == 1;
      if (region(i) == 1) {
        EXPECT_EQ(delamination(i), 0.0) << "node " << i;
      }
    }
  }
  EXPECT_EQ(flange_nodes, lam.bondline_bonds);
}

}  // namespace
}  // namespace pdimpact
