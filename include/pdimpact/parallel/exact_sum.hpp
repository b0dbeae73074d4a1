#pragma once
// A global sum that is the same bit for bit on any number of threads and ranks: each term is
// rounded to a fixed-point grid set by the largest term (2^-(62 - log2 N) of it, N the terms
// over all ranks) and the integers are summed exactly. For set-up quantities a run's trajectory
// depends on (the time step), where a floating-point sum's order would make it depend on the
// partition.
#include "pdimpact/core/types.hpp"

namespace pdimpact {

/// The sum of terms(0 .. count - 1) over all ranks, to within count x 2^-(62 - log2 N) of the
/// largest |term|; NaN if a term is not finite. Collective.
double exact_sum(const ScalarField& terms, int count);

}  // namespace pdimpact
