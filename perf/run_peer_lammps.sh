#!/usr/bin/env bash
# Issue 14's peer comparison: the PMB cube in LAMMPS' PERI package (Debian's `lammps`, whose
# build has PERI but not the OPENMP package, so LAMMPS runs R MPI ranks x 1 thread) beside
# pdimpact_bench_pmb_cube on the same cube, in one session. Exits 77 (skipped) without `lmp`.
# usage: perf/run_peer_lammps.sh [build directory] [nodes per side] [steps]  (60, 100)
set -euo pipefail
build=${1:-build}
side=${2:-60}
steps=${3:-100}
here=$(cd "$(dirname "$0")" && pwd)
command -v lmp >/dev/null || { echo "no lmp (apt-get install lammps): skipped" >&2; exit 77; }
mpi=(mpirun --allow-run-as-root --oversubscribe)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for ranks in 1 2; do
  "${mpi[@]}" -np "$ranks" -x OMP_NUM_THREADS=1 lmp -nocite -log "$work/log.$ranks" \
    -in "$here/peers/lammps_pmb_cube.in" -var side "$side" -var steps "$steps" >/dev/null
  # The timed run is the log's last "Loop time" line.
  # "bonds/atom": each atom's partner list, every bond at both its ends as in pdimpact's.
  loop=$(awk '/^Loop time/{t=$4; n=$9; a=$12} /bonds\/atom =/{b=$3} END{print t, n, a, b}' \
    "$work/log.$ranks")
  read -r seconds nsteps atoms per_atom <<<"$loop"
  awk -v s="$seconds" -v n="$nsteps" -v a="$atoms" -v r="$ranks" -v b="$per_atom" \
    'BEGIN{printf "LAMMPS peri/pmb   %d rank(s) x 1 thread: %.3e node-steps/s (%.3e bond updates/s; %d atoms, %.1f bonds/atom, %d steps, %.2f s)\n", r, a*n/s, a*n*b/s, a, b, n, s}'
done
for threads in 1 2; do
  out=$(OMP_NUM_THREADS=$threads OMP_PROC_BIND=spread OMP_PLACES=threads \
    "$build/perf/pdimpact_bench_pmb_cube" "$side" "$steps" 2>/dev/null)
  awk -v t="$threads" '/node-steps\/s/{ns=$2} /bond updates\/s/{bu=$3} END{printf "pdimpact          1 rank x %d thread(s): %s node-steps/s (%s bond updates/s)\n", t, ns, bu}' <<<"$out"
done
out=$("${mpi[@]}" -np 2 -x OMP_NUM_THREADS=1 "$build/perf/pdimpact_bench_pmb_cube" "$side" "$steps" 2>/dev/null)
awk '/node-steps\/s/{ns=$2} /bond updates\/s/{bu=$3} END{printf "pdimpact          2 ranks x 1 thread:  %s node-steps/s (%s bond updates/s)\n", ns, bu}' <<<"$out"
