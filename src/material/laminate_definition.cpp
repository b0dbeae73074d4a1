#include "pdimpact/material/laminate_definition.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace pdimpact {

namespace {

constexpr double kPi = 3.14159265358979323846;
const double kPsi = 4.4482216152605 / (0.0254 * 0.0254);

void print_matrix(std::ostream& os, const char* name, const laminate::Matrix3& m, double unit,
                  const char* unit_name) {
  char line[200];
  for (int r = 0; r < 3; ++r) {
    std::snprintf(line, sizeof line, "      %s%s [% .5e % .5e % .5e]%s\n", r == 1 ? name : " ",
                  r == 1 ? " =" : "  ", m[r][0] / unit, m[r][1] / unit, m[r][2] / unit,
                  r == 1 ? unit_name : "");
    os << line;
  }
}

void print_stack(std::ostream& os, const laminate::Stiffness& s, const char* title) {
  const auto c = laminate::in_plane_constants(s);
  char line[200];
  std::snprintf(line, sizeof line,
                "    %s: thickness %.5g in; Ex %.4f Msi, Ey %.4f Msi, Gxy %.4f Msi, nuxy %.4f\n",
                title, s.thickness / 0.0254, c.Ex / (1e6 * kPsi), c.Ey / (1e6 * kPsi),
                c.Gxy / (1e6 * kPsi), c.nuxy);
  os << line;
  print_matrix(os, "A", s.A, 4.4482216152605 / 0.0254, " lbf/in");
  print_matrix(os, "B", s.B, 4.4482216152605, " lbf");
  print_matrix(os, "D", s.D, 4.4482216152605 * 0.0254, " lbf-in");
}

}  // namespace

void print_laminate_report(std::ostream& os, const LaminateDefinition& l,
                           const LaminaMaterial& lamina) {
  const auto truth = laminate::laminate_stiffness(l.plies, lamina.in_plane());
  const auto smeared = l.mix.empty()
                           ? laminate::laminate_stiffness(l.sublaminates, lamina.in_plane())
                           : laminate::homogeneous_stiffness(truth);
  os << "  laminate " << l.name << ": " << l.layup << ", " << l.plies.size() << " plies of "
     << lamina.name << "\n";
  print_stack(os, truth, "plies");
  char item[64];
  if (l.mix.empty()) {
    os << "    smeared by angle into " << l.sublaminates.size()
       << " sublaminates (angle/thickness in):";
    for (const auto& p : l.sublaminates) {
      std::snprintf(item, sizeof item, " %g/%.4g", std::round(p.angle * 180 / kPi * 1e3) / 1e3,
                    p.thickness / 0.0254);
      os << item;
    }
  } else {
    std::snprintf(item, sizeof item, "%.4g", l.sublaminates.front().thickness / 0.0254);
    os << "    smeared homogeneously into " << l.sublaminates.size() << " sublaminates of " << item
       << " in, each of the layup's angles (angle/thickness share):";
    for (const auto& share : l.mix) {
      std::snprintf(item, sizeof item, " %g/%.4g", std::round(share.angle * 180 / kPi * 1e3) / 1e3,
                    share.fraction);
      os << item;
    }
  }
  os << "\n";
  print_stack(os, smeared, "sublaminates");
  laminate::Matrix3 homogeneous{};  // D of a homogeneous plate with this A: T^2/12 A
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b)
      homogeneous[a][b] = truth.A[a][b] * truth.thickness * truth.thickness / 12;
  }
  char line[240];
  std::snprintf(line, sizeof line,
                "    mismatch (max |difference| / max |entry|): A %.2e; D of sublaminates vs plies "
                "%.4f; D of a homogeneous plate (T^2/12 A) vs plies %.4f\n",
                laminate::relative_difference(smeared.A, truth.A),
                laminate::relative_difference(smeared.D, truth.D),
                laminate::relative_difference(homogeneous, truth.D));
  os << line;
}

}  // namespace pdimpact
