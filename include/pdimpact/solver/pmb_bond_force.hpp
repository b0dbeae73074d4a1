#pragma once
// The PMB bond loop: the physics of one bond as small inline functions, and the labelled kernels
// that sweep the full bond list with them.
#include "pdimpact/core/math.hpp"
#include "pdimpact/core/types.hpp"
#include "pdimpact/family/bond_list.hpp"
#include "pdimpact/material/pmb_properties.hpp"

namespace pdimpact {

/// Bond constants are symmetric in (i, j), so both stored copies of a bond see the same values.
KOKKOS_INLINE_FUNCTION double bond_stiffness(double ki, double kj) {
  return 0.5 * (ki + kj);
}
KOKKOS_INLINE_FUNCTION double bond_critical_stretch(double si, double sj) {
  return si < sj ? si : sj;
}
/// Micro-potential of a bond per unit volume squared: w = c s^2 |xi| / 2.
KOKKOS_INLINE_FUNCTION double bond_energy(double c, double stretch, double length) {
  return 0.5 * c * stretch * stretch * length;
}

/// Everything the bond kernels read: current positions and the per-node and per-bond constants.
struct BondKernelData {
  VectorField y;  // current position x + u
  ScalarField volume;
  ScalarField stiffness;
  ScalarField critical_stretch;
  OffsetField offsets;
  IndexField neighbors;
  ScalarField inv_length;
  FlagField broken;
  /// Per owned node, 1 where its neighbours share its constants (mark_shared_constants), so that
  /// the force loop takes the node's own instead of gathering theirs; may be empty.
  FlagField shared_constants;
};

/// Shared constants: every neighbour has the node's volume and critical stretch exactly and its
/// stiffness to this relative difference. Node Family calibration gives interior nodes
/// stiffnesses that differ only by the round-off of their family sums (~1e-15); taking the
/// node's own for (k_i + k_j) / 2 changes a bond's force by at most half the tolerance
/// (relative), and never its failure (the limits are equal).
constexpr double kSharedStiffnessTolerance = 1e-12;
/// shared_constants for nodes [0, count) of `data` (the constants of ghosts must be set).
FlagField mark_shared_constants(const BondKernelData& data, int count);

/// Force density on each node from its bonds; breaks bonds whose stretch exceeds s0 (tension).
/// Returns nothing; writes `force` (overwritten, not accumulated).
void compute_bond_forces(const BondKernelData& data, const VectorField& force, int count);
/// The same, added to `force` (a mixed deck's PMB bonds after the lamina's forces).
void add_bond_forces(const BondKernelData& data, const VectorField& force, int count);

/// Strain energy density W_i = 1/2 sum_j w_ij V_j of each node [J/m^3].
void compute_strain_energy_density(const BondKernelData& data, const ScalarField& energy,
                                   int count);

/// Total strain energy sum_i W_i V_i [J].
double total_strain_energy(const BondKernelData& data, int count);

/// Each node's spring stiffness per volume on its intact bonds, sum_j V_j c_ij / |xi_ij|
/// [N/m^4] (a mixed deck's PMB share of the stable step).
void compute_node_bond_stiffness(const BondKernelData& data, const ScalarField& stiffness,
                                 int count);

/// Silling-Askari stable step min_i sqrt(2 rho_i / (sum_j V_j c_ij / |xi_ij| + k / V_i)) [s],
/// before the safety factor; `node_spring` k [N/m] is a contact spring every node may carry.
/// `extra_per_volume` [N/m^4] is further stiffness per unit volume (short-range forces).
double stable_time_step(const BondKernelData& data, const ScalarField& density, int count,
                        double node_spring = 0, double extra_per_volume = 0);

/// The largest spring stiffness of a node on its bonds, max_i V_i sum_j V_j c_ij / |xi_ij|
/// [N/m]: the scale of the default contact stiffness.
double max_node_stiffness(const BondKernelData& data, int count);

}  // namespace pdimpact
