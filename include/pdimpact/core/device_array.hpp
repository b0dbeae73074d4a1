#pragma once
// A host vector copied into a new labelled View in the kernels' memory space.
#include <string>
#include <vector>

#include "pdimpact/core/types.hpp"

namespace pdimpact {

template <class T>
Kokkos::View<T*, MemSpace> to_device(const std::vector<T>& v, const std::string& label) {
  Kokkos::View<T*, MemSpace> d(label, v.size());
  auto h = Kokkos::create_mirror_view(d);
  for (std::size_t k = 0; k < v.size(); ++k) h(k) = v[k];
  Kokkos::deep_copy(d, h);
  return d;
}

}  // namespace pdimpact
