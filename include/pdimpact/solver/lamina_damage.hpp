#pragma once
// Damage of the lamina bond model by family, per node: the broken fraction of the node's fibre
// bonds, of its matrix bonds and of its interply bonds (delamination). A node without bonds of
// a family has damage 0 in it.
#include <cstdint>

#include "pdimpact/core/types.hpp"
#include "pdimpact/material/lamina_model.hpp"

namespace pdimpact {

struct FamilyDamage {
  ScalarField fiber, matrix, delamination;
};

void compute_lamina_damage(const LaminaModel& model, const FamilyDamage& damage, int count);

/// End-of-run figures: broken bonds by family (each bond counted once), the delaminated area
/// summed over all interfaces and projected on the x-y plane (a C-scan's view), one dx^2 of
/// interface per interply bond, and the x and y extents of all damage, of fibre breakage, of
/// matrix cracking and of delamination (a node counts where it has a broken bond of the kind).
/// `count` owned nodes; the figures are over all ranks (collective).
struct LaminaDamageSummary {
  std::int64_t fiber_bonds = 0, matrix_bonds = 0, interply_bonds = 0;
  double delaminated_area = 0, projected_delaminated_area = 0;        // [m^2]
  double damage_extent[2] = {0, 0}, delamination_extent[2] = {0, 0};  // x, y [m]
  double fiber_extent[2] = {0, 0}, matrix_extent[2] = {0, 0};         // x, y [m]
};
LaminaDamageSummary summarize_lamina_damage(const LaminaModel& model, const VectorField& x,
                                            int count, double in_plane_spacing);

}  // namespace pdimpact
