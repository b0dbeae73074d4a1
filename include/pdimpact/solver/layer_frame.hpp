#pragma once
// Layer frames of the interply shear (model in lamina_forces.hpp) and their derivatives.
//
// A node's frame comes from the gradient of its in-layer bonds, F = N K^-1 (3 x 2: the layer's
// reference axes x, y to the current configuration), N = sum w Y (x) p, K = sum w p (x) p: t =
// F e_x / |F e_x| and n = c / |c| with c = F e_x x F e_y. A pair's frame is R = [u, w, n'] with
// u = (t_i + t_j) / |t_i + t_j|, n' the normalised part of n_i + n_j normal to u, and w = n' x u.
// Everything turns with a rigid rotation (objective) and the pair frame is the same from both
// ends.
//
// The weights: w = V_j for intact bonds and kBrokenBondWeight V_j for broken ones. While the
// intact bonds span the layer's plane, the frame is theirs to within that relative weight. Once
// they do not (a node whose matrix bonds all failed keeps only its collinear fibre bonds), the
// broken bonds' neighbours still fix the missing direction: the frame keeps turning with the
// material for any damage state. (A fixed fallback frame there would hold the layer normal in
// space, and a rigid rotation would shear the interfaces; with no frame at all there, a spinning
// plate whose matrix bonds had all broken slid apart at its interfaces.) The weights are
// constants between breakage events, so the frame forces stay the exact energy gradient; they
// act on broken bonds too, scaled by the interply shear (and, once pairs break, the crack-face
// contact) the frame carries.
//
// A frame can fold: a layer crushed or doubled over at a node leaves F nearly singular (|F e_y|
// = 4e-4 at a node of the paper stringer panel with 8 of its 20 bonds intact, all within 0.3 % of
// their length), and the frame's derivatives grow as 1/|F e_y|: there they flung nodes at
// 4,500 m/s, 58 J from nothing in two steps. So what a frame carries (its pairs' interply shear
// and its zero-energy-mode control) is weighted by a gate phi(q) of the frame's quality
// q = 2 |F e_x x F e_y| / (|F e_x|^2 + |F e_y|^2): 1 for a rotation or an isotropic stretch, 0.9
// at an in-plane shear of 0.5, 0 folded flat. phi is 1 above q = 0.5, 0 below 0.25 and a cubic
// step between; the gated energies' forces include phi's derivative, so they stay the exact
// energy gradient, and the frames' gains stay bounded (they grow as 1/q). (Crack faces are not
// gated: they need all of both nodes' in-layer bonds intact.)
//
// The interply shear energy depends on the frames, so the exact force includes their
// derivatives: the adjoints below carry dE/du, dE/dw of a pair back to dE/dt and dE/dn of its
// nodes, and those to dE/dF of each node; the kernels turn dE/dF into forces on the node's
// in-layer family (as in correspondence models).
#include "pdimpact/core/math.hpp"

namespace pdimpact::layer_frame {

/// Per-node record (a row of LaminaModel::layer): t, n, F e_x, F e_y, 1/|F e_x|, 1/|c| and
/// K^-1 (xx, xy, yy). A node whose F is undefined (its in-layer neighbours, broken or not, are
/// collinear: a one-node-wide strip; or F folded flat) gets t = e_x, n = e_z and zero lengths
/// and K^-1: a constant frame, whose derivatives vanish. The kinematics add the frame's state
/// in kFaces (below).
enum Slot : int { kT = 0, kN = 3, kFx = 6, kFy = 9, kInvFx = 12, kInvC = 13, kKinv = 14 };
/// LaminaModel::layer holds the record, the state (kFaces), the gate and its slope.
constexpr int kSlots = 17, kFaces = 17, kGate = 18, kGateSlope = 19;

/// Relative weight of a broken bond in its node's frame. Small, so that intact bonds decide the
/// frame wherever they span the plane (a fragment's pull tilts it by ~1e-6 rad at most); not
/// smaller, so that K stays well conditioned where only broken bonds span a direction (K^-1 then
/// amplifies round-off by ~1/weight: 1e-10 relative in F).
constexpr double kBrokenBondWeight = 1e-6;

/// The frame's state (slot kFaces): kHoldsFaces while all of the node's in-layer bonds are
/// intact (its frame then holds its crack faces), kHoldsFrame once some are broken (or for a
/// strip's constant frame), kFolded where F is folded flat (c = 0; the gate is then 0).
constexpr double kHoldsFaces = 1, kHoldsFrame = 0, kFolded = -1;

KOKKOS_INLINE_FUNCTION double dot3(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
KOKKOS_INLINE_FUNCTION void cross3(const double a[3], const double b[3], double c[3]) {
  c[0] = a[1] * b[2] - a[2] * b[1];
  c[1] = a[2] * b[0] - a[0] * b[2];
  c[2] = a[0] * b[1] - a[1] * b[0];
}
/// g minus its component along the unit vector e, scaled by s: the adjoint of normalisation.
KOKKOS_INLINE_FUNCTION void reject3(const double g[3], const double e[3], double s, double out[3]) {
  const double ge = dot3(g, e);
  for (int d = 0; d < 3; ++d) out[d] = (g[d] - ge * e[d]) * s;
}

/// Whether the sums K = sum p p^T V of a node's bonds span the layer's plane.
KOKKOS_INLINE_FUNCTION bool spans(double kxx, double kxy, double kyy) {
  return kxx * kyy - kxy * kxy > 1e-12 * (kxx + kyy) * (kxx + kyy);
}

/// Fills the node record from the sums K = sum p p^T V (x-y) and N = sum Y p^T V; false where
/// F is undefined (the constant frame).
KOKKOS_INLINE_FUNCTION bool node_frame(double kxx, double kxy, double kyy, const double nx[3],
                                       const double ny[3], double rec[kSlots]) {
  for (int q = 0; q < kSlots; ++q) rec[q] = 0;
  rec[kT] = 1;
  rec[kN + 2] = 1;
  if (!spans(kxx, kxy, kyy)) return false;
  const double det = kxx * kyy - kxy * kxy;
  const double ixx = kyy / det, ixy = -kxy / det, iyy = kxx / det;
  double fx[3], fy[3], c[3];
  for (int d = 0; d < 3; ++d) {
    fx[d] = nx[d] * ixx + ny[d] * ixy;
    fy[d] = nx[d] * ixy + ny[d] * iyy;
  }
  cross3(fx, fy, c);
  const double lt = sqrt_(dot3(fx, fx)), lc = sqrt_(dot3(c, c));
  if (!(lt > 0 && lc > 0)) return false;
  for (int d = 0; d < 3; ++d) {
    rec[kT + d] = fx[d] / lt;
    rec[kN + d] = c[d] / lc;
    rec[kFx + d] = fx[d];
    rec[kFy + d] = fy[d];
  }
  rec[kInvFx] = 1 / lt;
  rec[kInvC] = 1 / lc;
  rec[kKinv] = ixx;
  rec[kKinv + 1] = ixy;
  rec[kKinv + 2] = iyy;
  return true;
}

/// The frame's quality q of a node record (0 for the constant frame).
KOKKOS_INLINE_FUNCTION double quality(const double rec[kSlots]) {
  if (!(rec[kInvC] > 0)) return 0;
  const double s = dot3(rec + kFx, rec + kFx) + dot3(rec + kFy, rec + kFy);
  return 2 / (rec[kInvC] * s);
}
constexpr double kGateClosed = 0.25, kGateOpen = 0.5;
/// The gate phi(q) and its slope dphi/dq.
KOKKOS_INLINE_FUNCTION double gate(double q, double& slope) {
  const double s = (q - kGateClosed) / (kGateOpen - kGateClosed);
  if (s <= 0 || s >= 1) {
    slope = 0;
    return s <= 0 ? 0.0 : 1.0;
  }
  slope = 6 * s * (1 - s) / (kGateOpen - kGateClosed);
  return s * s * (3 - 2 * s);
}

struct PairFrame {
  double u[3], w[3], n[3];
  double nsum[3];       // n_i + n_j
  double inv_t, inv_m;  // 1/|t_i + t_j|, 1/|normal part of nsum|; 0 for a constant frame
  double shear = 1;     // the gates' product phi_i phi_j: the share of interply shear carried
};

/// The pair frame from the two node records (pointers to their t, then n).
KOKKOS_INLINE_FUNCTION PairFrame pair_frame(const double ti[3], const double ni[3],
                                            const double tj[3], const double nj[3]) {
  PairFrame p;
  double ts[3], m[3];
  for (int d = 0; d < 3; ++d) {
    ts[d] = ti[d] + tj[d];
    p.nsum[d] = ni[d] + nj[d];
  }
  const double tt = dot3(ts, ts);
  const double along = tt > 0 ? dot3(ts, p.nsum) / tt : 0.0;
  for (int d = 0; d < 3; ++d) m[d] = p.nsum[d] - along * ts[d];
  const double mm = dot3(m, m);
  if (tt > 0 && mm > 0) {
    p.inv_t = 1 / sqrt_(tt);
    p.inv_m = 1 / sqrt_(mm);
    for (int d = 0; d < 3; ++d) {
      p.u[d] = ts[d] * p.inv_t;
      p.n[d] = m[d] * p.inv_m;
    }
  } else {  // the two frames point opposite ways: the reference axes, held constant
    p.inv_t = p.inv_m = 0;
    for (int d = 0; d < 3; ++d) {
      p.u[d] = d == 0;
      p.n[d] = d == 2;
    }
  }
  cross3(p.n, p.u, p.w);
  return p;
}

/// From dE/du, dE/dw and dE/dn' of a pair to dE/d(t_i + t_j) and dE/d(n_i + n_j). (An intact
/// pair's shear has dE/dn' = 0: the shear stress has no normal component; a broken pair's
/// crack-face contact acts along n'.)
KOKKOS_INLINE_FUNCTION void pair_frame_adjoint(const PairFrame& p, const double gu[3],
                                               const double gw[3], const double gnp[3],
                                               double gt[3], double gn[3]) {
  if (p.inv_t == 0) {
    for (int d = 0; d < 3; ++d) gt[d] = gn[d] = 0;
    return;
  }
  // w = n' x u
  double g_u[3], g_n[3], t[3];
  cross3(gw, p.n, t);
  for (int d = 0; d < 3; ++d) g_u[d] = gu[d] + t[d];
  cross3(p.u, gw, g_n);
  for (int d = 0; d < 3; ++d) g_n[d] += gnp[d];
  // n' = m / |m|, m = nsum - (nsum . u) u
  double g_m[3];
  reject3(g_n, p.n, p.inv_m, g_m);
  const double um = dot3(p.u, g_m), un = dot3(p.nsum, p.u);
  for (int d = 0; d < 3; ++d) {
    gn[d] = g_m[d] - um * p.u[d];
    g_u[d] -= um * p.nsum[d] + un * g_m[d];
  }
  // u = ts / |ts|
  reject3(g_u, p.u, p.inv_t, gt);
}

/// From dE/dt, dE/dn and dE/dq of a node to Q = dE/dF K^-1 (3 x 2, row-major), the tensor
/// whose contraction with a bond's xi gives the frame forces (zero for a constant frame). With
/// c = F e_x x F e_y and s = |F e_x|^2 + |F e_y|^2, q = 2 |c| / s has dq/dF e_x = 2 (F e_y x
/// c / |c|) / s - 2 q F e_x / s and dq/dF e_y = 2 (c / |c| x F e_x) / s - 2 q F e_y / s.
KOKKOS_INLINE_FUNCTION void node_frame_adjoint(const double rec[kSlots], const double gt[3],
                                               const double gn[3], double gq, double q[6]) {
  double g_fx[3], g_fy[3], g_c[3], t[3];
  reject3(gt, rec + kT, rec[kInvFx], g_fx);
  reject3(gn, rec + kN, rec[kInvC], g_c);
  if (gq != 0 && rec[kInvC] > 0) {  // |c| grows along c / |c|: 2 gq / s of it
    const double s = dot3(rec + kFx, rec + kFx) + dot3(rec + kFy, rec + kFy);
    const double along = 2 * gq / s, shrink = along * quality(rec);
    for (int d = 0; d < 3; ++d) g_c[d] += along * rec[kN + d];
    for (int d = 0; d < 3; ++d) {
      g_fx[d] -= shrink * rec[kFx + d];
      g_fy[d] = -shrink * rec[kFy + d];
    }
  } else {
    for (int d = 0; d < 3; ++d) g_fy[d] = 0;
  }
  cross3(rec + kFy, g_c, t);  // c = fx x fy
  for (int d = 0; d < 3; ++d) g_fx[d] += t[d];
  cross3(g_c, rec + kFx, t);
  for (int d = 0; d < 3; ++d) g_fy[d] += t[d];
  const double ixx = rec[kKinv], ixy = rec[kKinv + 1], iyy = rec[kKinv + 2];
  for (int d = 0; d < 3; ++d) {
    q[2 * d] = g_fx[d] * ixx + g_fy[d] * ixy;
    q[2 * d + 1] = g_fx[d] * ixy + g_fy[d] * iyy;
  }
}

}  // namespace pdimpact::layer_frame
