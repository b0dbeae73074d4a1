// Decks that mix PMB and laminate regions (material/mixed_model.hpp): a bar of a unidirectional
// laminate and a PMB plate in series, stretched statically. In series both parts carry the same
// force, so each part's strain is the force times that part's compliance; the compliances come
// from bars made wholly of one material with the same geometry, clamps and measuring windows
// (so that the lattice's surface and end effects cancel). The closed form is that of two springs
// in series: eps_laminate / eps_PMB = E_PMB / E_laminate, here about 1/3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "deck_text.hpp"
#include "lamina_test_support.hpp"
#include "pdimpact/driver/simulation.hpp"

namespace pdimpact::test {
namespace {

constexpr double kInch = 0.0254;
constexpr double kSpacing = 0.141 * kInch;
constexpr int kPartLength = 12;  // spacings along x in each half

enum class Bar { Series, Laminate, Pmb };

/// The bar from x = -12 to +12 spacings, 3 spacings wide, 8 layers of 0.0216 in: the left half
/// a [0] laminate of IM7/8552 (fibres along the bar), the right half a PMB plate with K = 10 GPa
/// (or both halves of one of them).
std::string bar_deck(Bar bar) {
  // A laminate region's in-layer bonds stay inside it, so a homogeneous bar is one region.
  auto laminate = [&](const std::string& name, double x, int spacings) {
    return list(name, param("Shape", "Laminate") + param("Laminate", "ud") +
                          param("Center", std::to_string(x) + " 0 0 in") +
                          param("Length", std::to_string(spacings * 0.141) + " in") +
                          param("Width", "0.423 in"));
  };
  auto plate = [&](const std::string& name, double x, int spacings) {
    return list(name, param("Shape", "Plate") + param("Material", "solid") +
                          param("Center", std::to_string(x) + " 0 0 in") +
                          param("Length", std::to_string(spacings * 0.141) + " in") +
                          param("Width", "0.423 in") + param("Thickness", "0.1728 in") +
                          param("Layers", "8", "int"));
  };
  const double half = kPartLength * 0.141 / 2;
  const std::string regions =
      bar == Bar::Series ? laminate("left", -half, kPartLength) + plate("right", half, kPartLength)
      : bar == Bar::Laminate ? laminate("bar", 0, 2 * kPartLength)
                             : plate("bar", 0, 2 * kPartLength);
  return list(
      "pdimpact",
      list("Discretization", param("Grid Spacing", "0.141 in") + param("Horizon", "2.015 dx")) +
          list("Materials",
               list("IM7", param("File", std::string(PDIMPACT_SOURCE_DIR) +
                                             "/xml/materials/IM7_8552.xml")) +
                   list("solid", param("Model", "PMB") + param("Density", "2000 kg/m^3") +
                                     param("Bulk Modulus", "10 GPa"))) +
          list("Laminates", list("ud", param("Material", "IM7") + param("Layup", "[0]8") +
                                           param("Ply Thickness", "0.0216 in") +
                                           param("Sublaminates", "8", "int"))) +
          list("Regions", regions) + list("Solver", param("Number of Steps", "1", "int")) +
          list("Output", param("Snapshots", "0", "int")));
}

/// Forces of bond model k alone (every model: all of them, as the time loop adds them) at the
/// current positions y, through the BondModel interface [N/m^3].
VectorField model_forces(const Simulation& sim, int k = -1) {
  const int n = sim.nodes().count;
  VectorField f("f", n);
  const Halo halo;
  const BondModelInput in{sim.nodes().x, sim.bond_data().y, VectorField(), sim.nodes().volume, n,
                          &halo};
  const auto& models = sim.bond_models();
  for (std::size_t m = 0; m < models.size(); ++m) {
    if (k < 0 || static_cast<int>(m) == k) models[m]->compute_forces(in, f, k < 0 && m > 0);
  }
  return f;
}

/// Nodal forces F_i = f_i V_i of every bond model at the current positions y.
std::vector<double> nodal_forces(const Simulation& sim) {
  const int n = sim.nodes().count;
  auto h = Kokkos::create_mirror_view_and_copy(HostSpace(), model_forces(sim));
  auto v = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().volume);
  std::vector<double> out(3 * n);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) out[3 * i + d] = h(i, d) * v(i);
  }
  return out;
}

struct Stretched {
  double force = 0;                          // the right clamp's reaction along x [N]
  double strain_left = 0, strain_right = 0;  // du_x/dx in each half's measuring window
};

/// Holds the two end slabs (2 spacings each; the right one moved by `stretch` x the bar's
/// length along x) and solves for the static displacements of the rest by conjugate gradients,
/// the stiffness applied by central differences of the forces (the strains are 1e-4, so the
/// response is linear to far below the tolerance).
Stretched stretch_statically(Bar bar, double stretch) {
  const Simulation sim(input::Deck::parse(bar_deck(bar), "bar.xml", *deck_schema()));
  const int n = sim.nodes().count;
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
  const double end = kPartLength * kSpacing, clamp = end - 2 * kSpacing;
  std::vector<int> held(n, 0);  // -1 left clamp, +1 right clamp
  for (int i = 0; i < n; ++i) held[i] = x(i, 0) < -clamp ? -1 : x(i, 0) > clamp ? 1 : 0;
  const double pull = stretch * 2 * end;
  std::vector<double> u(3 * n, 0.0);
  for (int i = 0; i < n; ++i) u[3 * i] = held[i] > 0 ? pull : held[i] < 0 ? 0.0 : pull / 2;
  auto forces_at = [&](const std::vector<double>& disp) {
    auto y = Kokkos::create_mirror_view(sim.bond_data().y);
    for (int i = 0; i < n; ++i) {
      for (int d = 0; d < 3; ++d) y(i, d) = x(i, d) + disp[3 * i + d];
    }
    Kokkos::deep_copy(sim.bond_data().y, y);
    std::vector<double> F = nodal_forces(sim);
    for (int i = 0; i < n; ++i) {
      if (held[i]) F[3 * i] = F[3 * i + 1] = F[3 * i + 2] = 0;
    }
    return F;
  };
  auto dot = [](const std::vector<double>& a, const std::vector<double>& b) {
    double s = 0;
    for (std::size_t k = 0; k < a.size(); ++k) s += a[k] * b[k];
    return s;
  };
  // K p = -(F(u + h p) - F(u - h p)) / 2h on the free components.
  auto apply = [&](const std::vector<double>& p) {
    double largest = 0;
    for (double c : p) largest = std::max(largest, std::fabs(c));
    const double h = 1e-3 * pull / largest;
    std::vector<double> up = u, um = u;
    for (std::size_t k = 0; k < u.size(); ++k) {
      up[k] += h * p[k];
      um[k] -= h * p[k];
    }
    const std::vector<double> fp = forces_at(up), fm = forces_at(um);
    std::vector<double> kp(u.size());
    for (std::size_t k = 0; k < u.size(); ++k) kp[k] = -(fp[k] - fm[k]) / (2 * h);
    return kp;
  };
  std::vector<double> r = forces_at(u), p = r;
  const double r0 = std::sqrt(dot(r, r));
  double rr = dot(r, r);
  for (int it = 0; it < 4000 && std::sqrt(rr) > 1e-9 * r0; ++it) {
    const std::vector<double> kp = apply(p);
    const double alpha = rr / dot(p, kp);
    for (std::size_t k = 0; k < u.size(); ++k) {
      u[k] += alpha * p[k];
      r[k] -= alpha * kp[k];
    }
    const double next = dot(r, r);
    for (std::size_t k = 0; k < u.size(); ++k) p[k] = r[k] + next / rr * p[k];
    rr = next;
  }
  EXPECT_LT(std::sqrt(rr), 1e-6 * r0) << "the static solve did not converge";

  // The reaction of the right clamp, and the strain as the least-squares slope of u_x against x
  // over each half's window: 2 spacings clear of the clamp and 3 of the interface.
  forces_at(u);
  const std::vector<double> F = nodal_forces(sim);
  Stretched s;
  for (int i = 0; i < n; ++i) {
    if (held[i] > 0) s.force -= F[3 * i];
  }
  auto slope = [&](double from, double to) {
    double sx = 0, su = 0, sxx = 0, sxu = 0, count = 0;
    for (int i = 0; i < n; ++i) {
      if (x(i, 0) < from || x(i, 0) > to) continue;
      sx += x(i, 0);
      su += u[3 * i];
      sxx += x(i, 0) * x(i, 0);
      sxu += x(i, 0) * u[3 * i];
      ++count;
    }
    return (count * sxu - sx * su) / (count * sxx - sx * sx);
  };
  s.strain_left = slope(-clamp + 2 * kSpacing, -3 * kSpacing);
  s.strain_right = slope(3 * kSpacing, clamp - 2 * kSpacing);
  return s;
}

TEST(MixedDeck, LaminateAndPmbBarsInSeriesSplitTheStrainByTheirStiffness) {
  constexpr double kStretch = 1e-4;
  const Stretched laminate = stretch_statically(Bar::Laminate, kStretch);
  const Stretched pmb = stretch_statically(Bar::Pmb, kStretch);
  const Stretched series = stretch_statically(Bar::Series, kStretch);
  // Each homogeneous bar strains uniformly; its compliance per window is strain / force.
  const double c_lam = 0.5 * (laminate.strain_left + laminate.strain_right) / laminate.force;
  const double c_pmb = 0.5 * (pmb.strain_left + pmb.strain_right) / pmb.force;
  std::printf("laminate bar: F %.4g N, strains %.5g %.5g; PMB bar: F %.4g N, strains %.5g %.5g\n",
              laminate.force, laminate.strain_left, laminate.strain_right, pmb.force,
              pmb.strain_left, pmb.strain_right);
  std::printf(
      "series bar: F %.4g N, strains %.5g (laminate) %.5g (PMB), ratio %.4f, "
      "stiffness ratio %.4f\n",
      series.force, series.strain_left, series.strain_right,
      series.strain_left / series.strain_right, c_lam / c_pmb);
  ASSERT_GT(c_pmb / c_lam, 2.0) << "the test needs a contrast between the two materials";
  EXPECT_NEAR(series.strain_left / series.strain_right, c_lam / c_pmb, 0.02 * c_lam / c_pmb);
  EXPECT_NEAR(series.strain_left, series.force * c_lam, 0.02 * series.force * c_lam);
  EXPECT_NEAR(series.strain_right, series.force * c_pmb, 0.02 * series.force * c_pmb);
  // The bar as a whole: each half has half its homogeneous bar's compliance, so the force is
  // 2 / (1/F_lam + 1/F_PMB), but for the interface zone, where laminate nodes lose in-layer
  // bonds (a lamina surface) and gain the interface's PMB bonds: it stays within 5 %.
  const double springs = 2 / (1 / laminate.force + 1 / pmb.force);
  std::printf("series bar force %.4g N, springs in series %.4g N\n", series.force, springs);
  EXPECT_NEAR(series.force, springs, 0.05 * springs);
}

// Each bond model's force is the gradient of its own strain energy, through the BondModel
// interface: in the series bar under a smooth non-uniform deformation (strains up to 6e-4,
// below every failure strain), at the laminate node and the PMB node nearest the interface
// (both carry bonds of both models) and at a node in each half's middle, each direction, the
// model's force density against -dE_model/dy / V_i by central differences (step 1e-9 m), to
// 1e-6 of the node's largest force component (the lamina kernels' own test tolerance).
TEST(MixedDeck, EachBondModelsForceIsTheGradientOfItsEnergy) {
  const Simulation sim(input::Deck::parse(bar_deck(Bar::Series), "bar.xml", *deck_schema()));
  ASSERT_EQ(sim.bond_models().size(), 2u);
  const int n = sim.nodes().count;
  const double length = 2 * kPartLength * kSpacing;
  deform(sim, [&](const std::array<double, 3>& p) {
    const double s = p[0] / length;
    return std::array<double, 3>{p[0] + 3e-4 * length * s * s, p[1] + 2e-4 * p[1] * s,
                                 p[2] + 1e-4 * p[2] * (1 + s)};
  });
  auto x = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().x);
  auto layer = Kokkos::create_mirror_view_and_copy(HostSpace(), sim.nodes().layer);
  // Nodes on the bar's axis (|y| smallest) and mid-thickness, nearest to x = target in a half.
  auto node_near = [&](double target, bool laminate) {
    int best = -1;
    double best_d = 1e300;
    for (int i = 0; i < n; ++i) {
      if ((layer(i) >= 0) != laminate) continue;
      const double d = std::fabs(x(i, 0) - target) + std::fabs(x(i, 1)) + std::fabs(x(i, 2));
      if (d < best_d) best_d = d, best = i;
    }
    return best;
  };
  const int nodes[] = {node_near(0, true), node_near(0, false),
                       node_near(-0.5 * kPartLength * kSpacing, true),
                       node_near(0.5 * kPartLength * kSpacing, false)};
  const Halo halo;
  for (int k = 0; k < 2; ++k) {
    const BondModel& model = *sim.bond_models()[k];
    const VectorField f = model_forces(sim, k);
    auto hf = Kokkos::create_mirror_view_and_copy(HostSpace(), f);
    const VectorField y = sim.bond_data().y;
    auto energy = [&] {
      const BondModelInput in{sim.nodes().x, y, VectorField(), sim.nodes().volume, n, &halo};
      return model.strain_energy(in);
    };
    for (int node : nodes) {
      ASSERT_GE(node, 0);
      const double largest =
          std::max({std::fabs(hf(node, 0)), std::fabs(hf(node, 1)), std::fabs(hf(node, 2))});
      if (largest == 0) continue;  // a PMB node has no lamina bonds
      std::printf("model %d, node %d (layer %d):\n", k, node, layer(node));
      expect_force_is_gradient_of(energy, sim.nodes().volume, y, f, node);
    }
  }
}

}  // namespace
}  // namespace pdimpact::test
