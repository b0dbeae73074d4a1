#pragma once
// Device-callable math that works from Kokkos 3.4 (Experimental namespace) through 4.x.
#include <Kokkos_Core.hpp>

/// Vectorises a host loop that sums into the scalars listed (OpenMP simd reduction). Without it
/// the compiler may not reorder a floating-point sum, and the bond loops stay scalar.
/// PDIMPACT_SIMD8_SUM caps the vector at 8 lanes, for loops over one node's lamina in-layer
/// bonds (12-24): GCC otherwise takes 16 lanes (32-bit indices in 64-byte vectors), and a loop
/// shorter than that never reaches its vector body.
#if defined(KOKKOS_ENABLE_OPENMP) && !defined(__CUDA_ARCH__) && !defined(__HIP_DEVICE_COMPILE__)
#define PDIMPACT_PRAGMA(text) _Pragma(#text)
#define PDIMPACT_SIMD_SUM(...) PDIMPACT_PRAGMA(omp simd reduction(+ : __VA_ARGS__))
#define PDIMPACT_SIMD8_SUM(...) PDIMPACT_PRAGMA(omp simd safelen(8) reduction(+ : __VA_ARGS__))
#else
#define PDIMPACT_SIMD_SUM(...)
#define PDIMPACT_SIMD8_SUM(...)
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
