#include "pdimpact/material/lamina_calibration.hpp"

#include <algorithm>
#include <cmath>

namespace pdimpact::lamina_model {
namespace {

/// Calls visit(is_fiber, n, length, volume) for every in-layer bond of an interior node: n is the
/// bond's unit direction in the fibre frame (n[2] = 0).
template <class Visit>
void for_each_in_layer_bond(const FamilyGeometry& g, Visit visit) {
  const double dx = g.in_plane_spacing, h2 = g.horizon * g.horizon;
  const double volume = dx * dx * g.layer_spacing;
  const double c = std::cos(g.fiber_angle), s = std::sin(g.fiber_angle);
  const int reach = static_cast<int>(std::floor(g.horizon / dx));
  for (int b = -reach; b <= reach; ++b) {
    for (int a = -reach; a <= reach; ++a) {
      const double x = a * dx, y = b * dx, r2 = x * x + y * y;
      if (r2 == 0 || r2 > h2) continue;
      const double r = std::sqrt(r2);
      const std::array<double, 3> n = {(c * x + s * y) / r, (-s * x + c * y) / r, 0.0};
      visit(std::fabs(n[1]) < 1e-9, n, r, volume);
    }
  }
}

double in_layer_micromodulus(bool fiber, const std::array<double, 3>& n, const BondConstants& k) {
  return fiber ? k.fiber : k.matrix0 + k.matrix2 * n[0] * n[0];
}

constexpr int kVoigt[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};

bool invert(const Matrix6& m, Matrix6& inverse) {
  for (int col = 0; col < 6; ++col) {
    std::vector<double> a(36), e(6, 0.0);
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) a[6 * r + c] = m[r][c];
    e[col] = 1;
    if (!solve(a, e)) return false;
    for (int row = 0; row < 6; ++row) inverse[row][col] = e[row];
  }
  return true;
}

bool positive_definite(const Matrix6& m) {
  Matrix6 l{};  // Cholesky
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j <= i; ++j) {
      double sum = m[i][j];
      for (int k = 0; k < j; ++k) sum -= l[i][k] * l[j][k];
      if (i == j) {
        if (!(sum > 0)) return false;
        l[i][i] = std::sqrt(sum);
      } else {
        l[i][j] = sum / l[j][j];
      }
    }
  }
  return true;
}

}  // namespace

bool solve(std::vector<double> a, std::vector<double>& b) {
  const int n = static_cast<int>(b.size());
  for (int col = 0; col < n; ++col) {
    int pivot = col;
    double scale = 0;
    for (int r = 0; r < n; ++r) scale = std::max(scale, std::fabs(a[n * r + col]));
    for (int r = col + 1; r < n; ++r) {
      if (std::fabs(a[n * r + col]) > std::fabs(a[n * pivot + col])) pivot = r;
    }
    if (!(std::fabs(a[n * pivot + col]) > 1e-12 * scale)) return false;
    for (int c = 0; c < n; ++c) std::swap(a[n * col + c], a[n * pivot + c]);
    std::swap(b[col], b[pivot]);
    for (int r = 0; r < n; ++r) {
      if (r == col) continue;
      const double f = a[n * r + col] / a[n * col + col];
      for (int c = col; c < n; ++c) a[n * r + c] -= f * a[n * col + c];
      b[r] -= f * b[col];
    }
  }
  for (int r = 0; r < n; ++r) b[r] /= a[n * r + r];
  return true;
}

Matrix6 effective_stiffness(const FamilyGeometry& g, const BondConstants& k) {
  double tensor[3][3][3][3] = {};
  double alpha[3][3] = {};  // dilatation: theta = alpha : E / m
  double m = 0;
  for_each_in_layer_bond(g, [&](bool fiber, const std::array<double, 3>& n, double r, double v) {
    const double w = 0.5 * in_layer_micromodulus(fiber, n, k) * r * v;
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q)
        for (int s = 0; s < 3; ++s)
          for (int t = 0; t < 3; ++t) tensor[p][q][s][t] += w * n[p] * n[q] * n[s] * n[t];
    m += r * r * v;
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) alpha[p][q] += 2 * r * r * v * n[p] * n[q];
  });
  Matrix6 c{};
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const int p = kVoigt[i][0], q = kVoigt[i][1], s = kVoigt[j][0], t = kVoigt[j][1];
      c[i][j] = tensor[p][q][s][t] + k.dilatation * (alpha[p][q] / m) * (alpha[s][t] / m);
    }
  }
  // The two vertical interply bonds of an interior node (up and down, |xi| = dz). Their
  // tangential stretch in the layer-attached frame is the engineering shear strain gamma13
  // (the frame turns with the layer's in-plane material lines, not with the through-thickness
  // fibre of material), so a shear micromodulus c gives C55 = c dz V.
  const double dz_volume =
      g.layer_spacing * g.in_plane_spacing * g.in_plane_spacing * g.layer_spacing;
  c[2][2] += k.normal * dz_volume;
  c[4][4] += k.shear13 * dz_volume;
  c[3][3] += k.shear23 * dz_volume;
  return c;
}

Matrix6 orthotropic_stiffness(const EngineeringConstants& e) {
  Matrix6 s{};
  s[0][0] = 1 / e.E11;
  s[1][1] = 1 / e.E22;
  s[2][2] = 1 / e.E33;
  s[0][1] = s[1][0] = -e.nu12 / e.E11;
  s[0][2] = s[2][0] = -e.nu13 / e.E11;
  s[1][2] = s[2][1] = -e.nu23 / e.E22;
  s[3][3] = 1 / e.G23;
  s[4][4] = 1 / e.G13;
  s[5][5] = 1 / e.G12;
  Matrix6 c{};
  invert(s, c);
  return c;
}

EngineeringConstants engineering_constants(const Matrix6& stiffness) {
  Matrix6 s{};
  EngineeringConstants e;
  if (!invert(stiffness, s)) return e;
  e.E11 = 1 / s[0][0];
  e.E22 = 1 / s[1][1];
  e.E33 = 1 / s[2][2];
  e.nu12 = -s[0][1] / s[0][0];
  e.nu13 = -s[0][2] / s[0][0];
  e.nu23 = -s[1][2] / s[1][1];
  e.G23 = 1 / s[3][3];
  e.G13 = 1 / s[4][4];
  e.G12 = 1 / s[5][5];
  return e;
}

EngineeringConstants target_constants(const LaminaMaterial& m) {
  return {m.E11, m.E22, m.E33, m.nu12, m.nu13, m.nu23, m.G12, m.G13, m.G23};
}

Calibration calibrate(const FamilyGeometry& g, const LaminaMaterial& material) {
  Calibration cal;
  cal.target = target_constants(material);
  const EngineeringConstants& t = cal.target;
  // In-plane stiffness whose inverse is the lamina's in-plane compliance.
  const double d = 1 - t.nu12 * t.nu12 * t.E22 / t.E11;
  const double c11 = t.E11 / d, c22 = t.E22 / d, c12 = t.nu12 * t.E22 / d, c66 = t.G12;
  // Columns: the stiffness of a unit value of each in-layer constant.
  const int rows[4][2] = {{0, 0}, {1, 1}, {0, 1}, {5, 5}};
  std::vector<double> system(16), rhs = {c11, c22, c12, c66};
  for (int k = 0; k < 4; ++k) {
    BondConstants unit;
    (k == 0 ? unit.fiber : k == 1 ? unit.matrix0 : k == 2 ? unit.matrix2 : unit.dilatation) = 1;
    const Matrix6 column = effective_stiffness(g, unit);
    for (int r = 0; r < 4; ++r) system[4 * r + k] = column[rows[r][0]][rows[r][1]];
  }
  if (!solve(system, rhs)) {
    cal.note =
        "the in-layer family cannot separate fibre, matrix and dilatation constants (no "
        "lattice bond along the fibre? the fibre angle less the region's Lattice Angle must be a "
        "multiple of 45 degrees)";
    return cal;
  }
  cal.solved = true;
  BondConstants& k = cal.constants;
  k.fiber = rhs[0];
  k.matrix0 = rhs[1];
  k.matrix2 = rhs[2];
  k.dilatation = rhs[3];
  const double dz_volume =
      g.layer_spacing * g.in_plane_spacing * g.in_plane_spacing * g.layer_spacing;
  k.normal = t.E33 / dz_volume;
  k.shear13 = t.G13 / dz_volume;
  k.shear23 = t.G23 / dz_volume;

  const Matrix6 achieved = effective_stiffness(g, k);
  cal.achieved = engineering_constants(achieved);
  cal.definite = positive_definite(achieved);
  // k may be negative: it is what lowers C12 below the bond-only value C66 (nu12 < 1/3 of a
  // bond-only layer); stability rests on the bonds' micromoduli and on C being definite.
  cal.positive = k.normal > 0 && k.shear13 > 0 && k.shear23 > 0;
  for_each_in_layer_bond(g, [&](bool fiber, const std::array<double, 3>& n, double, double) {
    cal.positive = cal.positive && in_layer_micromodulus(fiber, n, k) > 0;
  });
  if (!cal.positive) cal.note = "a micromodulus is not positive";
  if (!cal.definite)
    cal.note += (cal.note.empty() ? "" : "; ") + std::string("stiffness not positive definite");
  return cal;
}

}  // namespace pdimpact::lamina_model
