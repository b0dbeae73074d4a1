# Fails configuration with a clear message when the Trilinos found has a Kokkos without OpenMP
# (Debian's binary libtrilinos-kokkos-dev, for example, is Serial only). Reads the backend list
# from Kokkos' generated KokkosCore_config.h.
function(pdimpact_require_kokkos_openmp)
  find_file(PDIMPACT_KOKKOS_CONFIG_H KokkosCore_config.h
    PATHS ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS} NO_DEFAULT_PATH)
  if(NOT PDIMPACT_KOKKOS_CONFIG_H)
    message(FATAL_ERROR "pdimpact: no KokkosCore_config.h under the Trilinos found in "
      "${Trilinos_DIR}; is Kokkos enabled in that Trilinos?")
  endif()
  file(STRINGS "${PDIMPACT_KOKKOS_CONFIG_H}" openmp_line REGEX "^#define KOKKOS_ENABLE_OPENMP")
  if(NOT openmp_line)
    message(FATAL_ERROR
      "pdimpact needs Kokkos with the OpenMP backend, but the Trilinos found in "
      "${Trilinos_DIR} has a Kokkos without it (no KOKKOS_ENABLE_OPENMP in "
      "${PDIMPACT_KOKKOS_CONFIG_H}). Debian's binary Trilinos is Serial only. Run "
      "scripts/bootstrap.sh to build Trilinos with OpenMP into /opt/pdimpact-deps, or point "
      "Trilinos_DIR / CMAKE_PREFIX_PATH at another one.")
  endif()
  message(STATUS "pdimpact: Kokkos with OpenMP from ${Trilinos_DIR}")
endfunction()
