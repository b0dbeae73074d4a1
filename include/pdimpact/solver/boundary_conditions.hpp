#pragma once
// Boundary conditions on node sets: fixed components, prescribed velocity (ramped or a half-sine
// pulse), an initial velocity field v = v0 + G (x - origin), a body force density, no failure
// (bonds touching the set never break: the tabs of a coupon), and an initial delamination
// (interply bonds within the set start broken: a DCB insert).
#include <array>
#include <string>
#include <vector>

#include "pdimpact/core/types.hpp"
#include "pdimpact/geometry/node_set.hpp"
#include "pdimpact/solver/force_term.hpp"

namespace pdimpact {

struct BoundaryCondition {
  enum class Type { Fixed, PrescribedVelocity, InitialVelocity, BodyForce, NoFailure, Delaminated };
  enum class Profile { Ramp, HalfSine };

  std::string name;
  Type type = Type::Fixed;
  int node_set = 0;
  std::array<bool, 3> components{true, true, true};  // Fixed, PrescribedVelocity
  std::array<double, 3> value{};                     // velocity [m/s] or force density [N/m^3]
  Profile profile = Profile::Ramp;                   // PrescribedVelocity, BodyForce
  double ramp_time = 0;                              // [s]: linear rise from zero
  double duration = 0;                               // [s]: half-sine length
  std::array<double, 9> gradient{};                  // InitialVelocity, row-major dv_i/dx_j [1/s]
  std::array<double, 3> origin{};

  /// Time function multiplying `value`.
  double factor(double time) const;
  bool constrains_velocity() const {
    return type == Type::Fixed || type == Type::PrescribedVelocity;
  }
};

/// Sets the constrained velocity components of the condition's nodes for time `time`.
void apply_velocity_constraint(const BoundaryCondition& bc, const NodeSet& set,
                               const VectorField& v, double time);
/// Adds the body force density at `time` to `force`.
void apply_body_force(const BoundaryCondition& bc, const NodeSet& set, const VectorField& force,
                      double time);
/// The deck's Body Force conditions as one force term; `conditions` and `sets` must outlive it.
class BodyForces final : public ForceTerm {
 public:
  BodyForces(const std::vector<BoundaryCondition>& conditions, const std::vector<NodeSet>& sets)
      : conditions_(&conditions), sets_(&sets) {}
  const char* phase() const override { return "boundary conditions"; }
  void add(const ForceInput& in, const VectorField& force) override;

 private:
  const std::vector<BoundaryCondition>* conditions_;
  const std::vector<NodeSet>* sets_;
};
/// Sets the initial velocity field on the condition's nodes.
void apply_initial_velocity(const BoundaryCondition& bc, const NodeSet& set, const VectorField& x,
                            const VectorField& v);
/// Force the supports exert on the set: -sum_i V_i f_i over the constrained nodes [N].
std::array<double, 3> reaction_force(const NodeSet& set, const ScalarField& volume,
                                     const VectorField& force);

}  // namespace pdimpact
