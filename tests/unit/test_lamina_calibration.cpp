// Lamina bond-constant calibration on the discrete family (issue 3, in progress).
//
// 1. The effective stiffness equals the energy of a homogeneous strain summed bond by bond here,
//    independently of the library's tensor assembly (in-layer bonds, dilatation term, the two
//    vertical interply bonds with their normal and layer-frame shear responses).
// 2. At the paper's spacing (0.141 in in plane, 0.0216 in per sublaminate, horizon 2.015 dx) the
//    calibration reproduces E11, E22, nu12, G12, E33, G13 and G23 of IM7/8552 (Table 1) to
//    round-off, for 0, 90 and +-45 degree layers, with positive bond micromoduli and a positive
//    definite stiffness. The dilatation constant k comes out negative: it is what lowers C12
//    below the bond-only value C66 (nu12 = 0.356 is below the 1/3 of a bond-only layer).
//    nu13 = nu23 = 0 is the model form (C13 = C23 = 0), reported, not fitted.
// 3. A fibre angle with no lattice bond along it (30 degrees) is refused with a reason.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "pdimpact/core/units.hpp"
#include "pdimpact/material/lamina_calibration.hpp"

namespace pdimpact::lamina_model {
namespace {

const double kMsi = units::parse_scalar("1 Msi", units::kPressure);
const double kInch = 0.0254;
constexpr double kPi = 3.14159265358979323846;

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
  const BondConstants k{5.0, 1.0, 0.7, 0.9, 2.0, 1.5, 1.1};
  const double e[3][3] = {{1e-3, 2e-4, -1e-4}, {2e-4, -5e-4, 3e-4}, {-1e-4, 3e-4, 7e-4}};
  const double voigt[6] = {e[0][0], e[1][1], e[2][2], 2 * e[1][2], 2 * e[0][2], 2 * e[0][1]};
  const Matrix6 c = effective_stiffness(g, k);
  double w_tensor = 0;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) w_tensor += 0.5 * voigt[i] * c[i][j] * voigt[j];

  // Bond by bond: W = 1/2 sum_b w_b V with w_b = c_b eps_b^2 |xi| / 2, plus k theta^2 / 2.
  const double cf = std::cos(g.fiber_angle), sf = std::sin(g.fiber_angle);
  const double volume = g.in_plane_spacing * g.in_plane_spacing * g.layer_spacing;
  double w = 0, theta = 0, m = 0;
  for (int b = -3; b <= 3; ++b)
    for (int a = -3; a <= 3; ++a) {
      const double xi[2] = {cf * a + sf * b, -sf * a + cf * b};  // fibre frame, dx = 1
      const double r = std::hypot(xi[0], xi[1]);
      if (r == 0 || r > g.horizon) continue;
      double strain = 0;
      for (int p = 0; p < 2; ++p)
        for (int q = 0; q < 2; ++q) strain += xi[p] * e[p][q] * xi[q] / (r * r);
      const double n1 = xi[0] / r;
      const double micro = std::fabs(xi[1]) < 1e-9 ? k.fiber : k.matrix0 + k.matrix2 * n1 * n1;
      w += 0.5 * 0.5 * micro * strain * strain * r * volume;
      theta += 2 * r * (strain * r) * volume;
      m += r * r * volume;
    }
  theta /= m;
  w += 0.5 * k.dilatation * theta * theta;
  // Up and down bonds: normal strain e33; in the layer-attached frame (which turns with the
  // layer's in-plane lines, here by e31 and e32) the tangential stretches are the engineering
  // shears 2 e13 and 2 e23.
  const double dz = g.layer_spacing;
  for (int side = 0; side < 2; ++side) {
    const double wn = 0.5 * k.normal * e[2][2] * e[2][2] * dz;
    const double ws =
        0.5 * (k.shear13 * 4 * e[0][2] * e[0][2] + k.shear23 * 4 * e[1][2] * e[1][2]) * dz;
    w += 0.5 * (wn + ws) * volume;
  }
  EXPECT_NEAR(w_tensor / w, 1.0, 1e-12);
}

TEST(LaminaCalibration, PaperSpacingMatchesTheLamina) {
  for (double degrees : {0.0, 45.0, 90.0, -45.0}) {
    const FamilyGeometry g{0.141 * kInch, 0.0216 * kInch, 2.015 * 0.141 * kInch,
                           degrees * kPi / 180};
    const Calibration c = calibrate(g, im7());
    ASSERT_TRUE(c.solved && c.positive && c.definite) << degrees << ": " << c.note;
    const auto& a = c.achieved;
    const auto& t = c.target;
    for (double ratio : {a.E11 / t.E11, a.E22 / t.E22, a.nu12 / t.nu12, a.G12 / t.G12,
                         a.E33 / t.E33, a.G13 / t.G13, a.G23 / t.G23}) {
      EXPECT_NEAR(ratio, 1.0, 1e-9) << degrees;
    }
    EXPECT_EQ(a.nu13, 0.0);  // model form: no through-thickness Poisson coupling
    std::printf("%+.0f deg: C_f %.4g, m0 %.4g, m2 %.4g, k %.4g Pa, c_n %.4g, c_s13 %.4g\n", degrees,
                c.constants.fiber, c.constants.matrix0, c.constants.matrix2, c.constants.dilatation,
                c.constants.normal, c.constants.shear13);
  }
}

TEST(LaminaCalibration, OffLatticeFibreAngleIsRefused) {
  const FamilyGeometry g{0.141 * kInch, 0.0216 * kInch, 2.015 * 0.141 * kInch, 30 * kPi / 180};
  const Calibration c = calibrate(g, im7());
  EXPECT_FALSE(c.solved);
  EXPECT_NE(c.note.find("Lattice Angle must be a multiple of 45 degrees"), std::string::npos)
      << c.note;
}

}  // namespace
}  // namespace pdimpact::lamina_model
