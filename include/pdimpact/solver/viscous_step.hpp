#pragma once
// The lamina model's rate term (reference paper: T = T^0 + D eps-dot) as a split step of its own.
//
// Every intact fibre, matrix and interply bond carries a Kelvin-Voigt dashpot D eps-dot with
// D = tau c (tau the lamina's Rate Time, the mean of both ends'; c the bond's micromodulus), on
// the bond force only, as in the paper (not on the dilatation term). Its force on node i is
// linear in the velocities at fixed positions,
//     rho_i dv_i/dt = sum_j V_j (tau c / |xi|)_ij (e_ij . (v_j - v_i)) e_ij  =  -(C v)_i,
// e_ij the deformed bond's direction. Explicitly, such a term bounds the step by the damping
// (by sqrt(1 + zeta^2) - zeta, zeta = tau / dt) and, through the thinnest layer's
// through-thickness stiffness, by the square of the layer thickness. Here it is integrated
// exactly instead: after each velocity-Verlet step (Lie splitting, which has the same per-step
// decay as a symmetric split), v <- exp(-dt M^-1 C) v at the step's positions, through a
// Chebyshev expansion of the exponential on [0, lambda] (truncated where every mode's decay per
// step is within 1e-5 of its own; exact for the zero modes), lambda = max_i 2 sum_j V_j tau c /
// (|xi| rho_i) >= the spectral radius of M^-1 C (x.C x <= 2 sum_b gamma_b (|x_i|^2 + |x_j|^2)).
// So:
//  - the step is the undamped Silling-Askari one for any tau (the substep contracts the kinetic
//    energy and leaves positions alone, which keeps Verlet's modified energy decreasing);
//  - each mode of a linear system decays by exactly exp(-tau omega^2 dt / 2) a step (the split
//    step's determinant), the Kelvin-Voigt rate, to the expansion's truncation;
//  - the cost is one pass over the dashpots per term of the expansion (8 terms at dt lambda =
//    1.8, 12 at 6.8; `pdimpact check` prints it), each with a halo exchange under MPI.
// Components held by Fixed or Prescribed Velocity conditions keep their value during the
// substep (the operator is projected onto the free components); the mean viscous force over the
// substep, which the supports carry, goes into their reactions. The substep's dissipation
// (kinetic energy lost, plus the supports' work) is accumulated for the energy balance.
// The dashpots of one pair of nodes act along one line, so the series runs over neighbours, not
// stored bonds: a mixed layer's fibre and matrix bonds to the same neighbour (two stored bonds)
// make one dashpot with the sum of their coefficients (DashpotList).
// Memory: 24 B per dashpot (its scaled direction in single precision, its neighbour, its first
// bond) and 6 vectors per node.
// Node sums run over each node's own bonds in list order: thread- and rank-count independent.
#include <vector>

#include "pdimpact/core/types.hpp"
#include "pdimpact/material/lamina_model.hpp"
#include "pdimpact/parallel/halo.hpp"

namespace pdimpact {

/// Each dashpot's scaled direction s = sqrt(sum_b tau c_b (1 - d_b) / |xi|) e, in single
/// precision: the series streams it once a term, so its size sets the cost (12 instead of 24
/// bytes). Rounding changes each dashpot's coefficient |s|^2 by at most 2^-23 of itself and its
/// direction by at most 2^-23 rad. The volumes stay out of s, so that a pair's two dashpots (one
/// at each end) are exact negatives (the same coefficient, e from y_j - y_i and y_i - y_j), C
/// stays symmetric positive semi-definite and the substep still only dissipates.
using DashpotField = Kokkos::View<float* [3], Kokkos::LayoutRight, MemSpace>;

/// Node i's dashpots: one per run of consecutive stored bonds to the same neighbour (the model
/// stores a neighbour's fibre and matrix bonds next to each other), [offsets(i), offsets(i+1));
/// dashpot p merges the stored bonds [first_bond(p), first_bond(p + 1)) to neighbors(p). At most
/// two bonds merge, and a sum of two is the same in either order, so both ends' dashpots of a
/// pair hold the same coefficient.
struct DashpotList {
  OffsetField offsets;     // per owned node, and one past the last
  OffsetField first_bond;  // per dashpot, and one past the last (the model's bond count)
  IndexField neighbors;    // per dashpot
  std::int64_t count() const { return static_cast<std::int64_t>(neighbors.extent(0)); }
};
DashpotList merge_dashpots(const LaminaModel& model);

/// -(C w)_i per volume of i: sum over node i's dashpots of V_j (s_p . (w_j - w_i)) s_p
/// (ViscousStep), in list order, in double precision.
KOKKOS_INLINE_FUNCTION void dashpot_force(const DashpotList& list, const DashpotField& s,
                                          const ScalarField& volume, const VectorField& w, int i,
                                          double f[3]) {
  f[0] = f[1] = f[2] = 0;
  for (auto p = list.offsets(i); p < list.offsets(i + 1); ++p) {
    const int j = list.neighbors(p);
    const double s0 = s(p, 0), s1 = s(p, 1), s2 = s(p, 2);
    const double along = volume(j) * (s0 * (w(j, 0) - w(i, 0)) + s1 * (w(j, 1) - w(i, 1)) +
                                      s2 * (w(j, 2) - w(i, 2)));
    f[0] += along * s0;
    f[1] += along * s1;
    f[2] += along * s2;
  }
}

/// Chebyshev coefficients on [0, lambda] (as T_k((2 s / lambda) - 1)) of exp(-dt s) and of its
/// mean over the step, (1 - exp(-dt s)) / (dt s), for x = dt lambda / 2; as many terms as keep
/// the decay per step of every mode, 1 - p(s), within `tolerance` of 1 - exp(-dt s) (relative).
struct ChebyshevExponential {
  std::vector<double> exponential, mean;
};
ChebyshevExponential chebyshev_exponential(double x, double tolerance);

class ViscousStep {
 public:
  /// `free`: 1 for each free velocity component of the owned nodes, 0 for a held one.
  ViscousStep(const LaminaModel& model, const ScalarField& density, const ScalarField& volume,
              const VectorField& free, double dt);

  /// v <- exp(-dt M^-1 C) v at positions y (owned nodes; under MPI y current on the ghosts).
  void apply(const VectorField& y, const VectorField& v, const Halo& halo);
  /// Mean viscous force density over the last substep [N/m^3] (zero before the first).
  const VectorField& mean_force() const { return mean_force_; }
  /// This rank's viscous dissipation since the start [J].
  double dissipated() const { return dissipated_; }
  void set_dissipated(double joules) { dissipated_ = joules; }
  /// Upper bound of the spectral radius of M^-1 C [1/s], and the terms of the expansion.
  double spectral_bound() const { return lambda_; }
  /// The dashpots and their last substep's scaled directions (tests).
  const DashpotList& dashpot_list() const { return list_; }
  const DashpotField& dashpots() const { return dashpot_; }
  int terms() const { return static_cast<int>(series_.exponential.size()); }

 private:
  /// Truncation of the series: every mode's decay per step within 1e-5 of Kelvin-Voigt's
  /// (relative), which also keeps |p| < 1, so the substep only dissipates. The material's tau is
  /// not known to 1e-5; at dt lambda = 2, 8 terms (the absolute 1e-10 of |v| took 11).
  static constexpr double kTolerance = 1e-5;
  /// Each dashpot's scaled direction at positions y (dashpot_).
  void set_dashpots(const VectorField& y) const;
  /// Viscous force density -C w of every owned node (w current on the ghosts).
  void force(const VectorField& w, const VectorField& out) const;

  LaminaModel model_;
  DashpotList list_;
  ScalarField density_, volume_;
  VectorField free_;
  double dt_ = 0, lambda_ = 0, dissipated_ = 0;
  ChebyshevExponential series_;
  VectorField previous_, current_, next_, result_, mean_, mean_force_;
  DashpotField dashpot_;  // per dashpot: s at the substep's positions
};

}  // namespace pdimpact
