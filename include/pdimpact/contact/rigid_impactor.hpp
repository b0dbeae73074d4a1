#pragma once
// A rigid impactor (translation only) in penalty contact with the nodes: a node inside the
// impactor's surface by a depth d is pushed out along the surface normal by k d, and the
// reaction moves the impactor. Its shapes: contact/impactor_shapes.hpp.
#include <array>
#include <string>

#include "pdimpact/contact/impactor_shapes.hpp"
#include "pdimpact/core/types.hpp"
#include "pdimpact/solver/force_term.hpp"

namespace pdimpact {

struct RigidImpactor {
  ImpactorShape shape;
  double mass = 0;                   // [kg]
  std::array<double, 3> position{};  // nose centre [m]
  std::array<double, 3> velocity{};  // [m/s]
  std::array<double, 3> axis{};      // unit flight direction of the nose
  double contact_stiffness = 0;      // penalty stiffness per node [N/m]
  double friction = 0;               // Coulomb coefficient
  std::array<double, 3> force{};     // contact force on the impactor, last evaluation [N]
  double contact_energy = 0;         // sum k d^2 / 2 [J]

  double kinetic_energy() const;
};

/// Adds the contact force densities to the first `count` (owned) nodes' `force` and sets the
/// impactor's force and contact energy, summed over all ranks (collective) in global node order
/// (`global_id`), so the impactor's motion depends on neither the threads nor the ranks.
void apply_contact(RigidImpactor& impactor, const VectorField& y, const VectorField& v,
                   const ScalarField& volume, const VectorField& force, int count,
                   const IndexField& global_id);

/// apply_contact as a force term; `impactor` must outlive it.
class ImpactorContact final : public ForceTerm {
 public:
  explicit ImpactorContact(RigidImpactor& impactor) : impactor_(&impactor) {}
  const char* phase() const override { return "contact"; }
  void add(const ForceInput& in, const VectorField& force) override {
    apply_contact(*impactor_, in.y, in.v, in.volume, force, in.owned, in.global_id);
  }

 private:
  RigidImpactor* impactor_;
};

}  // namespace pdimpact
