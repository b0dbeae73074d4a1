#!/usr/bin/env bash
# Issue 5, must show 4: a bad MPI launch ends every rank with a clear message and a non-zero
# exit status, never a hang (each launch is given 60 s):
#   - more ranks than the model can use (a 64-node cube on 4 ranks) is refused at set-up;
#   - a rank that cannot read its deck (MPMD launch: rank 1 gets a missing file) ends all ranks,
#     naming the rank and the file;
#   - an error on one rank during the run (rank 0 cannot create the output directory while the
#     others wait for its data) ends all ranks.
# usage: check_bad_launches.sh <pdimpact> <mpiexec> <decks directory> <work directory>
set -u
exe=$1
mpiexec=$2
decks=$3
work=$4
mkdir -p "$work"
launch=("$mpiexec" --oversubscribe --allow-run-as-root -x OMP_NUM_THREADS=1)
failures=0

expect() {  # name, expected exit status ('nonzero' or a number), expected message, command...
  local name=$1 status_wanted=$2 message=$3
  shift 3
  local out status
  out=$(timeout 60 "$@" 2>&1)
  status=$?
  if [ "$status" -eq 124 ]; then
    echo "FAIL $name: hung (killed after 60 s)"; failures=$((failures + 1)); return
  fi
  if { [ "$status_wanted" = nonzero ] && [ "$status" -eq 0 ]; } ||
     { [ "$status_wanted" != nonzero ] && [ "$status" -ne "$status_wanted" ]; }; then
    echo "FAIL $name: exit status $status, expected $status_wanted; output:"; echo "$out"
    failures=$((failures + 1)); return
  fi
  if ! grep -qF -- "$message" <<<"$out"; then
    echo "FAIL $name: output lacks '$message'; got:"; echo "$out"; failures=$((failures + 1))
    return
  fi
  echo "ok   $name (exit $status): $(grep -F -- "$message" <<<"$out" | head -1)"
}

expect "too many ranks" 1 \
  "tiny_cube.xml: the model's 64 nodes on 4 MPI ranks leave a rank with 3 ghost copies" \
  "${launch[@]}" -np 4 "$exe" run "$decks/tiny_cube.xml" --output "$work/too_many"
expect "a rank cannot read its deck" 1 \
  "$work/missing.xml" \
  "${launch[@]}" -np 1 "$exe" run "$decks/small_tension.xml" --output "$work/mpmd" : \
  -np 1 "$exe" run "$work/missing.xml" --output "$work/mpmd"
grep -q "on MPI rank 1 of 2" <<<"$(timeout 60 "${launch[@]}" -np 1 "$exe" check \
  "$decks/small_tension.xml" : -np 1 "$exe" check "$work/missing.xml" 2>&1)" ||
  { echo "FAIL a rank cannot read its deck: the message does not name rank 1"; failures=$((failures + 1)); }
touch "$work/not_a_directory"
expect "an error on one rank during the run" nonzero \
  "(on MPI rank 0 of 2)" \
  "${launch[@]}" -np 2 "$exe" run "$decks/small_tension.xml" --output "$work/not_a_directory/out"
echo "$((3 - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
