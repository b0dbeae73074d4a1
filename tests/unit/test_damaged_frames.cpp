// Layer frames stay objective when a node's intact in-layer bonds no longer span its plane
// (layer_frame.hpp): a laminate block whose matrix bonds have all failed keeps only collinear
// fibre bonds at every node.
// 1. Turned rigidly by 5, 30 and 90 degrees about x and about y, it stores an interply shear
//    energy below 1e-12 of the energy of a 1e-3 stretch, and no interply bond breaks. (With a
//    fixed fallback frame, the layer normal stays on z while the layers turn: a 30 degree turn
//    shears each interface by about tan 30 and breaks its pairs.)
// 2. The forces of the damaged block are still the exact energy gradient.
// 3. A free plate spinning at 2000 rad/s about x, whose matrix bonds all break at the first step
//    (failure strains 1e-6): after 0.26 ms its interply pair vectors have turned with its layers
//    (angle between the mean pair vector and the mean layer normal below 0.5 degree, against
//    the ~30 degree turn).
// 4. Frames folded towards flat are gated (layer_frame::gate): with the layers squeezed across
//    to 0.2 of their width the frames' quality is about 0.38, inside the gate's ramp, and the
//    forces (interply shear and control dominating: in-layer moduli 1e-3 of the real ones) are
//    still the exact energy gradient; squeezed to 0.05 (quality 0.1, the gate closed) the
//    block stores no interply shear energy however its layers slide.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "deck_text.hpp"
#include "lamina_test_support.hpp"
#include "pdimpact/driver/simulation.hpp"
#include "pdimpact/solver/lamina_forces.hpp"
#include "pdimpact/solver/layer_frame.hpp"

namespace pdimpact {
namespace {

using test::list;
using test::param;

constexpr double kPi = 3.14159265358979323846;

/// The block: a free 1.41 in square [0/90]2s plate in 4 sublaminates.
test::LaminateDeck block_deck(const std::string& material_extra, const std::string& extra,
                              const std::string& solver) {
  test::LaminateDeck d;
  d.layup = "[0/90]2s";
  d.ply_thickness = "0.0072 in";
  d.sublaminates = 4;
  d.length = d.width = "1.41 in";
  d.material = material_extra;
  d.extra = extra;
  d.solver = solver;
  return d;
}

/// Marks every matrix bond broken.
void break_matrix_bonds(const LaminaModel& m) {
  auto family = Kokkos::create_mirror_view_and_copy(HostSpace(), m.family);
  auto broken = Kokkos::create_mirror_view_and_copy(HostSpace(), m.bonds.broken);
  for (std::size_t b = 0; b < family.extent(0); ++b) {
    if (family(b) == kMatrixBond) broken(b) = 1;
  }
  Kokkos::deep_copy(m.bonds.broken, broken);
}

std::int64_t broken_of_family(const LaminaModel& m, std::uint8_t f) {
  auto family = Kokkos::create_mirror_view_and_copy(HostSpace(), m.family);
  auto broken = Kokkos::create_mirror_view_and_copy(HostSpace(), m.bonds.broken);
  std::int64_t count = 0;
  for (std::size_t b = 0; b < family.extent(0); ++b) count += family(b) == f && broken(b);
  return count;
}

double energy(const Simulation& sim) {
  VectorField f("f", sim.nodes().count);  // the forces' pass 1 and 2 also decide breakage
  compute_lamina_forces(*sim.lamina(), sim.nodes().x, sim.bond_data().y, sim.nodes().volume, f,
                        sim.nodes().count);
  return lamina_strain_energy(*sim.lamina(), sim.nodes().x, sim.bond_data().y, sim.nodes().volume,
                              sim.nodes().count);
}

TEST(DamagedFrames, RigidRotationOfBlockWithoutMatrixBonds) {
  Simulation sim(block_deck("", "", param("Number of Steps", "1", "int")).deck());
  const LaminaModel& m = *sim.lamina();
  break_matrix_bonds(m);
  test::deform(sim, [](std::array<double, 3> p) {
    p[0] *= 1 + 1e-3;
    p[1] *= 1 + 1e-3;
    return p;
  });
  const double stretch = energy(sim);
  ASSERT_GT(stretch, 0);
  const std::int64_t interply_before = broken_of_family(m, kInterplyBond);
  ASSERT_EQ(interply_before, 0);
  for (const double axis_x : {1.0, 0.0}) {
    const double axis[3] = {axis_x, 1 - axis_x, 0};
    for (const double degrees : {5.0, 30.0, 90.0}) {
      test::deform(sim, [&](std::array<double, 3> p) {
        return test::rigidly_moved(p, axis, degrees * kPi / 180, 0.003);
      });
      const double turned = energy(sim);
      std::printf("about %s, %g deg: energy / stretch energy %.3e, broken interply bonds %lld\n",
                  axis_x > 0 ? "x" : "y", degrees, turned / stretch,
                  static_cast<long long>(broken_of_family(m, kInterplyBond)));
      EXPECT_LT(turned / stretch, 1e-12) << degrees << " deg about " << (axis_x > 0 ? "x" : "y");
      EXPECT_EQ(broken_of_family(m, kInterplyBond), 0);
    }
  }
}

TEST(DamagedFrames, ForcesOfBlockWithoutMatrixBondsAreTheEnergyGradient) {
  Simulation sim(block_deck("", "", param("Number of Steps", "1", "int")).deck());
  const LaminaModel& m = *sim.lamina();
  break_matrix_bonds(m);
  const double c = std::cos(0.5), s = std::sin(0.5);
  test::deform(sim, [&](std::array<double, 3> p) {
    const double x = p[0] / 0.01, y = p[1] / 0.01;
    const std::array<double, 3> q = {p[0] * (1 + 1e-3 + 2e-4 * x * y) + 1e-3 * p[2],
                                     p[1] * (1 - 5e-4) + 3e-4 * p[0] * x - 2e-3 * p[2] * (1 + y),
                                     p[2] * (1 + 2e-3) + 1e-3 * p[0] * (x - y)};
    return std::array<double, 3>{q[0], c * q[1] - s * q[2], s * q[1] + c * q[2]};
  });
  VectorField f("f", sim.nodes().count);
  for (int pass = 0; pass < 2; ++pass) {  // as in test_lamina_model: breakage settles first
    compute_lamina_forces(m, sim.nodes().x, sim.bond_data().y, sim.nodes().volume, f,
                          sim.nodes().count);
  }
  ASSERT_EQ(broken_of_family(m, kInterplyBond), 0);
  const int count = sim.nodes().count;
  for (int node : {count / 2 + 5, count / 3, 0}) {
    test::expect_force_is_energy_gradient(m, sim.nodes(), sim.bond_data().y, f, node);
  }
}

/// Mean over the interply pairs of the pair vector / |pair vector|, and the layers' normal from
/// the nodes' positions: the cross product of the mean current vectors of the in-layer bonds
/// along reference x and along reference y (independent of the frames under test).
void pair_and_layer_directions(const Simulation& sim, double pair[3], double normal[3]) {
  const LaminaModel& m = *sim.lamina();
  auto y = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.bond_data().y);
  auto offsets = Kokkos::create_mirror_view_and_copy(HostSpace(), m.bonds.offsets);
  auto begin = Kokkos::create_mirror_view_and_copy(HostSpace(), m.interply_begin);
  auto neighbors = Kokkos::create_mirror_view_and_copy(HostSpace(), m.bonds.neighbors);
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
  const double dx = sim.grid_spacing();
  double along_x[3] = {0, 0, 0}, along_y[3] = {0, 0, 0};
  for (int d = 0; d < 3; ++d) pair[d] = 0;
  for (int i = 0; i < sim.nodes().count; ++i) {
    for (auto b = offsets(i); b < offsets(i + 1); ++b) {
      const int j = neighbors(b);
      double v[3], xi[3], r = 0;
      for (int d = 0; d < 3; ++d) {
        v[d] = y(j, d) - y(i, d);
        xi[d] = x(j, d) - x(i, d);
        r += v[d] * v[d];
      }
      if (b >= begin(i)) {
        if (xi[2] < 0) continue;  // each pair once, from below
        for (int d = 0; d < 3; ++d) pair[d] += v[d] / std::sqrt(r);
      } else if (std::fabs(xi[0] - dx) < 1e-9 && std::fabs(xi[1]) < 1e-9) {
        for (int d = 0; d < 3; ++d) along_x[d] += v[d];
      } else if (std::fabs(xi[1] - dx) < 1e-9 && std::fabs(xi[0]) < 1e-9) {
        for (int d = 0; d < 3; ++d) along_y[d] += v[d];
      }
    }
  }
  normal[0] = along_x[1] * along_y[2] - along_x[2] * along_y[1];
  normal[1] = along_x[2] * along_y[0] - along_x[0] * along_y[2];
  normal[2] = along_x[0] * along_y[1] - along_x[1] * along_y[0];
  for (double* a : {pair, normal}) {
    const double r = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    for (int d = 0; d < 3; ++d) a[d] /= r;
  }
}

TEST(DamagedFrames, SpinningPlateWithBrokenMatrixKeepsItsInterfaces) {
  const std::string weak = param("Matrix Tension Failure Strain", "1e-6", "double") +
                           param("Matrix Compression Failure Strain", "-1e-6", "double") +
                           param("Matrix Shear Failure Strain", "1e-6", "double");
  const std::string spin =
      list("Node Sets", list("all", param("Shape", "All"))) +
      list("Boundary Conditions",
           list("spin", param("Type", "Initial Velocity") + param("Node Set", "all") +
                            param("Velocity Gradient", "20 0 0 0 20 -2000 0 2000 0 1/s")));
  Simulation sim(block_deck(weak, spin, param("End Time", "0.26 ms")).deck());
  while (sim.step_count() < sim.total_steps()) sim.step();
  const LaminaModel& m = *sim.lamina();
  std::int64_t matrix = 0;
  {
    auto family = Kokkos::create_mirror_view_and_copy(HostSpace(), m.family);
    for (std::size_t b = 0; b < family.extent(0); ++b) matrix += family(b) == kMatrixBond;
  }
  EXPECT_EQ(broken_of_family(m, kMatrixBond), matrix);
  EXPECT_EQ(broken_of_family(m, kInterplyBond), 0);
  double pair[3], normal[3];
  pair_and_layer_directions(sim, pair, normal);
  const double turned = std::acos(normal[2]) * 180 / kPi;
  const double off =
      std::acos(std::fmin(1.0, pair[0] * normal[0] + pair[1] * normal[1] + pair[2] * normal[2])) *
      180 / kPi;
  std::printf("layers turned %.2f deg; pair vector (%.4f, %.4f, %.4f), %.4f deg off the normal\n",
              turned, pair[0], pair[1], pair[2], off);
  EXPECT_GT(turned, 20.0);
  EXPECT_LT(off, 0.5);
}

/// A block whose in-layer moduli are 1e-3 of IM7/8552's (the interply shear and the control
/// keep theirs) and which nothing breaks.
Simulation soft_unbreakable_block() {
  const std::string soft =
      param("E11", "0.02205 Msi") + param("E22", "0.001355 Msi") + param("G12", "0.00068 Msi") +
      param("E33", "0.001355 Msi") + param("Fiber Tension Failure Strain", "10", "double") +
      param("Fiber Compression Failure Strain", "-0.999", "double") +
      param("Matrix Tension Failure Strain", "10", "double") +
      param("Matrix Compression Failure Strain", "-0.999", "double") +
      param("Matrix Shear Failure Strain", "10", "double") +
      param("Mode I Toughness", "1e9 in-lbf/in^2") + param("Mode II Toughness", "1e9 in-lbf/in^2");
  return Simulation(block_deck(soft, "", param("Number of Steps", "1", "int")).deck());
}

/// Squeezes the layers across (y) to `width` of their width, slides them along x by `slide` z
/// and waves them transversely, so that pairs shear and the control has residuals.
void squeeze(const Simulation& sim, double width, double slide) {
  test::deform(sim, [&](std::array<double, 3> p) {
    return std::array<double, 3>{p[0] + slide * p[2], width * p[1],
                                 p[2] + 2e-4 * std::sin(p[0] / 0.004) * std::cos(p[1] / 0.005)};
  });
}

/// The lowest and highest gate over the nodes with frames.
std::array<double, 2> gate_range(const LaminaModel& m) {
  auto layer = Kokkos::create_mirror_view_and_copy(HostSpace(), m.layer);
  std::array<double, 2> range = {1, 0};
  for (std::size_t i = 0; i < layer.extent(0); ++i) {
    if (!(layer(i, layer_frame::kInvC) > 0)) continue;
    double slope;
    const double g = layer_frame::gate(layer_frame::quality(&layer(i, 0)), slope);
    range = {std::min(range[0], g), std::max(range[1], g)};
  }
  return range;
}

TEST(DamagedFrames, FoldingFramesAreGatedWithExactForces) {
  Simulation sim = soft_unbreakable_block();
  const LaminaModel& m = *sim.lamina();
  squeeze(sim, 0.2, 0.05);
  VectorField f("f", sim.nodes().count);
  compute_lamina_forces(m, sim.nodes().x, sim.bond_data().y, sim.nodes().volume, f,
                        sim.nodes().count);
  ASSERT_EQ(broken_of_family(m, kInterplyBond) + broken_of_family(m, kFiberBond) +
                broken_of_family(m, kMatrixBond),
            0);
  const auto range = gate_range(m);
  std::printf("gates %.4f to %.4f\n", range[0], range[1]);
  EXPECT_GT(range[0], 0.05);
  EXPECT_LT(range[1], 0.95);
  const int count = sim.nodes().count;
  for (int node : {count / 2 + 5, count / 3, 0}) {
    test::expect_force_is_energy_gradient(m, sim.nodes(), sim.bond_data().y, f, node);
  }
}

TEST(DamagedFrames, FramesFoldedFlatCarryNoShear) {
  Simulation sim = soft_unbreakable_block();
  squeeze(sim, 0.05, 0);
  const double still = energy(sim);
  EXPECT_EQ(gate_range(*sim.lamina())[1], 0);
  squeeze(sim, 0.05, 0.05);  // the interfaces slide by 5 % of the thickness
  const double slid = energy(sim);
  std::printf("energy squeezed %.6e J, and slid %.6e J\n", still, slid);
  // Sliding only stretches the interply pairs (their normal response), by (1 + 0.05^2)^1/2:
  // 1e-3 of the squeezed energy at most (measured with the gate open: 2x the energy).
  EXPECT_NEAR(slid / still, 1, 1e-3);
}

}  // namespace
}  // namespace pdimpact
