// Classical lamination theory against closed forms, and smearing into sublaminates.
//
// Closed forms: a unidirectional laminate has the lamina's constants; a quasi-isotropic laminate
// has A/h = (U1, U4, U5) from the Tsai-Pagano invariants U1 = (3Q11 + 3Q22 + 2Q12 + 4Q66)/8,
// U4 = (Q11 + Q22 + 6Q12 - 4Q66)/8, U5 = (Q11 + Q22 - 2Q12 + 4Q66)/8, hence
// E = (U1^2 - U4^2)/U1 and G = U5 = E / (2 (1 + nu)); one ply has D = Q t^3/12.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pdimpact/core/units.hpp"
#include "pdimpact/material/laminate.hpp"

namespace pdimpact::laminate {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kMsi = units::parse_scalar("1 Msi", units::kPressure);
const LaminaElastic kIM7{22.05 * kMsi, 1.355 * kMsi, 0.356, 0.68 * kMsi};  // paper, Table 1
const double kPly = 0.0072 * 0.0254;

TEST(Laminate, UnidirectionalHasLaminaConstants) {
  const auto c = in_plane_constants(laminate_stiffness(parse_layup("[0]8", kPly), kIM7));
  EXPECT_NEAR(c.Ex / kIM7.E11, 1, 1e-12);
  EXPECT_NEAR(c.Ey / kIM7.E22, 1, 1e-12);
  EXPECT_NEAR(c.nuxy / kIM7.nu12, 1, 1e-12);
  EXPECT_NEAR(c.Gxy / kIM7.G12, 1, 1e-12);
  const auto t = in_plane_constants(laminate_stiffness(parse_layup("[90]4", kPly), kIM7));
  EXPECT_NEAR(t.Ex / kIM7.E22, 1, 1e-12);
}

TEST(Laminate, QuasiIsotropicSkinMatchesInvariants) {
  const auto plies = parse_layup("[45/0/-45/90]3s", kPly);
  ASSERT_EQ(plies.size(), 24u);
  const Stiffness s = laminate_stiffness(plies, kIM7);
  EXPECT_NEAR(s.thickness, 0.1728 * 0.0254, 1e-15);
  const Matrix3 q = reduced_stiffness(kIM7);
  const double u1 = (3 * q[0][0] + 3 * q[1][1] + 2 * q[0][1] + 4 * q[2][2]) / 8;
  const double u4 = (q[0][0] + q[1][1] + 6 * q[0][1] - 4 * q[2][2]) / 8;
  const double u5 = (q[0][0] + q[1][1] - 2 * q[0][1] + 4 * q[2][2]) / 8;
  const double h = s.thickness;
  EXPECT_NEAR(s.A[0][0] / (u1 * h), 1, 1e-12);
  EXPECT_NEAR(s.A[1][1] / (u1 * h), 1, 1e-12);
  EXPECT_NEAR(s.A[0][1] / (u4 * h), 1, 1e-12);
  EXPECT_NEAR(s.A[2][2] / (u5 * h), 1, 1e-12);
  EXPECT_NEAR(s.A[0][2] / (u1 * h), 0, 1e-12);
  for (const auto& row : s.B) {
    for (double b : row) EXPECT_NEAR(b / (u1 * h * h), 0, 1e-12);  // symmetric: B = 0
  }
  const auto c = in_plane_constants(s);
  EXPECT_NEAR(c.Ex / ((u1 * u1 - u4 * u4) / u1), 1, 1e-12);
  EXPECT_NEAR(c.Ey / c.Ex, 1, 1e-12);
  EXPECT_NEAR(c.Gxy / (c.Ex / (2 * (1 + c.nuxy))), 1, 1e-12);
  std::printf("skin [45/0/-45/90]3s: Ex = Ey = %.4f Msi, Gxy = %.4f Msi, nuxy = %.4f\n",
              c.Ex / kMsi, c.Gxy / kMsi, c.nuxy);
}

TEST(Laminate, OnePlyBendingStiffness) {
  const Stiffness s = laminate_stiffness({{30 * kPi / 180, kPly}}, kIM7);
  const Matrix3 qb = rotated_stiffness(reduced_stiffness(kIM7), 30 * kPi / 180);
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      EXPECT_NEAR(s.D[a][b], qb[a][b] * kPly * kPly * kPly / 12,
                  1e-12 * kIM7.E11 * kPly * kPly * kPly);
    }
  }
}

TEST(Laminate, SmearedSkinKeepsAAndSymmetry) {
  const auto plies = parse_layup("[45/0/-45/90]3s", kPly);
  const auto smeared = smear(plies, 8);
  ASSERT_EQ(smeared.size(), 8u);
  const double expected[8] = {45, 0, -45, 90, 90, -45, 0, 45};
  for (int k = 0; k < 8; ++k) {
    EXPECT_NEAR(smeared[k].angle * 180 / kPi, expected[k], 1e-9);
    EXPECT_NEAR(smeared[k].thickness, 3 * kPly, 1e-15);
  }
  const Stiffness truth = laminate_stiffness(plies, kIM7);
  const Stiffness s = laminate_stiffness(smeared, kIM7);
  EXPECT_LT(relative_difference(s.A, truth.A), 1e-14);
  double max_b = 0, max_a = 0;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      max_b = std::max(max_b, std::fabs(s.B[a][b]));
      max_a = std::max(max_a, std::fabs(truth.A[a][b]));
    }
  }
  EXPECT_LT(max_b / (max_a * truth.thickness), 1e-14);  // still symmetric
  // The regrouped stack is [45_3/0_3/-45_3/90_3]s: its D, from that layup written out.
  const Stiffness blocked =
      laminate_stiffness(parse_layup("[45/45/45/0/0/0/-45/-45/-45/90/90/90]s", kPly), kIM7);
  EXPECT_LT(relative_difference(s.D, blocked.D), 1e-12);
  std::printf("skin smeared to 8: A mismatch %.1e, D mismatch %.3f (max |dD| / max |D|)\n",
              relative_difference(s.A, truth.A), relative_difference(s.D, truth.D));
}

TEST(Laminate, StringerLayupSharesAndSmearing) {
  // A 12-ply 33/50/17 layup (4 x 0, 3 x 45, 3 x -45, 2 x 90).
  const auto plies = parse_layup("[45/-45/0/0/90/45/-45/90/0/0/-45/45]", kPly);
  ASSERT_EQ(plies.size(), 12u);
  const auto smeared = smear(plies, 8);
  ASSERT_EQ(smeared.size(), 8u);
  double total = 0;
  for (const auto& p : smeared) total += p.thickness;
  EXPECT_NEAR(total, 12 * kPly, 1e-15);
  const Stiffness truth = laminate_stiffness(plies, kIM7);
  EXPECT_LT(relative_difference(laminate_stiffness(smeared, kIM7).A, truth.A), 1e-14);
  const auto c = in_plane_constants(truth);
  std::printf("stringer: Ex = %.4f Msi, Ey = %.4f Msi, Gxy = %.4f Msi, nuxy = %.4f\n", c.Ex / kMsi,
              c.Ey / kMsi, c.Gxy / kMsi, c.nuxy);
}

TEST(Laminate, HomogeneousSmearingKeepsTheMixOfAngles) {
  // The stringer's 12 plies into 8 equal sublaminates of 1.5 plies, each with the layup's
  // shares: 0 deg 4/12, 45 and -45 3/12, 90 2/12. The shares' stiffness sum_k w_k Qbar_k T is
  // the plies' A (a second route: a sum over angles, not plies), and D = T^2/12 A.
  const auto plies = parse_layup("[45/-45/0/0/90/45/-45/90/0/0/-45/45]", kPly);
  const auto shares = angle_shares(plies);
  ASSERT_EQ(shares.size(), 4u);
  const double expected[4][2] = {{45, 3 / 12.0}, {-45, 3 / 12.0}, {0, 4 / 12.0}, {90, 2 / 12.0}};
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(shares[k].angle * 180 / kPi, expected[k][0], 1e-9);
    EXPECT_NEAR(shares[k].fraction, expected[k][1], 1e-15);
  }
  const auto smeared = smear_homogeneous(plies, 8);
  ASSERT_EQ(smeared.size(), 8u);
  for (const auto& p : smeared) EXPECT_NEAR(p.thickness, 1.5 * kPly, 1e-15);
  const Stiffness truth = laminate_stiffness(plies, kIM7);
  Matrix3 mix{};
  for (const auto& share : shares) {
    const Matrix3 qb = rotated_stiffness(reduced_stiffness(kIM7), share.angle);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) mix[a][b] += share.fraction * qb[a][b] * truth.thickness;
  }
  EXPECT_LT(relative_difference(mix, truth.A), 1e-14);
  const Stiffness h = homogeneous_stiffness(truth);
  const double t2 = truth.thickness * truth.thickness;
  EXPECT_NEAR(h.D[0][0], truth.A[0][0] * t2 / 12, 1e-14 * h.D[0][0]);
  EXPECT_NEAR(h.D[0][2], truth.A[0][2] * t2 / 12, 1e-14 * h.D[0][0]);
  EXPECT_THROW(smear_homogeneous(plies, 0), std::invalid_argument);
  const Stiffness skin = laminate_stiffness(parse_layup("[45/0/-45/90]3s", kPly), kIM7);
  std::printf(
      "skin: D mismatch of T^2/12 A %.4f, of the by-angle smearing %.4f\n",
      relative_difference(homogeneous_stiffness(skin).D, skin.D),
      relative_difference(
          laminate_stiffness(smear(parse_layup("[45/0/-45/90]3s", kPly), 8), kIM7).D, skin.D));
}

TEST(Laminate, LayupNotation) {
  EXPECT_EQ(parse_layup("[0/90]s", kPly).size(), 4u);
  const auto pm = parse_layup("[+-45/0]2", kPly);
  ASSERT_EQ(pm.size(), 6u);
  EXPECT_NEAR(pm[1].angle * 180 / kPi, -45, 1e-12);
  EXPECT_THROW(parse_layup("45/0", kPly), std::invalid_argument);
  EXPECT_THROW(parse_layup("[45/x]", kPly), std::invalid_argument);
  EXPECT_THROW(parse_layup("[45/0]q", kPly), std::invalid_argument);
  EXPECT_THROW(smear(parse_layup("[0/45/90]", kPly), 2), std::invalid_argument);
}

}  // namespace
}  // namespace pdimpact::laminate
