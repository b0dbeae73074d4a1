#pragma once
// Device-callable math that works from Kokkos 3.4 (Experimental namespace) through 4.x.
#include <Kokkos_Core.hpp>

namespace pdimpact {

KOKKOS_INLINE_FUNCTION double sqrt_(double v) {
#if KOKKOS_VERSION >= 30700
  return Kokkos::sqrt(v);
#else
  return Kokkos::Experimental::sqrt(v);
#endif
}

}  // namespace pdimpact
