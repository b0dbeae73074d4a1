#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite with 2 OpenMP threads (ctest).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/build.sh"
export OMP_NUM_THREADS=2 OMP_PROC_BIND=spread OMP_PLACES=threads
cd "${PDIMPACT_BUILD:-$root/build}"
ctest --output-on-failure --timeout 600
