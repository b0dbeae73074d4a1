#!/usr/bin/env bash
# Sets up, builds and runs the shipped default deck (xml/pmb_tension.xml) with 2 threads.
# Output goes to ./pmb_tension_output/ (fields.xdmf opens in ParaView).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/build.sh"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} OMP_PROC_BIND=spread OMP_PLACES=threads
"${PDIMPACT_BUILD:-$root/build}/src/pdimpact" run "$root/xml/pmb_tension.xml" "$@"
