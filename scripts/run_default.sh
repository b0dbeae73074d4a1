#!/usr/bin/env bash
# Sets up, builds and runs the shipped default deck (xml/impact/pmb_plate_quick.xml: a steel
# ball on a clamped plate) with 2 threads. Output goes to ./pmb_plate_quick_output/
# (fields.xdmf opens in ParaView; summary.txt says perforation or rebound).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/build.sh"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} OMP_PROC_BIND=spread OMP_PLACES=threads
"${PDIMPACT_BUILD:-$root/build}/src/pdimpact" run "$root/xml/impact/pmb_plate_quick.xml" "$@"
