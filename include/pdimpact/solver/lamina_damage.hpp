#pragma once
// Damage of the lamina bond model by family, per node: the broken fraction of the node's fibre
// bonds, of its matrix bonds, of its interply bonds within a laminate (delamination) and of its
// interply bonds across a skin-stringer bondline (disbond). A node without bonds of a kind has
// damage 0 in it.
#include <cstdint>

#include "pdimpact/core/types.hpp"
#include "pdimpact/material/lamina_model.hpp"

namespace pdimpact {

struct FamilyDamage {
  ScalarField fiber, matrix, delamination;
  ScalarField disbond;  // left unallocated (and unwritten) where the model has no bondline
};

void compute_lamina_damage(const LaminaModel& model, const FamilyDamage& damage, int count);

/// End-of-run figures: broken bonds by family (each bond counted once; interply bonds within
/// laminates and across bondlines apart), the delaminated area summed over all interfaces
/// within laminates and projected on the x-y plane (a C-scan's view), one dx^2 of interface per
/// interply bond, the disbonded bondline area (one dx^2 per bondline bond), and the x and y
/// extents of all damage, of fibre breakage, of matrix cracking, of delamination and of disbond
/// (a node counts where it has a broken bond of the kind). `count` owned nodes; the figures are
/// over all ranks (collective).
struct LaminaDamageSummary {
  std::int64_t fiber_bonds = 0, matrix_bonds = 0, interply_bonds = 0, bondline_bonds = 0;
  double delaminated_area = 0, projected_delaminated_area = 0, disbonded_area = 0;  // [m^2]
  double damage_extent[2] = {0, 0}, delamination_extent[2] = {0, 0};                // x, y [m]
  double fiber_extent[2] = {0, 0}, matrix_extent[2] = {0, 0}, disbond_extent[2] = {0, 0};
};
LaminaDamageSummary summarize_lamina_damage(const LaminaModel& model, const VectorField& x,
                                            int count, double in_plane_spacing);

}  // namespace pdimpact
