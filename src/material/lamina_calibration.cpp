#include "pdimpact/material/lamina_calibration.hpp"

#include <algorithm>
#include <cmath>

namespace pdimpact::lamina_model {
namespace {

enum class Family { Fiber, Matrix, Interply };

/// Calls visit(family, n, length, volume) for every bond of an interior node: n is the bond's
/// unit direction in the fibre frame.
template <class Visit>
void for_each_bond(const FamilyGeometry& g, Visit visit) {
  const double dx = g.in_plane_spacing, dz = g.layer_spacing, h2 = g.horizon * g.horizon;
  const double volume = dx * dx * dz;
  const double c = std::cos(g.fiber_angle), s = std::sin(g.fiber_angle);
  const int reach = static_cast<int>(std::floor(g.horizon / dx));
  for (int layer = -1; layer <= 1; ++layer) {
    for (int b = -reach; b <= reach; ++b) {
      for (int a = -reach; a <= reach; ++a) {
        const double x = a * dx, y = b * dx, z = layer * dz;
        const double r2 = x * x + y * y + z * z;
        if (r2 == 0 || r2 > h2) continue;
        const double r = std::sqrt(r2);
        const std::array<double, 3> n = {(c * x + s * y) / r, (-s * x + c * y) / r, z / r};
        const Family f = layer != 0               ? Family::Interply
                         : std::fabs(n[1]) < 1e-9 ? Family::Fiber
                                                  : Family::Matrix;
        visit(f, n, r, volume);
      }
    }
  }
}

double micromodulus(Family f, const std::array<double, 3>& n, const BondConstants& k) {
  switch (f) {
    case Family::Fiber:
      return k.fiber;
    case Family::Matrix:
      return k.matrix0 + k.matrix2 * n[0] * n[0];
    case Family::Interply:
      return k.interply0 + k.interply2 * n[2] * n[2];
  }
  return 0;
}

constexpr int kVoigt[6][2] = {{0, 0}, {1, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}};

Matrix6 add(const Matrix6& a, const Matrix6& b, double scale) {
  Matrix6 r = a;
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) r[i][j] += scale * b[i][j];
  }
  return r;
}

bool invert(const Matrix6& m, Matrix6& inverse) {
  for (int col = 0; col < 6; ++col) {
    std::array<double, 6> e{};
    e[col] = 1;
    if (!solve(m, e)) return false;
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

/// Relative misfit of the six fitted engineering constants.
std::array<double, 6> misfit(const EngineeringConstants& a, const EngineeringConstants& t) {
  return {a.E11 / t.E11 - 1, a.E22 / t.E22 - 1, a.nu12 / t.nu12 - 1,
          a.G12 / t.G12 - 1, a.E33 / t.E33 - 1, a.G13 / t.G13 - 1};
}

double norm(const std::array<double, 6>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

}  // namespace

bool solve(Matrix6 a, std::array<double, 6>& b) {
  for (int col = 0; col < 6; ++col) {
    int pivot = col;
    for (int r = col + 1; r < 6; ++r) {
      if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) pivot = r;
    }
    double scale = 0;
    for (int r = 0; r < 6; ++r) scale = std::max(scale, std::fabs(a[r][col]));
    if (!(std::fabs(a[pivot][col]) > 1e-14 * scale)) return false;
    std::swap(a[col], a[pivot]);
    std::swap(b[col], b[pivot]);
    for (int r = 0; r < 6; ++r) {
      if (r == col) continue;
      const double f = a[r][col] / a[col][col];
      for (int c = col; c < 6; ++c) a[r][c] -= f * a[col][c];
      b[r] -= f * b[col];
    }
  }
  for (int r = 0; r < 6; ++r) b[r] /= a[r][r];
  return true;
}

Matrix6 effective_stiffness(const FamilyGeometry& g, const BondConstants& k) {
  double tensor[3][3][3][3] = {};
  double alpha[3][3] = {};  // dilatation: theta = alpha : E
  double m = 0;
  for_each_bond(g, [&](Family f, const std::array<double, 3>& n, double r, double v) {
    const double w = 0.5 * micromodulus(f, n, k) * r * v;
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q)
        for (int s = 0; s < 3; ++s)
          for (int t = 0; t < 3; ++t) tensor[p][q][s][t] += w * n[p] * n[q] * n[s] * n[t];
    if (f != Family::Interply) {
      m += r * r * v;
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q) alpha[p][q] += 2 * r * r * v * n[p] * n[q];
    }
  });
  Matrix6 c{};
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const int p = kVoigt[i][0], q = kVoigt[i][1], s = kVoigt[j][0], t = kVoigt[j][1];
      c[i][j] = tensor[p][q][s][t] + k.dilatation * (alpha[p][q] / m) * (alpha[s][t] / m);
    }
  }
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
  // Stiffness is linear in the constants: column k is the stiffness of unit constant k.
  std::array<Matrix6, 6> basis;
  for (int k = 0; k < 6; ++k) {
    std::array<double, 6> unit{};
    unit[k] = 1;
    basis[k] = effective_stiffness(g, BondConstants::from_array(unit));
  }
  auto stiffness_of = [&](const std::array<double, 6>& p) {
    Matrix6 c{};
    for (int k = 0; k < 6; ++k) c = add(c, basis[k], p[k]);
    return c;
  };
  // Step 1: match C11, C22, C12, C66, C33, C55 exactly.
  const Matrix6 target = orthotropic_stiffness(cal.target);
  const int rows[6][2] = {{0, 0}, {1, 1}, {0, 1}, {5, 5}, {2, 2}, {4, 4}};
  Matrix6 system{};
  std::array<double, 6> p{};
  for (int r = 0; r < 6; ++r) {
    for (int k = 0; k < 6; ++k) system[r][k] = basis[k][rows[r][0]][rows[r][1]];
    p[r] = target[rows[r][0]][rows[r][1]];
  }
  if (!solve(system, p)) {
    cal.note = "the family cannot separate the six constants (singular system)";
    return cal;
  }
  // Step 2: Newton on the engineering constants, finite-difference Jacobian, damped.
  auto residual = [&](const std::array<double, 6>& q) {
    return misfit(engineering_constants(stiffness_of(q)), cal.target);
  };
  std::array<double, 6> f = residual(p);
  for (int iteration = 0; iteration < 50 && norm(f) > 1e-12; ++iteration) {
    Matrix6 jacobian{};
    for (int k = 0; k < 6; ++k) {
      std::array<double, 6> q = p;
      const double h = 1e-7 * std::max(std::fabs(p[k]), 1e-3 * std::fabs(p[0]));
      q[k] += h;
      const auto fq = residual(q);
      for (int r = 0; r < 6; ++r) jacobian[r][k] = (fq[r] - f[r]) / h;
    }
    std::array<double, 6> step = f;
    if (!solve(jacobian, step)) break;
    double lambda = 1;
    for (int tries = 0; tries < 20; ++tries, lambda /= 2) {
      std::array<double, 6> q = p;
      for (int k = 0; k < 6; ++k) q[k] -= lambda * step[k];
      const auto fq = residual(q);
      if (norm(fq) < norm(f)) {
        p = q;
        f = fq;
        break;
      }
    }
  }
  cal.constants = BondConstants::from_array(p);
  const Matrix6 achieved = stiffness_of(p);
  cal.achieved = engineering_constants(achieved);
  cal.converged = norm(f) <= 1e-10;
  cal.definite = positive_definite(achieved);
  cal.positive = cal.constants.dilatation >= 0;
  for_each_bond(g, [&](Family family, const std::array<double, 3>& n, double, double) {
    cal.positive = cal.positive && micromodulus(family, n, cal.constants) > 0;
  });
  if (!cal.converged) cal.note = "Newton did not reach the six targets; closest fit shown";
  if (!cal.positive)
    cal.note += (cal.note.empty() ? "" : "; ") + std::string("a micromodulus is not positive");
  if (!cal.definite)
    cal.note += (cal.note.empty() ? "" : "; ") + std::string("stiffness not positive definite");
  return cal;
}

}  // namespace pdimpact::lamina_model
