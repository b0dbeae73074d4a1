#pragma once
// The PMB bond model (solver/pmb_bond_force.hpp's kernels) as a BondModel: a bond list and the
// per-node constants its bonds take (pmb_properties.hpp). A pure PMB deck's whole bond list, or
// a mixed deck's PMB part (material/mixed_model.hpp).
#include "pdimpact/material/pmb_properties.hpp"
#include "pdimpact/solver/bond_model.hpp"
#include "pdimpact/solver/pmb_bond_force.hpp"

namespace pdimpact {

class PmbModel final : public BondModel {
 public:
  /// Shares the arrays (Kokkos views) of `bonds` and of the constants `stiffness` and
  /// `critical_stretch`.
  PmbModel(const BondList& bonds, const ScalarField& stiffness, const ScalarField& critical_stretch)
      : bonds_(bonds), stiffness_(stiffness), critical_stretch_(critical_stretch) {}

  const BondList& bonds() const override { return bonds_; }
  /// The kernels' view of the model at positions y.
  BondKernelData data(const VectorField& y, const ScalarField& volume) const;

  void compute_forces(const BondModelInput& in, const VectorField& force, bool add) override;
  double strain_energy(const BondModelInput& in) const override;
  double stable_time_step(const ScalarField& density, const ScalarField& volume, int count,
                          double node_spring, double extra_per_volume,
                          const ScalarField& extra_per_node) const override;
  void node_stiffness(const ScalarField& volume, const ScalarField& stiffness,
                      int count) const override;
  double max_node_stiffness(const ScalarField& volume, int count) const override;
  std::size_t node_bytes() const override;
  std::size_t bond_bytes() const override;

 private:
  BondList bonds_;
  ScalarField stiffness_, critical_stretch_;
  /// mark_shared_constants of the owned nodes, made at the first force evaluation (the volumes
  /// and the ghosts' constants are set by then and never change).
  FlagField shared_constants_;
};

}  // namespace pdimpact
