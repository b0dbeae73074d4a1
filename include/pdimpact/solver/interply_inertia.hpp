#pragma once
// Interply inertia: the interply pairs' stiffness added to the mass matrix,
//     M* = M + alpha dt^2 K_ip,
// so that the explicit step is no longer bound by the layers' through-thickness modes.
//
// A laminate's highest modes are its thin layers beating against each other through the
// interply pairs (the flat paper deck: 8.7e6 1/s, four times its in-layer modes'), and they set
// the step. With M*, a mode of the interply pairs alone (K u = omega^2 M u) runs at
// omega* = omega / sqrt(1 + alpha (dt omega)^2), so that it stays below dt omega* = 1 /
// sqrt(alpha) at any dt (the limit is 2); the step is then set by the in-layer modes and
// contact. Motions with dt omega << 1 (bending,
// the panel's response) see a relative change of their mass of about alpha (dt omega)^2 k: the
// scheme is consistent (M* -> M as dt -> 0), and K_ip leaves rigid translations alone, so
// momentum is conserved. It is the average-acceleration (implicit) treatment of the interply
// pairs' linear stiffness, in the form of a mass.
//
// K_ip per pair (i, j): kappa V_i V_j (a_i - a_j) on i, kappa = max(c_n, c_s) / |xi| (the pair's
// normal and the mean of its ends' larger shear micromodulus), the same in every direction so
// that it does not depend on the frame; scaled by (1 - d) of the pair's cohesive damage and
// dropped once it breaks (delaminated layers are not tied). The pairs must form columns (each
// node with at most two interply pairs, no loop, every column on one rank): then M* is
// tridiagonal along each column, and a = M*^-1 f is one sweep a column (the Thomas algorithm),
// each column from its end of lower global id, so the same on any threads and ranks.
// Components held by Fixed or Prescribed Velocity conditions have a = 0.
// Energy: the added mass's kinetic energy 1/2 v . beta K_ip v is part of the kinetic energy;
// what a softening or breaking pair takes out of it is counted with the breakage dissipation
// (update_links), and what the rate term's substep (which acts with the lumped mass) takes out
// of it with the viscous dissipation, so that the balance closes.
// Memory: 36 B a node (the columns, their links, the sweep's scratch), 24 B for a = M*^-1 f.
#include "pdimpact/core/types.hpp"
#include "pdimpact/material/lamina_model.hpp"

namespace pdimpact {

class InterplyInertia {
 public:
  /// `free`: 1 for each free component of the owned nodes, 0 for a held one. Throws
  /// std::invalid_argument where the interply pairs do not form columns on this rank.
  InterplyInertia(const LaminaModel& model, const ScalarField& density, const ScalarField& volume,
                  const VectorField& free, double alpha);

  /// Each link's strength from its pair's damage now. Where it fell, the added mass's kinetic
  /// energy it held at velocities v (1/2 beta kappa V_i V_j |v_i - v_j|^2 times the fall) is
  /// added to `released` at the link's first node (empty: nothing counted).
  void update_links(const VectorField& v, const ScalarField& released) const;
  /// The step the added mass is made for (beta = alpha dt^2).
  void set_step(double dt) { beta_ = alpha_ * dt * dt; }
  /// a = M*^-1 V f per owned node: f a force density [N/m^3], a an acceleration [m/s^2].
  void solve(const VectorField& f, const VectorField& a) const;
  /// Per owned node its share of w . M* w (rho V |w_i|^2 and half of each of its links'
  /// beta kappa V_i V_j |w_i - w_j|^2), so that their sum is w . M* w.
  void mass_norm_terms(const VectorField& w, const ScalarField& out) const;
  /// Which components are free (1) or held (0); the estimates of the stable step hold none.
  void set_free(const VectorField& free) { free_ = free; }
  double beta() const { return beta_; }
  /// 1/2 v . (beta K_ip) v over this rank's columns [J]: the kinetic energy of the added mass.
  double added_kinetic_energy(const VectorField& v) const;
  std::int64_t columns() const { return static_cast<std::int64_t>(column_begin_.extent(0)) - 1; }
  int longest_column() const { return longest_; }
  /// The bytes of its own arrays (columns, links, scratch).
  std::size_t bytes() const;

 private:
  LaminaModel model_;
  ScalarField density_, volume_;
  VectorField free_;
  double alpha_ = 0, beta_ = 0;
  int longest_ = 0;
  OffsetField column_begin_;  // per column, into order_; one past the last
  IndexField order_;          // the columns' nodes, each column from its lower-id end
  // Per entry k of order_ but each column's first: the model's bond from the entry before to
  // this one, and its kappa V_i V_j at full strength [N/m].
  OffsetField link_bond_;
  ScalarField link_stiffness_;
  ScalarField link_weight_;  // per entry: link_stiffness_ times (1 - d), 0 once broken
  ScalarField sweep_;        // scratch: the Thomas algorithm's modified upper diagonal, per entry
};

}  // namespace pdimpact
