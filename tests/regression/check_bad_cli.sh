#!/usr/bin/env bash
# Bad command lines and bad files met through the CLI: each exits with its status (2 for the
# command line, 1 for a deck, 3 for a run) and a message that says what is wrong.
# usage: check_bad_cli.sh <pdimpact executable> <a valid impact deck with a Ballistic Limit> <work directory>
set -u
exe=$1
deck=$2
work=$3
mkdir -p "$work"
failures=0
checked=0
expect() {  # expect <status> <text the output must contain> <command...>
  local status=$1 text=$2
  shift 2
  checked=$((checked + 1))
  local out
  out=$(timeout 60 "$@" 2>&1)
  local got=$?
  if [ "$got" -ne "$status" ] || ! grep -qF -- "$text" <<<"$out"; then
    echo "FAIL $*: exit $got (expected $status), output:"; echo "$out" | head -5
    failures=$((failures + 1))
  else
    echo "ok   $*"
  fi
}
expect 2 "pdimpact run --output: give its value after it" "$exe" run "$deck" --output
expect 2 "pdimpact run --restart: give its value after it" "$exe" run "$deck" --restart --output x
expect 2 "pdimpact v50 --groups: give a whole number" "$exe" v50 "$deck" --groups 0
expect 2 "pdimpact v50 --groups: give a whole number" "$exe" v50 "$deck" --groups two
expect 1 "/dev/zero: the deck file is not a regular file" "$exe" check /dev/zero
expect 1 "the deck file is a directory, not a deck file" "$exe" check "$work"
# A shots table with a non-number where a speed belongs (a hand-edited or damaged table).
mkdir -p "$work/series"
printf '%s\n%s\n' \
  "shot,impact_velocity_m_s,impact_velocity_ft_s,residual_velocity_m_s,outcome,absorbed_energy_J,peak_force_N,wall_time_s,seed,impact_offset_m,obliquity_deg,directory" \
  "1,abc,0,0,rebound,0,0,0,0,0,0,shot_01" >"$work/series/shots.csv"
expect 3 "shots.csv, row 2, column impact_velocity_m_s: 'abc' is not a number" \
  "$exe" v50 "$deck" --output "$work/series" --resume
echo "$((checked - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
