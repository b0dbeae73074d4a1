#pragma once
// The lamina bond model (material/lamina_model.hpp, its kernels solver/lamina_forces.hpp) as a
// BondModel. Always a deck's first model: its kernels write the force.
#include "pdimpact/material/lamina_model.hpp"
#include "pdimpact/solver/bond_model.hpp"

namespace pdimpact {

class LaminaBondModel final : public BondModel {
 public:
  /// Works on `model`, which must outlive it.
  explicit LaminaBondModel(LaminaModel& model) : m_(&model) {}

  const BondList& bonds() const override { return m_->bonds; }
  void compute_forces(const BondModelInput& in, const VectorField& force, bool add) override;
  double strain_energy(const BondModelInput& in) const override;
  double stable_time_step(const ScalarField& density, const ScalarField& volume, int count,
                          double node_spring, double extra_per_volume,
                          const ScalarField& extra_per_node) const override;
  void node_stiffness(const ScalarField& volume, const ScalarField& stiffness,
                      int count) const override;
  double max_node_stiffness(const ScalarField& volume, int count) const override;
  /// Fibre, matrix and interply (delamination) damage, and with a skin-stringer bondline its
  /// disbond (solver/lamina_damage.hpp).
  std::vector<NamedNodeField> family_damage(int count) const override;
  /// The arrays for_each_array marks as state, per bond.
  std::vector<BondState> checkpoint_state() const override;
  std::size_t node_bytes() const override;
  std::size_t bond_bytes() const override;

 private:
  LaminaModel* m_;
};

}  // namespace pdimpact
