#pragma once
// Scatter of the failure strains: real laminates and resins do not fail at one strain, and a
// ballistic-limit ensemble needs shots that differ as real shots do. Each failure limit is
// multiplied by a log-normal factor of mean 1 and the deck's coefficient of variation, drawn
// from the seed and the global ids of the bond's ends (core/random.hpp), so a seed and a deck
// give the same model on any number of threads and ranks.
#include <cstdint>

#include "pdimpact/core/types.hpp"
#include "pdimpact/material/lamina_model.hpp"

namespace pdimpact {

struct StrengthScatter {
  double coefficient_of_variation = 0;
  std::uint64_t seed = 1;
};

/// PMB: each node's critical stretch times its factor (a bond takes the smaller of its ends',
/// as without scatter). Before distribution: `global_id` of all `count` nodes.
void scatter_critical_stretch(const ScalarField& critical_stretch, const IndexField& global_id,
                              int count, const StrengthScatter& scatter);

/// Lamina: each fibre and matrix bond's tension and compression limits times the factor of the
/// bond (its two ends' global ids, in either order, so both stored copies agree). Interply
/// bonds keep the cohesive law's limits, which come with its toughness.
void scatter_failure_strains(LaminaModel& model, const IndexField& global_id, int count,
                             const StrengthScatter& scatter);

}  // namespace pdimpact
