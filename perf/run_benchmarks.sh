#!/usr/bin/env bash
# Runs the PMB cube benchmark at 60^3, 100^3 and 140^3 with 1 and 2 threads and prints the figures
# reported in perf/README.md.
# usage: perf/run_benchmarks.sh [build directory]   (default: build)
set -euo pipefail
build=${1:-build}
exe="$build/perf/pdimpact_bench_pmb_cube"
[ -x "$exe" ] || { echo "no $exe: build the project first (see README)" >&2; exit 1; }
export OMP_PROC_BIND=spread OMP_PLACES=threads
for side_steps in "60 100" "100 30" "140 10"; do
  set -- $side_steps
  for threads in 1 2; do
    OMP_NUM_THREADS=$threads "$exe" "$1" "$2"
    echo
  done
done
