#pragma once
// Control of the layers' zero-energy (hourglass) modes (model in lamina_forces.hpp).
//
// In-layer bonds resist stretch only, and the interply shear sees a layer's transverse slope
// through the layer frame, i.e. through the least-squares gradient of the node's in-layer bonds.
// A transverse displacement that alternates from one node column to the next (w = (-1)^n w0,
// the same in every layer) stretches no bond to first order and leaves every gradient, so every
// frame, unchanged: it stores no energy, and waves a few spacings long store a fraction of their
// transverse shear energy (tests/unit/test_transverse_modes.cpp). A crack tip, a load point or
// an impactor's contact zone then concentrates deformation into a kink between two columns.
//
// The control is a penalty on what a smooth field cannot be: each node fits the transverse
// components z_j = n . Y_j of its intact in-layer bonds' deformed vectors (n its layer normal,
// layer_frame.hpp) by a quadratic in their plane coordinates p_j,
//     z ~ a . P(p),  P(p) = (a, b, a^2, ab, b^2),  (a, b) = p / h,
// (weighted least squares, weights w_j = V_j / |xi_j|; h the model's fit length, for
// conditioning only), and stores W_i = c_i / 2 (sum_j w_j r_j^2 + lambda |a|^2) per unit volume,
// r_j = z_j - a . P(p_j). Any deformation that is locally quadratic (rigid motion, homogeneous
// strain, bending, uniform curvature) leaves r = 0, so the calibrated elastic constants and the
// plate bending stiffness are untouched; in-plane fields are not penalised at all, and r turns
// with the material (objective). a is the minimiser, so W's derivatives need none of the fit's:
// dW_i / dY_j = c_i w_j r_j n_i and dW_i / dn_i = c_i sum_j w_j r_j Y_j, which the layer frame's
// adjoint carries to the node's family like the interply shear's. The force density on node i
// is then sum_j (V_j / |xi_j|) (c_i r_ij n_i - c_j r_ji n_j) plus the frame forces.
// A regularisation lambda |a - a_0|^2, lambda = 1e-10 tr(M) / 5 (M the weighted moment matrix of
// P, a_0 the node's fit in the reference state), keeps the fit defined where the intact bonds no
// longer determine a quadratic (near edges and cracks; the penalty fades there, as the residual
// of an exactly determined fit is zero), and is zero in the reference state. Where layers curve
// (hat stringers) the reference state's residuals are subtracted from the data, so that the
// reference fit is exact there too.
//
// The modulus c_i = beta G_t / S_i, G_t = (G13 + G23) / 2 and S_i = sum V_j (|p|^2 / 2) / |xi|
// on an interior family: with beta = 4 (the default) a wave two spacings long stores the
// continuum's transverse shear energy and no wave stores more.
#include "pdimpact/core/math.hpp"

namespace pdimpact::layer_fit {

constexpr int kTerms = 5;                            // a, b, a^2, ab, b^2
constexpr int kMoments = kTerms * (kTerms + 1) / 2;  // M, packed lower triangle
constexpr double kRegularisation = 1e-10;

KOKKOS_INLINE_FUNCTION void basis(double p0, double p1, double inv_h, double P[kTerms]) {
  const double a = p0 * inv_h, b = p1 * inv_h;
  P[0] = a;
  P[1] = b;
  P[2] = a * a;
  P[3] = a * b;
  P[4] = b * b;
}

/// Index of M(r, c), r >= c, in the packed lower triangle.
KOKKOS_INLINE_FUNCTION constexpr int packed(int r, int c) {
  return r * (r + 1) / 2 + c;
}

/// Accumulates one bond (weight w, basis P) into the moments M = sum w P P^T.
KOKKOS_INLINE_FUNCTION void accumulate_moments(double w, const double P[kTerms],
                                               double M[kMoments]) {
  for (int r = 0; r < kTerms; ++r) {
    const double wp = w * P[r];
    for (int c = 0; c <= r; ++c) M[packed(r, c)] += wp * P[c];
  }
}

/// M + lambda I = L L^T in place (Cholesky, packed, the diagonal stored as 1 / L_rr so that
/// solve() need not divide), lambda = kRegularisation tr(M) / kTerms.
/// Returns tr(M) (before lambda), 0 without any weight (no intact bond; M is then left alone).
/// M depends only on a node's reference bonds and which of them are intact, so the factor
/// holds until one breaks.
KOKKOS_INLINE_FUNCTION double factor(double M[kMoments]) {
  double trace = 0;
  for (int r = 0; r < kTerms; ++r) trace += M[packed(r, r)];
  if (!(trace > 0)) return 0;
  const double lambda = kRegularisation * trace / kTerms;
  for (int r = 0; r < kTerms; ++r) M[packed(r, r)] += lambda;
  for (int r = 0; r < kTerms; ++r) {
    for (int c = 0; c <= r; ++c) {
      double s = M[packed(r, c)];
      for (int k = 0; k < c; ++k) s -= M[packed(r, k)] * M[packed(c, k)];
      M[packed(r, c)] = r == c ? 1.0 / sqrt_(s) : s * M[packed(c, c)];
    }
  }
  return trace;
}

/// The regularised fit a = (M + lambda I)^-1 (q + lambda a_0) from factor()'s L and tr(M)
/// (a = a_0 where the trace is 0): multiplications only, as a node solves every step and
/// refactors only when a bond breaks.
KOKKOS_INLINE_FUNCTION void solve(const double* L, double trace, const double q[kTerms],
                                  const double a0[kTerms], double a[kTerms]) {
  for (int k = 0; k < kTerms; ++k) a[k] = a0[k];
  if (!(trace > 0)) return;
  const double lambda = kRegularisation * trace / kTerms;
  for (int r = 0; r < kTerms; ++r) {  // a = L^-T L^-1 (q + lambda a_0)
    double s = q[r] + lambda * a0[r];
    for (int k = 0; k < r; ++k) s -= L[packed(r, k)] * a[k];
    a[r] = s * L[packed(r, r)];
  }
  for (int r = kTerms - 1; r >= 0; --r) {
    double s = a[r];
    for (int k = r + 1; k < kTerms; ++k) s -= L[packed(k, r)] * a[k];
    a[r] = s * L[packed(r, r)];
  }
}

/// r = z - a . P.
KOKKOS_INLINE_FUNCTION double residual(const double* a, const double P[kTerms], double z) {
  for (int k = 0; k < kTerms; ++k) z -= a[k] * P[k];
  return z;
}

/// lambda |a - a_0|^2 of a fit whose moments had trace `trace` (the regularisation's energy).
KOKKOS_INLINE_FUNCTION double regularisation_energy(const double* a, const double* a0,
                                                    double trace) {
  double s = 0;
  for (int k = 0; k < kTerms; ++k) s += (a[k] - a0[k]) * (a[k] - a0[k]);
  return kRegularisation * trace / kTerms * s;
}

}  // namespace pdimpact::layer_fit
