#include "pdimpact/solver/boundary_conditions.hpp"

#include <cmath>
#include <sstream>

namespace pdimpact {

double BoundaryCondition::factor(double time) const {
  if (profile == Profile::HalfSine) {
    return time < duration ? std::sin(3.14159265358979323846 * time / duration) : 0.0;
  }
  return ramp_time > 0 && time < ramp_time ? time / ramp_time : 1.0;
}

void apply_velocity_constraint(const BoundaryCondition& bc, const NodeSet& set,
                               const VectorField& v, double time) {
  const double f = bc.type == BoundaryCondition::Type::Fixed ? 0.0 : bc.factor(time);
  const double v0 = bc.value[0] * f, v1 = bc.value[1] * f, v2 = bc.value[2] * f;
  const bool c0 = bc.components[0], c1 = bc.components[1], c2 = bc.components[2];
  const auto nodes = set.nodes;
  Kokkos::parallel_for(
      "pdimpact::velocity_constraint", NodeRange(0, set.size()), KOKKOS_LAMBDA(int k) {
        const int i = nodes(k);
        if (c0) v(i, 0) = v0;
        if (c1) v(i, 1) = v1;
        if (c2) v(i, 2) = v2;
      });
}

void apply_body_force(const BoundaryCondition& bc, const NodeSet& set, const VectorField& force,
                      double time) {
  const double f = bc.factor(time);
  const double b0 = bc.value[0] * f, b1 = bc.value[1] * f, b2 = bc.value[2] * f;
  const auto nodes = set.nodes;
  Kokkos::parallel_for(
      "pdimpact::body_force", NodeRange(0, set.size()), KOKKOS_LAMBDA(int k) {
        const int i = nodes(k);
        force(i, 0) += b0;
        force(i, 1) += b1;
        force(i, 2) += b2;
      });
}

void BodyForces::add(const ForceInput& in, const VectorField& force) {
  for (const auto& bc : *conditions_) {
    if (bc.type == BoundaryCondition::Type::BodyForce) {
      apply_body_force(bc, (*sets_)[bc.node_set], force, in.time);
    }
  }
}

void apply_initial_velocity(const BoundaryCondition& bc, const NodeSet& set, const VectorField& x,
                            const VectorField& v) {
  const auto g = bc.gradient;
  const auto o = bc.origin;
  const auto v0 = bc.value;
  const auto nodes = set.nodes;
  Kokkos::parallel_for(
      "pdimpact::initial_velocity", NodeRange(0, set.size()), KOKKOS_LAMBDA(int k) {
        const int i = nodes(k);
        const double r[3] = {x(i, 0) - o[0], x(i, 1) - o[1], x(i, 2) - o[2]};
        for (int a = 0; a < 3; ++a) {
          v(i, a) = v0[a] + g[3 * a] * r[0] + g[3 * a + 1] * r[1] + g[3 * a + 2] * r[2];
        }
      });
}

std::array<double, 3> reaction_force(const NodeSet& set, const ScalarField& volume,
                                     const VectorField& force) {
  std::array<double, 3> r{};
  const auto nodes = set.nodes;
  for (int d = 0; d < 3; ++d) {
    double sum = 0;
    Kokkos::parallel_reduce(
        "pdimpact::reaction_force", NodeRange(0, set.size()),
        KOKKOS_LAMBDA(int k, double& s) { s -= volume(nodes(k)) * force(nodes(k), d); }, sum);
    r[d] = sum;
  }
  return r;
}

}  // namespace pdimpact
