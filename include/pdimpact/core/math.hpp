#pragma once
// Device-callable math that works from Kokkos 3.4 (Experimental namespace) through 4.x.
#include <Kokkos_Core.hpp>

/// Vectorises a host loop that sums into one or three scalars (OpenMP simd reduction). Without it
/// the compiler may not reorder a floating-point sum, and the bond loops stay scalar.
#if defined(KOKKOS_ENABLE_OPENMP) && !defined(__CUDA_ARCH__) && !defined(__HIP_DEVICE_COMPILE__)
#define PDIMPACT_PRAGMA(text) _Pragma(#text)
#define PDIMPACT_SIMD_SUM3(a, b, c) PDIMPACT_PRAGMA(omp simd reduction(+ : a, b, c))
#define PDIMPACT_SIMD_SUM1(a) PDIMPACT_PRAGMA(omp simd reduction(+ : a))
#else
#define PDIMPACT_SIMD_SUM3(a, b, c)
#define PDIMPACT_SIMD_SUM1(a)
#endif

namespace pdimpact {

KOKKOS_INLINE_FUNCTION double sqrt_(double v) {
#if KOKKOS_VERSION >= 30700
  return Kokkos::sqrt(v);
#else
  return Kokkos::Experimental::sqrt(v);
#endif
}

}  // namespace pdimpact
