#include "pdimpact/parallel/exact_sum.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "pdimpact/parallel/comm.hpp"

namespace pdimpact {

double exact_sum(const ScalarField& terms, int count) {
  double largest = 0;
  Kokkos::parallel_reduce(
      "pdimpact::exact_sum_largest", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, double& high) {
        // A NaN counts as infinite: the sum is then not finite either.
        const double t = terms(i), a = t < 0 ? -t : t == t ? t : INFINITY;
        high = a > high ? a : high;
      },
      Kokkos::Max<double>(largest));
  largest = comm::max(largest);
  if (!std::isfinite(largest)) return std::numeric_limits<double>::quiet_NaN();
  if (!(largest > 0)) return 0;
  // Each term at most 2^bits on the grid, so that the N terms' sum stays below 2^62.
  const std::int64_t total = comm::sum(static_cast<std::int64_t>(count));
  int bits = 62;
  for (std::int64_t n = 1; n < total; n *= 2) --bits;
  int exponent = 0;
  std::frexp(largest, &exponent);  // largest < 2^exponent
  const double scale = std::ldexp(1.0, bits - exponent);
  std::int64_t sum = 0;
  Kokkos::parallel_reduce(
      "pdimpact::exact_sum", NodeRange(0, count),
      KOKKOS_LAMBDA(int i, std::int64_t& s) { s += static_cast<std::int64_t>(terms(i) * scale); },
      sum);
  return static_cast<double>(comm::sum(sum)) / scale;
}

}  // namespace pdimpact
