#!/usr/bin/env bash
# Sets up dependencies (scripts/bootstrap.sh) and builds pdimpact in Release into build/.
# Idempotent and incremental: a second run only checks and rebuilds what changed.
# Environment: PDIMPACT_BUILD (build directory, default <repo>/build), PDIMPACT_DEPS, JOBS.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${PDIMPACT_BUILD:-$root/build}
# A build directory configured for another checkout would build that checkout's sources.
if [ -f "$build/CMakeCache.txt" ]; then
  configured=$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$build/CMakeCache.txt")
  if [ -n "$configured" ] && [ "$(cd "$configured" 2>/dev/null && pwd -P)" != "$(cd "$root" && pwd -P)" ]; then
    echo "error: $build was configured for the sources in $configured, not $root;" \
      "remove it (rm -rf $build) or set PDIMPACT_BUILD to another directory" >&2
    exit 1
  fi
fi
bash "$root/scripts/bootstrap.sh"
deps=${PDIMPACT_DEPS:-/opt/pdimpact-deps}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_PREFIX_PATH="$(cat "$deps/trilinos-prefix")"
fi
nice cmake --build "$build" -j "${JOBS:-$(nproc)}"
