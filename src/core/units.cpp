#include "pdimpact/core/units.hpp"
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "pdimpact/core/error.hpp"

namespace pdimpact::units {
namespace {

constexpr double kInch = 0.0254;
constexpr double kFoot = 0.3048;
constexpr double kPound = 0.45359237;            // mass, kg
constexpr double kPoundForce = 4.4482216152605;  // N
constexpr double kPsi = kPoundForce / (kInch * kInch);
constexpr double kPi = 3.14159265358979323846;

const std::map<std::string, Quantity>& unit_table() {
  static const std::map<std::string, Quantity> table = {
      // length
      {"m", {1.0, kLength}},
      {"cm", {1e-2, kLength}},
      {"mm", {1e-3, kLength}},
      {"um", {1e-6, kLength}},
      {"km", {1e3, kLength}},
      {"in", {kInch, kLength}},
      {"ft", {kFoot, kLength}},
      // mass
      {"kg", {1.0, kMass}},
      {"g", {1e-3, kMass}},
      {"lb", {kPound, kMass}},
      {"lbm", {kPound, kMass}},
      // time
      {"s", {1.0, kTime}},
      {"ms", {1e-3, kTime}},
      {"us", {1e-6, kTime}},
      {"ns", {1e-9, kTime}},
      // force, pressure, energy
      {"N", {1.0, kForce}},
      {"kN", {1e3, kForce}},
      {"lbf", {kPoundForce, kForce}},
      {"Pa", {1.0, kPressure}},
      {"kPa", {1e3, kPressure}},
      {"MPa", {1e6, kPressure}},
      {"GPa", {1e9, kPressure}},
      {"psi", {kPsi, kPressure}},
      {"ksi", {1e3 * kPsi, kPressure}},
      {"Msi", {1e6 * kPsi, kPressure}},
      {"J", {1.0, kEnergy}},
      {"kJ", {1e3, kEnergy}},
      // angles are dimensionless, in radians
      {"rad", {1.0, kDimensionless}},
      {"deg", {kPi / 180.0, kDimensionless}},
  };
  return table;
}

Dimension scaled(const Dimension& d, int power) {
  return {d.length * power, d.mass * power, d.time * power};
}
Dimension combined(const Dimension& a, const Dimension& b) {
  return {a.length + b.length, a.mass + b.mass, a.time + b.time};
}

std::string known_units() {
  std::string list;
  for (const auto& [name, q] : unit_table()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace

Quantity parse_unit(const std::string& unit) {
  Quantity result{1.0, kDimensionless};
  if (unit.empty()) return result;
  int sign = +1;  // +1 multiply, -1 divide
  std::size_t pos = 0;
  while (pos <= unit.size()) {
    std::size_t end = pos;
    // '-' joins units ("in-lbf") except right after '^' ("m^-3").
    while (end < unit.size() && !(std::string("*/.").find(unit[end]) != std::string::npos ||
                                  (unit[end] == '-' && end > 0 && unit[end - 1] != '^'))) {
      ++end;
    }
    std::string atom = unit.substr(pos, end - pos);
    int power = 1;
    if (auto caret = atom.find('^'); caret != std::string::npos) {
      const std::string exponent = atom.substr(caret + 1);
      atom = atom.substr(0, caret);
      try {
        std::size_t used = 0;
        power = std::stoi(exponent, &used);
        if (used != exponent.size()) throw std::invalid_argument("");
      } catch (const std::exception&) {
        throw std::invalid_argument("bad exponent '" + exponent + "' in unit '" + unit + "'");
      }
    }
    auto it = unit_table().find(atom);
    if (it == unit_table().end()) {
      throw std::invalid_argument("unknown unit '" + atom + "' in '" + unit + "'; known units: " +
                                  known_units() + " (combine with * / - and ^, e.g. in-lbf/in^2)");
    }
    result.value *= std::pow(it->second.value, sign * power);
    result.dimension = combined(result.dimension, scaled(it->second.dimension, sign * power));
    if (end == unit.size()) break;
    sign = unit[end] == '/' ? -1 : +1;
    pos = end + 1;
  }
  return result;
}

std::string si_unit(const Dimension& d) {
  if (d == kDimensionless) return "";
  static const std::map<std::tuple<int, int, int>, std::string> named = {
      {{1, 0, 0}, "m"},       {{0, 1, 0}, "kg"},       {{0, 0, 1}, "s"},       {{1, 0, -1}, "m/s"},
      {{1, 0, -2}, "m/s^2"},  {{-3, 1, 0}, "kg/m^3"},  {{-1, 1, -2}, "Pa"},    {{1, 1, -2}, "N"},
      {{2, 1, -2}, "J"},      {{0, 1, -2}, "J/m^2"},   {{-2, 1, -2}, "N/m^3"}, {{0, 0, -1}, "1/s"},
      {{-5, 1, -2}, "N/m^6"}, {{-3, 0, 0}, "1/m^3"},   {{3, 0, 0}, "m^3"},     {{2, 0, 0}, "m^2"},
      {{-6, 1, -2}, "N/m^7"}, {{2, 1, -1}, "kg m^2/s"}};
  auto it = named.find({d.length, d.mass, d.time});
  if (it != named.end()) return it->second;
  std::ostringstream os;
  os << "m^" << d.length << " kg^" << d.mass << " s^" << d.time;
  return os.str();
}

std::string describe(const Dimension& d) {
  static const std::map<std::tuple<int, int, int>, std::string> names = {
      {{0, 0, 0}, "dimensionless number"},
      {{1, 0, 0}, "length"},
      {{0, 1, 0}, "mass"},
      {{0, 0, 1}, "time"},
      {{1, 0, -1}, "velocity"},
      {{1, 0, -2}, "acceleration"},
      {{-3, 1, 0}, "density"},
      {{-1, 1, -2}, "pressure (stress, modulus)"},
      {{1, 1, -2}, "force"},
      {{2, 1, -2}, "energy"},
      {{0, 1, -2}, "energy per area (or stiffness)"},
      {{-2, 1, -2}, "force per volume"},
      {{0, 0, -1}, "rate"}};
  auto it = names.find({d.length, d.mass, d.time});
  std::string name = it != names.end() ? it->second : "quantity";
  return d == kDimensionless ? name : name + " [" + si_unit(d) + "]";
}

std::string examples(const Dimension& d) {
  static const std::map<std::tuple<int, int, int>, std::string> ex = {
      {{0, 0, 0}, "'0.25'"},
      {{1, 0, 0}, "'0.141 in' or '3.6 mm'"},
      {{0, 1, 0}, "'91 g' or '0.2 lb'"},
      {{0, 0, 1}, "'1e-7 s' or '0.5 ms'"},
      {{1, 0, -1}, "'356 ft/s' or '110 m/s'"},
      {{1, 0, -2}, "'9.81 m/s^2'"},
      {{-3, 1, 0}, "'98.6 lb/ft^3' or '1580 kg/m^3'"},
      {{-1, 1, -2}, "'22.05 Msi' or '152 GPa'"},
      {{1, 1, -2}, "'100 lbf' or '1 kN'"},
      {{2, 1, -2}, "'10 J'"},
      {{0, 1, -2}, "'1.14 in-lbf/in^2', '200 J/m^2' or '1e8 N/m'"},
      {{-2, 1, -2}, "'1e6 N/m^3'"},
      {{0, 0, -1}, "'1000 1/s'"}};
  auto it = ex.find({d.length, d.mass, d.time});
  return it != ex.end() ? it->second : "'<number> <unit>'";
}

std::vector<double> parse(const std::string& text, const Dimension& expected, int count) {
  std::istringstream in(text);
  std::vector<double> values;
  std::string token;
  std::string unit;
  while (in >> token) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end != token.c_str() && *end == '\0' && unit.empty()) {
      if (!std::isfinite(v)) throw std::invalid_argument(quoted(token) + " is not a finite number");
      if (static_cast<int>(values.size()) == count) {
        throw std::invalid_argument("more than " + std::to_string(count) + " number" +
                                    (count > 1 ? "s" : "") + " in " + quoted(text));
      }
      values.push_back(v);
      continue;
    }
    if (!unit.empty()) {
      throw std::invalid_argument("unexpected " + quoted(token) + " after the unit " +
                                  quoted(unit));
    }
    unit = token;
  }
  const std::string what =
      count == 1 ? "a " + describe(expected)
                 : std::to_string(count) + " numbers and one unit for a " + describe(expected);
  if (static_cast<int>(values.size()) != count) {
    throw std::invalid_argument("expected " + what + ", e.g. " + examples(expected) +
                                (count > 1 ? " (" + std::to_string(count) + " components)" : "") +
                                "; got " + quoted(text));
  }
  if (unit == "1") unit.clear();
  if (unit.empty() && expected != kDimensionless) {
    throw std::invalid_argument(quoted(text) + " has no unit; expected " + what + ", e.g. " +
                                examples(expected));
  }
  // "1/s" is a valid rate: a leading "1/" divides.
  Quantity q = unit.rfind("1/", 0) == 0 ? parse_unit(unit.substr(2)) : parse_unit(unit);
  if (unit.rfind("1/", 0) == 0) {
    q.value = 1.0 / q.value;
    q.dimension = scaled(q.dimension, -1);
  }
  if (q.dimension != expected) {
    throw std::invalid_argument("'" + unit + "' is a " + describe(q.dimension) + ", expected a " +
                                describe(expected) + ", e.g. " + examples(expected));
  }
  for (double& v : values) v *= q.value;
  return values;
}

double parse_scalar(const std::string& text, const Dimension& expected) {
  return parse(text, expected, 1).front();
}

std::string format(double value_si, const Dimension& d) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", value_si);
  const std::string unit = si_unit(d);
  return unit.empty() ? std::string(buffer) : std::string(buffer) + " " + unit;
}

}  // namespace pdimpact::units
