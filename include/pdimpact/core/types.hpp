#pragma once
// Execution/memory spaces and the View types every kernel uses.
#include <Kokkos_Core.hpp>
#include <cstdint>

namespace pdimpact {

using ExecSpace = Kokkos::DefaultExecutionSpace;
using MemSpace = ExecSpace::memory_space;
using HostSpace = Kokkos::HostSpace;

using NodeRange = Kokkos::RangePolicy<ExecSpace, Kokkos::IndexType<int>>;

/// Per-node 3-vectors (reference position, displacement, velocity, force), node-major.
using VectorField = Kokkos::View<double* [3], Kokkos::LayoutRight, MemSpace>;
using ScalarField = Kokkos::View<double*, MemSpace>;
/// Per-node 2-vectors: coordinates in a laminate layer's own plane.
using PlaneField = Kokkos::View<double* [2], Kokkos::LayoutRight, MemSpace>;
using IndexField = Kokkos::View<int*, MemSpace>;
/// CSR row offsets; 64-bit so that bond counts above 2^31 work.
using OffsetField = Kokkos::View<std::int64_t*, MemSpace>;
/// Per-bond flags (broken, family): 32-bit, because one byte-wide access in a bond loop makes
/// GCC vectorise it 64 lanes wide, a width that a lamina node's 12-24 in-layer bonds never fill.
using Flag = std::int32_t;
using FlagField = Kokkos::View<Flag*, MemSpace>;

}  // namespace pdimpact
