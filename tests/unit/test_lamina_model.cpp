// The lamina bond model's kernels on a laminate plate at the paper's spacing:
// 1. Consistency with the calibration: under a small homogeneous strain (all six components) an
//    interior node stores 1/2 E:C:E with C the calibrated effective stiffness of its layer
//    (relative 1e-4: the softening and finite-strain terms are O(1e-5) at these strains; measured
//    1e-7). Stacks of one angle: where adjacent layers differ, an interply bond's shear
//    micromoduli are the mean of its two ends' (a 0/90 interface is 0.09 % stiffer in shear).
//    Also fibres at 30 and -60 degrees on a lattice turned by 30 degrees (Lattice Angle).
// 2. Objectivity: a 30 degree rigid rotation plus translation gives forces below 1e-8 of those
//    of a 1e-3 stretch.
// 3. Linear momentum of a free, spinning, expanding laminate is conserved to round-off.
// 4. Homogeneous smearing (each sublaminate the layup's mix of angles): an interior node under
//    an in-plane strain stores 1/2 e.(A/T).e with A from classical lamination theory of the
//    real plies (an independent route: laminate.cpp's ply sums), relative 1e-4 as in 1; its
//    bonds along one ply's fibre are stored as a fibre and a matrix bond; forces stay the
//    energy gradient and a rigid motion gives none.
// 5. The energy balance with breakage: a free plate torn apart in its plane by an initial
//    velocity field (6000/s along x, -2000/s along y) breaks fibre and matrix bonds; kinetic +
//    strain + breakage dissipation (+ viscous, with the rate term) stays the initial kinetic
//    energy within 2e-3 (velocity Verlet's own error at these rates is ~5e-4 without breakage;
//    breakage is counted as velocity Verlet loses it, see account_breakage; measured 1.6e-4 and
//    -3e-5), while the breakage part is over 20 % of it, so that leaving it out fails. (The
//    control's energy that leaves with broken bonds, pass 4, is small here; it shows on
//    impacts: cli_impact_outcomes_laminate.) Its
//    layers thrown apart (30,000/s through the thickness) break every interply pair within 3 or
//    4 steps, where velocity Verlet's own energy identity is off by O(dt^2 dF^2 / m): within
//    2e-2 (measured 7e-3; counting the cohesive law's damage at the step's separation gave
//    +16 %). (Slow opening and sliding, against the supports' work: cli_delamination_mode_I/II.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <utility>

#include "deck_text.hpp"
#include "lamina_test_support.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/material/laminate.hpp"
#include "pdimpact/solver/lamina_forces.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

constexpr double kPi = 3.14159265358979323846;

std::string laminate_deck(const std::string& layup, const std::string& extra = "",
                          const std::string& lattice_angle = "0",
                          const std::string& smearing = "By Angle") {
  return list(
      "pdimpact",
      list("Discretization", param("Grid Spacing", "0.141 in") + param("Horizon", "2.015 dx")) +
          list("Materials", list("IM7", param("File", std::string(PDIMPACT_SOURCE_DIR) +
                                                          "/xml/materials/IM7_8552.xml"))) +
          list("Laminates",
               list("stack", param("Material", "IM7") + param("Layup", layup) +
                                 param("Ply Thickness", "0.0216 in") +
                                 param("Sublaminates", "8", "int") + param("Smearing", smearing))) +
          list("Regions", list("panel", param("Shape", "Laminate") + param("Laminate", "stack") +
                                            param("Length", "2.82 in") + param("Width", "2.82 in") +
                                            param("Lattice Angle", lattice_angle, "double"))) +
          extra + list("Solver", param("Number of Steps", "200", "int")) +
          list("Output", param("Snapshots", "0", "int")));
}

using test::deform;

/// Deck lists giving every node the velocity v0 + G x.
std::string initial_velocity(const std::string& velocity, const std::string& gradient) {
  return list("Node Sets", list("all", param("Shape", "All"))) +
         list(
             "Boundary Conditions",
             list("field", param("Type", "Initial Velocity") + param("Node Set", "all") +
                               param("Velocity", velocity) + param("Velocity Gradient", gradient)));
}

/// Index of the node nearest the plate's centre in node layer `layer`.
int centre_node(const Simulation& sim, int layer) {
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
  auto l = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().layer);
  int best = -1;
  double d2 = 1e300;
  for (int i = 0; i < sim.nodes().count; ++i) {
    const double r2 = x(i, 0) * x(i, 0) + x(i, 1) * x(i, 1);
    if (l(i) == layer && r2 < d2) {
      d2 = r2;
      best = i;
    }
  }
  return best;
}

TEST(LaminaModel, InteriorEnergyMatchesCalibratedStiffness) {
  // The last two: fibres at 30 and -60 degrees on a lattice turned by 30 (Lattice Angle).
  const std::pair<const char*, double> cases[] = {{"[0]8", 0},   {"[45]8", 0},  {"[90]8", 0},
                                                  {"[-45]8", 0}, {"[30]8", 30}, {"[-60]8", 30}};
  for (const auto& [layup, lattice_deg] : cases) {
    Simulation sim(input::Deck::parse(laminate_deck(layup, "", std::to_string(lattice_deg)),
                                      "laminate.xml", *deck_schema()));
    const int node = centre_node(sim, 3);
    const double e[3][3] = {
        {2e-7, 1e-7, -0.5e-7}, {1e-7, -1.5e-7, 0.8e-7}, {-0.5e-7, 0.8e-7, 1e-7}};
    deform(sim, [&](std::array<double, 3> p) {
      std::array<double, 3> q = p;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) q[a] += e[a][b] * p[b];
      return q;
    });
    ScalarField w("w", sim.nodes().count);
    compute_lamina_energy_density(*sim.lamina(), sim.nodes().x, sim.bond_data().y,
                                  sim.nodes().volume, w, sim.nodes().count);
    auto hw = Kokkos::create_mirror_view_and_copy(HostSpace(), w);
    // The node's layer geometry and calibrated constants.
    const auto& report = sim.lamina()->calibrations;
    auto angle = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().fiber_angle);
    const lamina_model::Calibration* cal = nullptr;
    // Layers of one angle share one calibration; find the one whose layer has this angle.
    auto layer_of = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().layer);
    for (const auto& r : report) {
      for (int i = 0; i < sim.nodes().count; ++i) {
        if (layer_of(i) == r.layer && std::fabs(angle(i) - angle(node)) < 1e-12)
          cal = &r.calibration;
        if (layer_of(i) == r.layer) break;
      }
    }
    ASSERT_NE(cal, nullptr);
    const lamina_model::FamilyGeometry g{0.141 * 0.0254, 0.0216 * 0.0254, 2.015 * 0.141 * 0.0254,
                                         angle(node) - lattice_deg * kPi / 180};
    // Strain in the fibre frame: rotate the in-plane axes by the fibre angle.
    const double c = std::cos(angle(node)), s = std::sin(angle(node));
    const double rot[3][3] = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
    double ef[3][3] = {};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int p = 0; p < 3; ++p)
          for (int q = 0; q < 3; ++q) ef[a][b] += rot[a][p] * e[p][q] * rot[b][q];
    const double v[6] = {ef[0][0], ef[1][1], ef[2][2], 2 * ef[1][2], 2 * ef[0][2], 2 * ef[0][1]};
    const auto stiffness = lamina_model::effective_stiffness(g, cal->constants);
    double expected = 0;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) expected += 0.5 * v[a] * stiffness[a][b] * v[b];
    EXPECT_NEAR(hw(node) / expected, 1.0, 1e-4) << layup;
    std::printf("%s: W / (E:C:E/2) = %.7f\n", layup, hw(node) / expected);
  }
}

TEST(LaminaModel, HomogeneousSublaminatesHaveTheLayupsInPlaneStiffness) {
  for (const char* layup : {"[45/0/-45/90]s", "[0/0/45/90]s"}) {
    Simulation sim(input::Deck::parse(laminate_deck(layup, "", "0", "Homogeneous"), "laminate.xml",
                                      *deck_schema()));
    const int node = centre_node(sim, 3);
    const double e[3] = {2e-7, -1.5e-7, 1.6e-7};  // e_xx, e_yy, gamma_xy
    deform(sim, [&](std::array<double, 3> p) {
      return std::array<double, 3>{p[0] + e[0] * p[0] + 0.5 * e[2] * p[1],
                                   p[1] + e[1] * p[1] + 0.5 * e[2] * p[0], p[2]};
    });
    ScalarField w("w", sim.nodes().count);
    compute_lamina_energy_density(*sim.lamina(), sim.nodes().x, sim.bond_data().y,
                                  sim.nodes().volume, w, sim.nodes().count);
    auto hw = Kokkos::create_mirror_view_and_copy(HostSpace(), w);
    const laminate::LaminaElastic im7{22.05e6 * 6894.757, 1.355e6 * 6894.757, 0.356,
                                      0.68e6 * 6894.757};
    const auto clt = laminate::laminate_stiffness(laminate::parse_layup(layup, 1e-4), im7);
    double expected = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) expected += 0.5 * e[a] * clt.A[a][b] / clt.thickness * e[b];
    EXPECT_NEAR(hw(node) / expected, 1.0, 1e-4) << layup;
    std::printf("%s homogeneous: W / (e.(A/T).e/2) = %.7f\n", layup, hw(node) / expected);

    // The interior node's 12 in-layer neighbours each lie along a fibre of the QI mix: a fibre
    // and a matrix bond each.
    const auto& lam = *sim.lamina();
    auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), lam.bonds.offsets);
    auto begin = Kokkos::create_mirror_view_and_copy(HostSpace(), lam.interply_begin);
    auto family = Kokkos::create_mirror_view_and_copy(HostSpace(), lam.family);
    int fibre = 0, matrix = 0;
    for (auto b = offsets(node); b < begin(node); ++b) (family(b) == kFiberBond ? fibre : matrix)++;
    std::printf("  interior node: %d fibre and %d matrix bonds, %d interply\n", fibre, matrix,
                static_cast<int>(offsets(node + 1) - begin(node)));
    if (std::string(layup) == "[45/0/-45/90]s") {
      EXPECT_EQ(fibre, 12);
      EXPECT_EQ(matrix, 12);
    }
  }
}

TEST(LaminaModel, HomogeneousSublaminatesAreObjectiveWithExactForces) {
  Simulation sim(input::Deck::parse(laminate_deck("[0/0/45/90]s", "", "0", "Homogeneous"),
                                    "laminate.xml", *deck_schema()));
  deform(sim, [](std::array<double, 3> p) {
    p[0] *= 1 + 1e-3;
    return p;
  });
  const double reference = test::max_lamina_force(sim);
  const double axis[3] = {1 / std::sqrt(3.0), -1 / std::sqrt(3.0), 1 / std::sqrt(3.0)};
  deform(sim, [&](std::array<double, 3> p) { return test::rigidly_moved(p, axis, 0.5, 0.01); });
  EXPECT_LT(test::max_lamina_force(sim) / reference, 1e-8);
  deform(sim, [&](std::array<double, 3> p) {
    const double x = p[0] / 0.01, y = p[1] / 0.01;  // 1 cm units
    return std::array<double, 3>{p[0] * (1 + 2e-3 + 3e-4 * x * y) + 2e-2 * p[2] * (1 + 0.5 * x),
                                 p[1] * (1 - 1e-3) + 5e-4 * p[0] * x - 3e-2 * p[2],
                                 p[2] * (1 + 4e-3) + 1e-3 * p[0] * (x - 0.5 * y)};
  });
  VectorField f("f", sim.nodes().count);
  for (int pass = 0; pass < 2; ++pass) {  // as in ForcesAreTheEnergyGradient
    compute_lamina_forces(*sim.lamina(), sim.nodes().x, sim.bond_data().y, sim.nodes().volume, f,
                          sim.nodes().count);
  }
  for (int node : {centre_node(sim, 3), centre_node(sim, 0), 0}) {
    test::expect_force_is_energy_gradient(*sim.lamina(), sim.nodes(), sim.bond_data().y, f, node);
  }
}

TEST(LaminaModel, EnergyBalanceClosesWithBreakage) {
  struct Case {
    const char* gradient;
    const char* rate;
    double tolerance;
  };
  const Case cases[] = {{"6000 0 0  0 -2000 0  0 0 0 1/s", "0 s", 2e-3},  // torn in its plane
                        {"6000 0 0  0 -2000 0  0 0 0 1/s", "0.05 us", 2e-3},
                        {"0 0 0  0 0 0  0 0 30000 1/s", "0 s", 2e-2}};  // layers thrown apart
  for (const auto& [gradient, rate, tolerance] : cases) {
    const std::string deck =
        laminate_deck("[0/0/45/90]s", initial_velocity("0 0 0 m/s", gradient), "0", "Homogeneous");
    Simulation sim(input::Deck::parse(deck, "laminate.xml", *deck_schema())
                       .with_value("Materials/IM7/Rate Time", rate, *deck_schema()));
    const double initial = sim.kinetic_energy() + sim.strain_energy();
    for (int s = 0; s < 200; ++s) sim.step();
    const double breakage = sim.breakage_dissipation();
    const double total =
        sim.kinetic_energy() + sim.strain_energy() + breakage + sim.viscous_dissipation();
    std::printf(
        "velocity gradient %s, rate time %s: initial %.6g J, broken bonds %lld, breakage %.4g J "
        "(%.1f %%), viscous %.4g J, balance error %.2e\n",
        gradient, rate, initial, static_cast<long long>(sim.broken_bonds()), breakage,
        100 * breakage / initial, sim.viscous_dissipation(), total / initial - 1);
    EXPECT_GT(breakage, 0.2 * initial) << gradient << " " << rate;
    EXPECT_NEAR(total / initial, 1.0, tolerance) << gradient << " " << rate;
  }
}

TEST(LaminaModel, RigidRotationGivesNoForce) {
  Simulation sim(
      input::Deck::parse(laminate_deck("[45/0/-45/90]s"), "laminate.xml", *deck_schema()));
  auto max_force = [&] { return test::max_lamina_force(sim); };
  deform(sim, [](std::array<double, 3> p) {
    p[0] *= 1 + 1e-3;
    return p;
  });
  const double reference = max_force();
  const double angle = kPi / 6;
  const double axis[3] = {1 / std::sqrt(3.0), -1 / std::sqrt(3.0), 1 / std::sqrt(3.0)};
  deform(sim, [&](std::array<double, 3> p) { return test::rigidly_moved(p, axis, angle, 0.01); });
  EXPECT_LT(max_force() / reference, 1e-8);
}

TEST(LaminaModel, MomentumOfFreeLaminate) {
  const std::string kick = initial_velocity("1 -2 3 m/s", "50 -400 30  400 -20 10  5 60 80 1/s");
  Simulation sim(
      input::Deck::parse(laminate_deck("[45/0/-45/90]s", kick), "laminate.xml", *deck_schema()));
  const auto p0 = sim.linear_momentum();
  double scale = 0;
  for (double c : p0) scale += std::fabs(c);
  for (int s = 0; s < 200; ++s) sim.step();
  const auto p1 = sim.linear_momentum();
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(p1[d], p0[d], 1e-12 * scale) << d;
}

TEST(LaminaModel, ForcesAreTheEnergyGradient) {
  // Central differences of the total strain energy against the kernel's force, for each
  // direction, at an interior node, a node of the top layer and a node on the plate's edge of a
  // stack under a non-uniform 3-D deformation: in-plane stretch and shear (fibre and matrix
  // bonds with softening, the dilatation term), through-thickness shear and bending (interply
  // normal and shear responses, the frames' own derivatives) and a finite rotation. Tolerance
  // 1e-6 of the largest force component at the node (the difference step is 1e-9 m; measured
  // 1e-7). The frame forces show at the edge node, where the frame stress does not cancel over
  // the family: leaving them out puts its z force 25 % off.
  Simulation sim(
      input::Deck::parse(laminate_deck("[90/45/0/-45]s"), "laminate.xml", *deck_schema()));
  const double c = std::cos(0.4), s = std::sin(0.4);
  deform(sim, [&](std::array<double, 3> p) {
    const double x = p[0] / 0.01, y = p[1] / 0.01;  // 1 cm units
    std::array<double, 3> q = {
        p[0] * (1 + 2e-3 + 3e-4 * x * y) + 1e-3 * p[1] + 2e-2 * p[2] * (1 + 0.5 * x),
        p[1] * (1 - 1e-3) + 5e-4 * p[0] * x - 3e-2 * p[2] * (1 + 0.5 * y),
        p[2] * (1 + 4e-3) + 1e-3 * p[0] * (x - 0.5 * y) + 2e-4 * p[1]};
    return std::array<double, 3>{c * q[0] - s * q[2], q[1], s * q[0] + c * q[2]};
  });
  const auto& lam = *sim.lamina();
  auto y = sim.bond_data().y;
  VectorField f("f", sim.nodes().count);
  // Twice: bonds strained past their limits break in the first call (after its first pass
  // has counted them), so the second sees the same bonds as the energy.
  for (int pass = 0; pass < 2; ++pass) {
    compute_lamina_forces(lam, sim.nodes().x, y, sim.nodes().volume, f, sim.nodes().count);
  }
  const int interior = centre_node(sim, 3), top = centre_node(sim, 0);
  const int edge = 0;  // the lattice's first node: a corner of the bottom layer
  for (int node : {interior, top, edge}) {
    test::expect_force_is_energy_gradient(lam, sim.nodes(), y, f, node);
  }
}

}  // namespace
}  // namespace pdimpact
