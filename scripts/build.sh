#!/usr/bin/env bash
# Sets up dependencies (scripts/bootstrap.sh) and builds pdimpact in Release into build/.
# Idempotent and incremental: a second run only checks and rebuilds what changed.
# Environment: PDIMPACT_BUILD (build directory, default <repo>/build), PDIMPACT_DEPS, JOBS.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/bootstrap.sh"
deps=${PDIMPACT_DEPS:-/opt/pdimpact-deps}
build=${PDIMPACT_BUILD:-$root/build}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$(cat "$deps/trilinos-prefix")"
fi
nice cmake --build "$build" -j "${JOBS:-$(nproc)}"
