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
#include "pdimpact/core/types.hpp"
#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/input/deck.hpp"
#include "pdimpact/input/schema.hpp"

namespace pdimpact {

struct ShortRangeSettings {
  double radius_factor = 0.9;
  double skin_factor = 0.5;
  double stiffness_factor = 1.0;
};

input::SchemaPtr short_range_schema();
ShortRangeSettings read_short_range(const input::Section& s);

class ShortRangeForces {
 public:
  /// `spacing` the smallest lattice spacing of each node's region; `stiffness` the nodes'
  /// micromoduli.
  ShortRangeForces(const ShortRangeSettings& settings, const ScalarField& spacing,
                   const ScalarField& stiffness, const ScalarField& volume);

  /// Rebuilds the pair list when needed, then adds the repulsion to `force`.
  void add_forces(const VectorField& y, const VectorField& force);
  /// Energy of the current overlaps [J].
  double energy(const VectorField& y) const;
  /// A bound on the stiffness the repulsion adds to a node, per unit volume (12 partners at
  /// once), for the stable time step.
  double stable_step_stiffness() const;
  long rebuilds() const { return rebuilds_; }

 private:
  void rebuild(const VectorField& y);

  ShortRangeSettings settings_;
  ScalarField spacing_, stiffness_, volume_;
  double max_spacing_ = 0;
  VectorField built_at_;  // positions at the last build
  BondList pairs_;
  long rebuilds_ = 0;
};

}  // namespace pdimpact
