#!/usr/bin/env bash
# Sets up, builds and runs the shipped default deck (xml/impact/flat_panel_quick.xml: a
# projectile on a clamped IM7/8552 quasi-isotropic panel at the paper's spacing, scaled down)
# with 2 threads. Output goes to ./flat_panel_quick_output/ (fields.xdmf opens in ParaView;
# summary.txt says perforation or rebound, with the damage by family).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/build.sh"
export OMP_NUM_THREADS=${OMP_NUM_THREADS:-2} OMP_PROC_BIND=spread OMP_PLACES=threads
"${PDIMPACT_BUILD:-$root/build}/src/pdimpact" run "$root/xml/impact/flat_panel_quick.xml" "$@"
