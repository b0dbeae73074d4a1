#!/usr/bin/env bash
# MPI figures of perf/README.md ("Distributed runs"):
#   1. the PMB cube (60^3 nodes, 100 steps) on 1 rank x 1 thread, 1 rank x 2 threads and
#      2 ranks x 1 thread, three rounds interleaved (this machine's timings drift);
#   2. halo volume per step against nodes per rank: the same cube cut into 2, 4, 8 and 16 ranks
#      (5 steps each; on this 2-core machine the ranks beyond 2 are oversubscribed, so only the
#      counts, not the times, mean anything).
# usage: perf/run_mpi_benchmarks.sh [build directory]   (default: build)
set -euo pipefail
build=${1:-build}
exe="$build/perf/pdimpact_bench_pmb_cube"
[ -x "$exe" ] || { echo "no $exe: build the project first (see README)" >&2; exit 1; }
mpi=(mpirun --allow-run-as-root --oversubscribe)
figures='node-steps/s|bond forces|halo exchange|owned nodes|ghosts per|halo sent|peak RSS'
for round in 1 2 3; do
  echo "== round $round"
  OMP_NUM_THREADS=1 OMP_PROC_BIND=false "$exe" 60 100 | grep -E "PMB cube|$figures"
  OMP_NUM_THREADS=2 OMP_PROC_BIND=spread OMP_PLACES=threads "$exe" 60 100 |
    grep -E "PMB cube|$figures"
  "${mpi[@]}" -np 2 -x OMP_NUM_THREADS=1 -x OMP_PROC_BIND=false "$exe" 60 100 |
    grep -E "PMB cube|$figures"
done
echo "== halo volume against nodes per rank"
for ranks in 2 4 8 16; do
  "${mpi[@]}" -np "$ranks" -x OMP_NUM_THREADS=1 -x OMP_PROC_BIND=false "$exe" 60 5 |
    grep -E "PMB cube|owned nodes|ghosts per|halo sent"
done
