#pragma once
// Quantities with units. Decks write "22.05 Msi", "0.141 in", "98.6 lb/ft^3", "1.14 in-lbf/in^2";
// everything internal is SI (m, kg, s).
#include <string>
#include <vector>

namespace pdimpact::units {

/// Exponents of length, mass and time.
struct Dimension {
  int length = 0;
  int mass = 0;
  int time = 0;
  bool operator==(const Dimension& o) const {
    return length == o.length && mass == o.mass && time == o.time;
  }
  bool operator!=(const Dimension& o) const { return !(*this == o); }
};

inline constexpr Dimension kDimensionless{0, 0, 0};
inline constexpr Dimension kLength{1, 0, 0};
inline constexpr Dimension kMass{0, 1, 0};
inline constexpr Dimension kTime{0, 0, 1};
inline constexpr Dimension kVelocity{1, 0, -1};
inline constexpr Dimension kAcceleration{1, 0, -2};
inline constexpr Dimension kDensity{-3, 1, 0};
inline constexpr Dimension kPressure{-1, 1, -2};
inline constexpr Dimension kForce{1, 1, -2};
inline constexpr Dimension kEnergy{2, 1, -2};
inline constexpr Dimension kEnergyPerArea{0, 1, -2};
inline constexpr Dimension kStiffness{0, 1, -2};      // force per length, as energy per area
inline constexpr Dimension kForceDensity{-2, 1, -2};  // force per volume
inline constexpr Dimension kStrainRate{0, 0, -1};

/// A name for messages ("length", "pressure", ...) and the SI unit, e.g. "pressure [Pa]".
std::string describe(const Dimension& d);
/// Example inputs for a dimension, for error messages and help ("'22.05 Msi' or '152 GPa'").
std::string examples(const Dimension& d);
/// The SI unit of a dimension as text ("kg/m^3").
std::string si_unit(const Dimension& d);

struct Quantity {
  double value = 0;  // SI
  Dimension dimension;
};

/// Parses a unit expression ("in-lbf/in^2", "kg/m^3", "Msi"): the SI factor and dimension.
/// Throws std::invalid_argument naming the unknown unit.
Quantity parse_unit(const std::string& unit);

/// Parses "<numbers> <unit>" into SI values. `count` numbers are expected (1 for a scalar).
/// An empty unit is only accepted for dimensionless quantities.
/// Throws std::invalid_argument with a message saying what was expected.
std::vector<double> parse(const std::string& text, const Dimension& expected, int count = 1);

/// Scalar convenience.
double parse_scalar(const std::string& text, const Dimension& expected);

/// Formats an SI value with its unit, e.g. "1.234e+08 Pa".
std::string format(double value_si, const Dimension& d);

}  // namespace pdimpact::units
