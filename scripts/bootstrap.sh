#!/usr/bin/env bash
# Installs everything pdimpact needs on a bare Debian bookworm machine, idempotently:
#   1. Debian packages (compilers, CMake, Open MPI, parallel HDF5, GoogleTest, Google Benchmark,
#      Python post-processing stack);
#   2. Trilinos 13.2 (Kokkos with OpenMP + Serial, Teuchos with MPI) built from Debian's `trilinos`
#      source package into a fixed prefix. Debian's binary Kokkos has no OpenMP backend.
# A second run only checks (a stamp file in the prefix records a finished Trilinos install).
#
# Environment:
#   PDIMPACT_DEPS   prefix for built dependencies (default /opt/pdimpact-deps)
#   JOBS            parallel build jobs (default: number of cores)
set -euo pipefail

deps_prefix=${PDIMPACT_DEPS:-/opt/pdimpact-deps}
trilinos_version=13.2.0
trilinos_debian_version=13.2.0-4
trilinos_prefix="$deps_prefix/trilinos-$trilinos_version"
stamp="$trilinos_prefix/.pdimpact-complete"
jobs=${JOBS:-$(nproc)}

log() { printf '[bootstrap] %s\n' "$*"; }

debian_packages=(
  build-essential cmake pkg-config xz-utils libblas-dev liblapack-dev
  openmpi-bin libopenmpi-dev libhdf5-openmpi-dev hdf5-tools
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy python3-h5py python3-matplotlib
  clang-format
  paraview python3-paraview xvfb xauth  # for users, and the test that ParaView reads our output
)

install_debian_packages() {
  local missing=()
  for p in "${debian_packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    log "Debian packages: all present"
    return
  fi
  log "Debian packages: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# Writes a deb-src list for the machine's own Debian archive: the same URIs, suite and keyring as
# its `Types: deb` entry for this release, so no archive host is named in the repository.
write_deb_src_list() {
  local out=$1 codename
  codename=$(. /etc/os-release && echo "$VERSION_CODENAME")
  : >"$out"
  shopt -s nullglob
  local f
  for f in /etc/apt/sources.list.d/*.sources; do
    awk -v suite="$codename" '
      function flush() {
        if (types ~ /(^| )deb( |$)/ && (" " suites " ") ~ (" " suite " ") && uris != "") {
          printf "Types: deb-src\nURIs: %s\nSuites: %s\nComponents: main\n", uris, suite
          if (signed != "") printf "Signed-By: %s\n", signed
          printf "\n"
        }
        types = ""; uris = ""; suites = ""; signed = ""
      }
      /^[[:space:]]*$/ { flush(); next }
      /^#/ { next }
      /^Types:/     { sub(/^Types:[[:space:]]*/, "");     types = $0 }
      /^URIs:/      { sub(/^URIs:[[:space:]]*/, "");      uris = $0 }
      /^Suites:/    { sub(/^Suites:[[:space:]]*/, "");    suites = $0 }
      /^Signed-By:/ { sub(/^Signed-By:[[:space:]]*/, ""); signed = $0 }
      END { flush() }' "$f" >>"$out"
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    awk -v suite="$codename" '$1 == "deb" {
        uri = ""; opts = ""
        if ($2 ~ /^\[/) { for (i = 2; $i !~ /\]$/; i++) ; uri = $(i + 1); s = $(i + 2) } else { uri = $2; s = $3 }
        if (s == suite) printf "Types: deb-src\nURIs: %s\nSuites: %s\nComponents: main\n\n", uri, suite
      }' "$f" >>"$out"
  done
  [ -s "$out" ] || { echo "bootstrap: no Debian '$codename' entry in the apt sources to derive deb-src from" >&2; exit 1; }
}

fetch_trilinos_source() {
  local work=$1 aptdir="$1/apt"
  mkdir -p "$aptdir/lists/partial" "$aptdir/sources.list.d" "$aptdir/archives/partial"
  write_deb_src_list "$aptdir/sources.list.d/deb-src.sources"
  : >"$aptdir/sources.list"
  local opts=(-o "Dir::Etc::SourceList=$aptdir/sources.list"
              -o "Dir::Etc::SourceParts=$aptdir/sources.list.d"
              -o "Dir::State::Lists=$aptdir/lists"
              -o "Dir::Cache::Archives=$aptdir/archives" -o "APT::Sandbox::User=root")
  log "Trilinos: fetching Debian source package trilinos=$trilinos_debian_version"
  apt-get "${opts[@]}" update -qq
  (cd "$work" && apt-get "${opts[@]}" -qq source --download-only "trilinos=$trilinos_debian_version")
}

build_trilinos() {
  local work
  work=$(mktemp -d /tmp/pdimpact-trilinos.XXXXXX)
  trap 'rm -rf "$work"' RETURN
  fetch_trilinos_source "$work"
  local tarball
  tarball=$(ls "$work"/trilinos_"$trilinos_version"*.orig.tar.* | head -n 1)
  local top
  top=$( (tar -tf "$tarball" || true) | head -n 1 | cut -d/ -f1) # tar sees SIGPIPE from head
  log "Trilinos: unpacking the Kokkos and Teuchos parts of $(basename "$tarball")"
  # Only the top-level build files, TriBITS, the build-stats helpers its configure includes and the
  # two packages: about 34 MB instead of 827 MB.
  tar -xf "$tarball" -C "$work" --wildcards --no-wildcards-match-slash \
    "$top/*.cmake" "$top/CMakeLists.txt" "$top/Copyright.txt" "$top/LICENSE" "$top/README" \
    "$top/RELEASE_NOTES" 2>/dev/null || true
  tar -xf "$tarball" -C "$work" "$top/cmake" "$top/commonTools/build_stats" "$top/packages/kokkos" \
    "$top/packages/teuchos"
  [ -f "$work/$top/CMakeLists.txt" ] || { echo "bootstrap: $tarball has no $top/CMakeLists.txt" >&2; exit 1; }

  log "Trilinos: configuring (Kokkos OpenMP+Serial, Teuchos, MPI) into $trilinos_prefix"
  cmake -S "$work/$top" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_INSTALL_PREFIX="$trilinos_prefix" -DCMAKE_CXX_STANDARD=17 -DBUILD_SHARED_LIBS=ON \
    -DTrilinos_ENABLE_Fortran=OFF -DTrilinos_ENABLE_ALL_OPTIONAL_PACKAGES=OFF \
    -DTrilinos_ENABLE_Kokkos=ON -DTrilinos_ENABLE_Teuchos=ON -DTrilinos_ENABLE_OpenMP=ON \
    -DKokkos_ENABLE_SERIAL=ON -DKokkos_ENABLE_OPENMP=ON -DTPL_ENABLE_MPI=ON \
    -DTrilinos_ENABLE_TESTS=OFF -DTrilinos_ENABLE_EXAMPLES=OFF >"$work/configure.log" 2>&1 ||
    { tail -n 40 "$work/configure.log" >&2; exit 1; }
  log "Trilinos: building with $jobs jobs"
  cmake --build "$work/build" -j "$jobs" >"$work/build.log" 2>&1 || { tail -n 40 "$work/build.log" >&2; exit 1; }
  cmake --install "$work/build" >"$work/install.log" 2>&1 || { tail -n 40 "$work/install.log" >&2; exit 1; }
  date -u +%FT%TZ >"$stamp"
  log "Trilinos: installed"
}

install_debian_packages
if [ -f "$stamp" ]; then
  log "Trilinos $trilinos_version: present in $trilinos_prefix"
else
  rm -rf "$trilinos_prefix"
  build_trilinos
fi
echo "$trilinos_prefix" >"$deps_prefix/trilinos-prefix"
log "done: configure pdimpact with -DCMAKE_PREFIX_PATH=$trilinos_prefix"
