// Lamina bond-constant calibration on the discrete family (issue 3, in progress).
//
// 1. The effective stiffness equals the energy of a homogeneous strain summed bond by bond here,
//    independently of the library's tensor assembly.
// 2. On layers as thick as the in-plane spacing, the calibration matches E11, E22, nu12, G12,
//    E33 and G13 of IM7/8552 (Table 1) to 1e-9 with positive micromoduli.
// 3. At the paper's spacing (dz / dx = 0.0216 / 0.141 = 0.153) it cannot: central interply
//    bonds that give G13 are so flat that they add about (dx/dz)^2 = 43 times as much in-plane
//    stiffness, so the in-plane constants go negative. A shear-type interply response is needed;
//    the test pins this finding down.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "pdimpact/core/units.hpp"
#include "pdimpact/material/lamina_calibration.hpp"

namespace pdimpact::lamina_model {
namespace {

const double kMsi = units::parse_scalar("1 Msi", units::kPressure);
const double kInch = 0.0254;

LaminaMaterial im7() {
  LaminaMaterial m;
  m.E11 = 22.05 * kMsi;
  m.E22 = m.E33 = 1.355 * kMsi;
  m.nu12 = m.nu13 = 0.356;
  m.nu23 = 0.5;
  m.G12 = m.G13 = 0.68 * kMsi;
  m.G23 = m.E22 / (2 * (1 + m.nu23));
  return m;
}

TEST(LaminaCalibration, StiffnessIsTheFamilyEnergy) {
  const FamilyGeometry g{1.0, 0.4, 2.015, 0.3};
  const BondConstants k{5.0, 1.0, 0.7, 0.9, 2.0, 1.5};
  // A homogeneous strain (tensor) and its Voigt form with engineering shears.
  const double e[3][3] = {{1e-3, 2e-4, -1e-4}, {2e-4, -5e-4, 3e-4}, {-1e-4, 3e-4, 7e-4}};
  const double voigt[6] = {e[0][0], e[1][1], e[2][2], 2 * e[1][2], 2 * e[0][2], 2 * e[0][1]};
  const Matrix6 c = effective_stiffness(g, k);
  double w_tensor = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) w_tensor += 0.5 * voigt[i] * c[i][j] * voigt[j];

  // Bond by bond: W = sum_b c_b eps_b^2 |xi| V / 4 + k theta^2 / 2.
  const double cf = std::cos(g.fiber_angle), sf = std::sin(g.fiber_angle);
  double w = 0, theta = 0, m = 0;
  for (int layer = -1; layer <= 1; ++layer)
    for (int b = -3; b <= 3; ++b)
      for (int a = -3; a <= 3; ++a) {
        const double xi[3] = {cf * a + sf * b, -sf * a + cf * b, layer * g.layer_spacing};
        const double r = std::sqrt(xi[0] * xi[0] + xi[1] * xi[1] + xi[2] * xi[2]);
        if (r == 0 || r > g.horizon) continue;
        double strain = 0;
        for (int p = 0; p < 3; ++p)
          for (int q = 0; q < 3; ++q) strain += xi[p] * e[p][q] * xi[q] / (r * r);
        const double n1 = xi[0] / r, n3 = xi[2] / r;
        const bool in_layer = layer == 0;
        const double micro = !in_layer                 ? k.interply0 + k.interply2 * n3 * n3
                             : std::fabs(xi[1]) < 1e-9 ? k.fiber
                                                       : k.matrix0 + k.matrix2 * n1 * n1;
        const double volume = g.in_plane_spacing * g.in_plane_spacing * g.layer_spacing;
        w += 0.25 * micro * strain * strain * r * volume;
        if (in_layer) {
          theta += 2 * r * (strain * r) * volume;
          m += r * r * volume;
        }
      }
  theta /= m;
  w += 0.5 * k.dilatation * theta * theta;
  EXPECT_NEAR(w_tensor / w, 1.0, 1e-12);
}

TEST(LaminaCalibration, CubicLayersMatchSixConstants) {
  for (double angle : {0.0, 0.7853981633974483}) {
    const FamilyGeometry g{0.141 * kInch, 0.141 * kInch, 2.015 * 0.141 * kInch, angle};
    const Calibration c = calibrate(g, im7());
    EXPECT_TRUE(c.converged && c.positive && c.definite) << c.note;
    const auto& a = c.achieved;
    const auto& t = c.target;
    for (double ratio : {a.E11 / t.E11, a.E22 / t.E22, a.nu12 / t.nu12, a.G12 / t.G12,
                         a.E33 / t.E33, a.G13 / t.G13}) {
      EXPECT_NEAR(ratio, 1.0, 1e-9);
    }
    // What the model form leaves: C13 = C55 fixes nu13, and the square lattice G23.
    std::printf("angle %.0f deg: nu13 %.3f of target, nu23 %.3f, G23 %.3f\n", angle * 57.29578,
                a.nu13 / t.nu13, a.nu23 / t.nu23, a.G23 / t.G23);
  }
}

TEST(LaminaCalibration, PaperSpacingNeedsShearInterplyBonds) {
  const FamilyGeometry g{0.141 * kInch, 0.0216 * kInch, 2.015 * 0.141 * kInch, 0.0};
  const Calibration c = calibrate(g, im7());
  EXPECT_FALSE(c.positive) << "central interply bonds now suffice: revisit the model note";
}

}  // namespace
}  // namespace pdimpact::lamina_model
