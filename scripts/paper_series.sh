#!/usr/bin/env bash
# Runs or continues one of the paper panels' V50 series, as documented in its results directory.
#   usage: scripts/paper_series.sh flat_inertia|stringer_h3|stringer_ply_by_ply [RUN_DIR]
# RUN_DIR (default ../runs/<series> beside the checkout) holds the running series: checkpoints,
# snapshots. A fresh RUN_DIR is first seeded from docs/results/<series>_shots with the shots
# already committed (scripts/series_results.py), so a series goes on where the last session's
# finished shots end, and a shot a kill cut off goes on from its checkpoint while RUN_DIR lives.
# Commit finished shots with: scripts/series_results.py collect RUN_DIR docs/results/<series>_shots
# Environment: THREADS (OpenMP threads, default 2), PDIMPACT (binary, default build/src/pdimpact).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
series=${1:?usage: $0 flat_inertia|stringer_h3|stringer_ply_by_ply [RUN_DIR]}
case $series in
  flat_inertia)
    # The flat deck with its Interply Inertia (2026-12-25): 365 ft/s rebounded and 400 ft/s
    # perforated in single runs, then the ensemble as the lumped series (docs/results/
    # flat_h3_shots) had it, centred on that bracket's middle (382.5 ft/s); V50 came out near
    # its lower end, so added shots below it (Added Velocities, binary pdimpact_48462a5_added:
    # the series' code with that parameter): 350 355 360, then 340 345 ft/s to close the
    # interval's lower side (new speeds go at the list's end: the shots keep their numbers).
    deck=xml/impact/flat_panel_paper.xml
    settings=("Ballistic Limit/Velocities=365 400 ft/s" "Ballistic Limit/Tolerance=10 ft/s"
              "Ballistic Limit/Ensemble Shots=8" "Ballistic Limit/Ensemble Spread=20 ft/s"
              "Ballistic Limit/Added Velocities=350 355 360 340 345 ft/s"
              "Ballistic Limit/Impact Point Scatter=0.1 in" "Ballistic Limit/Obliquity Scatter=2 deg"
              "Output/Checkpoint Interval=1000") ;;
  stringer_h3)
    deck=xml/impact/stringer_panel_paper.xml
    settings=("Ballistic Limit/Velocities=460 425 415 ft/s" "Ballistic Limit/Tolerance=10 ft/s"
              "Ballistic Limit/Ensemble Shots=8" "Ballistic Limit/Ensemble Spread=20 ft/s"
              "Ballistic Limit/Impact Point Scatter=0.1 in" "Ballistic Limit/Obliquity Scatter=2 deg"
              "Output/Checkpoint Interval=2000") ;;
  stringer_ply_by_ply)
    # 440 ft/s first (it perforated at 33.8 m/s, 2026-12-25), then 420 ft/s: a rebound there
    # closes the 20 ft/s bracket issue 13 allows for this panel; a perforation asks for a
    # lower speed in this list (the driver bisects only between a stopped and a perforating
    # shot).
    deck=xml/impact/stringer_panel_ply_by_ply.xml
    settings=("Ballistic Limit/Velocities=440 420 ft/s" "Ballistic Limit/Tolerance=20 ft/s"
              "Output/Checkpoint Interval=1000") ;;
  *) echo "error: unknown series '$series' (expected flat_inertia, stringer_h3 or stringer_ply_by_ply)" >&2; exit 2 ;;
esac
run=${2:-$root/../runs/$series}
results=$root/docs/results/${series}_shots
if [ ! -f "$run/shots.csv" ] && [ -f "$results/shots.csv" ]; then
  /usr/bin/python3 "$root/scripts/series_results.py" seed "$results" "$run"
fi
mkdir -p "$run"
set_args=()
for s in "${settings[@]}"; do set_args+=(--set "$s"); done
export OMP_NUM_THREADS=${THREADS:-2} OMP_PROC_BIND=spread OMP_PLACES=threads
# Transparent huge pages for the large arrays where the system leaves them to madvise (glibc
# 2.35+; older ones ignore it): results bitwise the same, steps 1.6-4 % faster (perf/README.md).
export GLIBC_TUNABLES=${GLIBC_TUNABLES:-glibc.malloc.hugetlb=1}
exec nice "${PDIMPACT:-$root/build/src/pdimpact}" v50 "$root/$deck" --output "$run" --resume \
  "${set_args[@]}"
