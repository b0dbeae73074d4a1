#pragma once
// Short-range repulsion between any two nodes closer than a contact distance, bonded or not, so
// that broken material and fragments do not pass through each other (also the plug ahead of a
// projectile). The pair list is built on the current positions with a skin and rebuilt when a
// node has moved more than half the skin since the last build.
//
// Pair (i, j) repels when r = |y_j - y_i| < d_ij = Radius Factor x min(h_i, h_j), h the smallest
// lattice spacing of a node's region (so a laminate's thin layers get a short distance):
//   force density on i  = -c_ij (d_ij - r) / d_ij V_j e_ij,  c_ij = Stiffness Factor x bond c_ij,
//   pair energy         =  c_ij (d_ij - r)^2 / (2 d_ij) V_i V_j.
#include <optional>

#include "pdimpact/core/types.hpp"
#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/parallel/halo.hpp"
#include "pdimpact/solver/force_term.hpp"

namespace pdimpact {

struct ShortRangeSettings {
  double radius_factor = 0.9;
  double skin_factor = 0.5;
  double stiffness_factor = 1.0;
};

/// Under MPI, contact partners owned by other ranks come as contact ghosts: at each pair-list
/// build every rank sends the owned nodes within the list's reach of another rank's owned
/// nodes' bounding box (current positions), and their positions travel every step until the
/// next build. Each pair's partners are summed in global id order, so the forces do not depend
/// on the ranks.
class ShortRangeForces {
 public:
  /// Per contact row: global id, smallest lattice spacing, micromodulus, volume.
  using Constants = Kokkos::View<double* [4], Kokkos::LayoutRight, MemSpace>;

  /// Per local node (owned first): `spacing` the smallest lattice spacing of its region,
  /// `stiffness` its micromodulus, its volume and global id; `owned` the owned count.
  ShortRangeForces(const ShortRangeSettings& settings, const ScalarField& spacing,
                   const ScalarField& stiffness, const ScalarField& volume,
                   const IndexField& global_id, int owned);

  /// Rebuilds the pair list when needed (collective), then adds the repulsion to the owned
  /// nodes' `force`.
  void add_forces(const VectorField& y, const VectorField& force);
  /// This rank's share (owned nodes) of the energy of the overlaps at the last add_forces [J],
  /// or the share restore_energy gave since (a restart's, until its first step).
  double energy() const;
  void restore_energy(double share) { restored_energy_ = share; }
  /// A bound on the stiffness the repulsion adds to a node, per unit volume (12 partners at
  /// once), for the stable time step; over all ranks.
  double stable_step_stiffness() const;
  long rebuilds() const { return rebuilds_; }

 private:
  void rebuild();

  ShortRangeSettings settings_;
  int owned_ = 0;
  Constants own_;         // the owned nodes'
  Constants node_;        // owned nodes, then contact ghosts
  VectorField position_;  // current, of node_'s rows
  VectorField built_at_;  // at the last build
  Halo halo_;             // the contact ghosts' owners
  double max_spacing_ = 0;
  BondList pairs_;
  long rebuilds_ = 0;
  std::optional<double> restored_energy_;
};

/// ShortRangeForces::add_forces as a force term; `forces` must outlive it.
class ShortRangeTerm final : public ForceTerm {
 public:
  explicit ShortRangeTerm(ShortRangeForces& forces) : forces_(&forces) {}
  const char* phase() const override { return "contact"; }
  void add(const ForceInput& in, const VectorField& force) override {
    forces_->add_forces(in.y, force);
  }

 private:
  ShortRangeForces* forces_;
};

}  // namespace pdimpact
