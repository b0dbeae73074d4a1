#!/usr/bin/env bash
# Set-up against the rank count (issue 17): the same PMB cube set up on 1, 2, 4 and 8 ranks
# (1 thread each, 1 step), printing per rank the set-up wall time (the slowest rank's), its CPU
# time (the largest rank's: the work one rank does, which includes what MPI spends polling in
# collective calls) and the peak RSS (the largest rank's). On a 2-core machine the ranks beyond
# 2 are oversubscribed: the memory and CPU figures mean what they say, the wall times mostly
# how many cores there are.
# With a deck instead of a side, the deck's set-up (`pdimpact check`) under /usr/bin/time: the
# largest rank's peak RSS and CPU time.
# usage: perf/run_setup_scaling.sh [build directory] [nodes per side | deck.xml]
#        (defaults: build, 60)
set -euo pipefail
build=${1:-build}
side=${2:-60}
if [[ "$side" == *.xml ]]; then
  [ -x /usr/bin/time ] || { echo "needs /usr/bin/time (apt-get install time)" >&2; exit 1; }
  printf '%-6s %-16s %-24s %s\n' ranks "set-up CPU [s]" "peak RSS per rank [MiB]" "of 1 rank's"
  one=""
  for ranks in 1 2 4 8; do
    # One "RSS <KiB> CPU <s>" line per rank on stderr; the largest of each.
    figures=$(mpirun --allow-run-as-root --oversubscribe -np "$ranks" -x OMP_NUM_THREADS=1 \
      -x OMP_PROC_BIND=false /usr/bin/time -f "RSS %M CPU %U" "$build/src/pdimpact" check "$side" \
      2>&1 >/dev/null | awk '/^RSS /{if ($2 > m) m = $2; if ($4 > c) c = $4} END{print m / 1024, c}')
    read -r rss cpu <<<"$figures"
    [ -n "$one" ] || one=$rss
    printf '%-6s %-16s %-24s %s\n' "$ranks" "$cpu" "$rss" \
      "$(awk -v a="$rss" -v b="$one" 'BEGIN{printf "%.2f", a / b}')"
  done
  exit 0
fi
exe="$build/perf/pdimpact_bench_pmb_cube"
[ -x "$exe" ] || { echo "no $exe: build the project first (see README)" >&2; exit 1; }
mpi=(mpirun --allow-run-as-root --oversubscribe)
printf '%-6s %-12s %-16s %-24s %s\n' ranks "set-up [s]" "set-up CPU [s]" "peak RSS per rank [MiB]" \
  "of 1 rank's"
one=""
log=$(mktemp)
trap 'rm -f "$log"' EXIT
for ranks in 1 2 4 8; do
  # Kokkos warns of the oversubscription on every rank: stderr is shown only if the run fails.
  if ! out=$("${mpi[@]}" -np "$ranks" -x OMP_NUM_THREADS=1 -x OMP_PROC_BIND=false "$exe" "$side" 1 \
    2>"$log"); then
    cat "$log" >&2
    exit 1
  fi
  setup=$(awk '/^  setup  /{print $2}' <<<"$out")
  cpu=$(awk '/^  setup CPU /{print $3}' <<<"$out")
  if [ "$ranks" = 1 ]; then
    rss=$(awk '/peak RSS  /{print $3}' <<<"$out")
    one=$rss
  else
    rss=$(awk '/peak RSS per rank/{print $5}' <<<"$out")
  fi
  printf '%-6s %-12s %-16s %-24s %s\n' "$ranks" "$setup" "$cpu" "$rss" "$(awk -v a="$rss" -v b="$one" 'BEGIN{printf "%.2f", a / b}')"
done
