cmake_minimum_required(VERSION 3.16)
project(pdimpact VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PDIMPACT_NATIVE "Tune kernels for the build machine's CPU (-march=native)" ON)
option(PDIMPACT_TESTS "Build the GoogleTest suite" ON)
option(PDIMPACT_PERF "Build the benchmarks in perf/" ON)

# Any Trilinos whose Kokkos has the OpenMP backend: pass Trilinos_DIR or CMAKE_PREFIX_PATH.
find_package(Trilinos REQUIRED COMPONENTS Kokkos Teuchos)
include(cmake/RequireKokkosOpenMP.cmake)
pdimpact_require_kokkos_openmp()

find_package(OpenMP REQUIRED)
find_package(MPI REQUIRED COMPONENTS C CXX)
set(HDF5_PREFER_PARALLEL TRUE)
find_package(HDF5 REQUIRED COMPONENTS C)

add_subdirectory(src)
if(PDIMPACT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PDIMPACT_PERF)
  add_subdirectory(perf)
endif()
