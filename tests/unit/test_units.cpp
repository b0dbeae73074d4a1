// Units: the paper's inputs parse to the SI values computed by hand from exact conversion
// factors (1 in = 0.0254 m, 1 lb = 0.45359237 kg, 1 lbf = 4.4482216152605 N).
#include <gtest/gtest.h>

#include <cmath>

#include "pdimpact/core/units.hpp"

namespace pdimpact::units {
namespace {

TEST(Units, PaperQuantitiesInSI) {
  const double psi = 4.4482216152605 / (0.0254 * 0.0254);
  EXPECT_NEAR(parse_scalar("22.05 Msi", kPressure), 22.05e6 * psi, 1e-6);
  EXPECT_NEAR(parse_scalar("0.141 in", kLength), 0.141 * 0.0254, 1e-15);
  EXPECT_NEAR(parse_scalar("98.6 lb/ft^3", kDensity), 98.6 * 0.45359237 / std::pow(0.3048, 3),
              1e-9);
  EXPECT_NEAR(parse_scalar("1.14 in-lbf/in^2", kEnergyPerArea), 1.14 * 4.4482216152605 / 0.0254,
              1e-9);
  EXPECT_NEAR(parse_scalar("356 ft/s", kVelocity), 356 * 0.3048, 1e-12);
  EXPECT_NEAR(parse_scalar("91 g", kMass), 0.091, 1e-15);
  EXPECT_NEAR(parse_scalar("1e-7 s", kTime), 1e-7, 1e-22);
  EXPECT_NEAR(parse_scalar("1000 1/s", kStrainRate), 1000, 1e-12);
  EXPECT_NEAR(parse_scalar("2 kg*m^-3", kDensity), 2, 1e-15);
  EXPECT_NEAR(parse_scalar("0.25", kDimensionless), 0.25, 0);
  EXPECT_NEAR(parse_scalar("90 deg", kDimensionless), 1.5707963267948966, 1e-15);
}

TEST(Units, VectorsTakeOneUnit) {
  const auto v = parse("1 2 -3 mm", kLength, 3);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_DOUBLE_EQ(v[2], -3e-3);
  EXPECT_THROW(parse("1 2 mm", kLength, 3), std::invalid_argument);
  EXPECT_THROW(parse("1 2 3 4 mm", kLength, 3), std::invalid_argument);
}

TEST(Units, BadInputsAreRefused) {
  EXPECT_THROW(parse_scalar("3 furlong", kLength), std::invalid_argument);
  EXPECT_THROW(parse_scalar("3 kg", kLength), std::invalid_argument);
  EXPECT_THROW(parse_scalar("3", kLength), std::invalid_argument);
  EXPECT_THROW(parse_scalar("inf m", kLength), std::invalid_argument);
  EXPECT_THROW(parse_scalar("3 m m", kLength), std::invalid_argument);
  EXPECT_THROW(parse_scalar("3 m^x", kLength), std::invalid_argument);
}

}  // namespace
}  // namespace pdimpact::units
