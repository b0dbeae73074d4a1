#pragma once
// 3 x 3 matrices (row-major double[9]) for per-node deformation gradients and rotations.
#include "pdimpact/core/math.hpp"

namespace pdimpact {

/// inv = a^-1; returns false (inv untouched) when |det a| is below `tiny`.
KOKKOS_INLINE_FUNCTION bool invert3(const double a[9], double inv[9], double tiny) {
  const double c0 = a[4] * a[8] - a[5] * a[7], c1 = a[5] * a[6] - a[3] * a[8],
               c2 = a[3] * a[7] - a[4] * a[6];
  const double det = a[0] * c0 + a[1] * c1 + a[2] * c2;
  if (!(det > tiny || det < -tiny)) return false;
  const double s = 1.0 / det;
  inv[0] = c0 * s;
  inv[1] = (a[2] * a[7] - a[1] * a[8]) * s;
  inv[2] = (a[1] * a[5] - a[2] * a[4]) * s;
  inv[3] = c1 * s;
  inv[4] = (a[0] * a[8] - a[2] * a[6]) * s;
  inv[5] = (a[2] * a[3] - a[0] * a[5]) * s;
  inv[6] = c2 * s;
  inv[7] = (a[1] * a[6] - a[0] * a[7]) * s;
  inv[8] = (a[0] * a[4] - a[1] * a[3]) * s;
  return true;
}

/// c = a b
KOKKOS_INLINE_FUNCTION void multiply3(const double a[9], const double b[9], double c[9]) {
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k)
      c[3 * r + k] = a[3 * r] * b[k] + a[3 * r + 1] * b[3 + k] + a[3 * r + 2] * b[6 + k];
}

/// The rotation of the polar decomposition F = R U, by Higham's iteration X <- (X + X^-T) / 2,
/// stopped once a step changes no entry by more than 1e-9 (the error is then about the square
/// of that: round-off); the identity when F is singular or inverted. Each step commutes with a
/// rigid rotation of F, so the result is objective whatever the number of steps.
KOKKOS_INLINE_FUNCTION void polar_rotation3(const double f[9], double r[9]) {
  double x[9], inv[9];
  for (int k = 0; k < 9; ++k) x[k] = f[k];
  bool ok = true;
  for (int it = 0; it < 30; ++it) {
    ok = invert3(x, inv, 1e-300);
    if (!ok) break;
    double change = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const double next = 0.5 * (x[3 * a + b] + inv[3 * b + a]);
        const double step = next > x[3 * a + b] ? next - x[3 * a + b] : x[3 * a + b] - next;
        change = step > change ? step : change;
        x[3 * a + b] = next;
      }
    if (change < 1e-9) break;
  }
  const double det = x[0] * (x[4] * x[8] - x[5] * x[7]) - x[1] * (x[3] * x[8] - x[5] * x[6]) +
                     x[2] * (x[3] * x[7] - x[4] * x[6]);
  ok = ok && det > 0.5;
  for (int k = 0; k < 9; ++k) r[k] = ok ? x[k] : (k % 4 == 0 ? 1.0 : 0.0);
}

}  // namespace pdimpact
