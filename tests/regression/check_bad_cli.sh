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
rm -rf "$work/series"  # a series.txt left by an earlier run would name another deck
mkdir -p "$work/series"
printf '%s\n%s\n' \
  "shot,impact_velocity_m_s,impact_velocity_ft_s,residual_velocity_m_s,outcome,absorbed_energy_J,peak_force_N,wall_time_s,seed,impact_offset_m,obliquity_deg,directory" \
  "1,abc,0,0,rebound,0,0,0,0,0,0,shot_01" >"$work/series/shots.csv"
expect 3 "shots.csv, row 2, column impact_velocity_m_s: 'abc' is not a number" \
  "$exe" v50 "$deck" --output "$work/series" --resume
# Resuming a series with another deck than the one it was started with (series.txt).
mkdir -p "$work/other_series"
printf 'deck: other.xml\ndeck_fingerprint: 1\n' >"$work/other_series/series.txt"
expect 1 "the deck differs from the one the series in $work/other_series was run with" \
  "$exe" v50 "$deck" --output "$work/other_series" --resume
# A run clears only files of its own names from its output directory; a restart may not write
# into the checkpoint's own directory (it would delete the checkpoint first).
out="$work/own_files"
mkdir -p "$out"
echo "my notes" >"$out/notes.txt"
echo "half a download" >"$out/download.partial"
echo "not ours" >"$out/snapshot_old_copy.h5"
echo "stale" >"$out/snapshot_00000001.h5"
checked=$((checked + 1))
if OMP_NUM_THREADS=1 timeout 120 "$exe" run "$deck" --output "$out" >/dev/null 2>&1 &&
  [ -f "$out/notes.txt" ] && [ -f "$out/download.partial" ] && [ -f "$out/snapshot_old_copy.h5" ] &&
  [ ! -f "$out/snapshot_00000001.h5" ] && [ -f "$out/summary.txt" ]; then
  echo "ok   the output clean-up keeps a user's files and removes its own stale ones"
else
  echo "FAIL the output clean-up: $(ls "$out" | tr '\n' ' ')"; failures=$((failures + 1))
fi
touch "$out/checkpoint.h5"
expect 2 "is the directory of the checkpoint" "$exe" run "$deck" --restart "$out/checkpoint.h5" --output "$out/"
# Overrides from the command line: applied, and checked like the deck's own values.
expect 0 'value="0 0 -10 m/s"' "$exe" check "$deck" --xml --set "Impactor/Velocity=0 0 -10 m/s"
expect 1 "Impactor/Velocty: unknown parameter; did you mean 'Velocity'?" \
  "$exe" check "$deck" --set "Impactor/Velocty=0 0 -10 m/s"
expect 1 "Output/Snapshots (from --set): int value 'ten' is not a whole number" \
  "$exe" check "$deck" --set "Output/Snapshots=ten"
expect 1 "Output/Snapshot Interval: give Snapshots or Snapshot Interval, not both" \
  "$exe" check "$deck" --set "Output/Snapshot Interval=10 us"
expect 2 "OMP_NUM_THREADS='two' is not a thread count" env OMP_NUM_THREADS=two "$exe" check "$deck"
expect 1 "Output/Fields: 'damage' is listed twice" \
  "$exe" check "$deck" --set "Output/Fields=displacement damage damage"
# Encodings: a UTF-8 byte-order mark is read past; UTF-16 gets a message that says so.
{ printf '\xef\xbb\xbf'; cat "$deck"; } >"$work/bom.xml"
expect 0 "is valid" "$exe" check "$work/bom.xml"
iconv -f UTF-8 -t UTF-16 "$deck" >"$work/utf16.xml"
expect 1 "the deck file is UTF-16 text; save it as UTF-8" "$exe" check "$work/utf16.xml"
cracked=$(dirname "$deck")/precracked_plate.xml
expect 1 "Bond Filters/edge crack/Edge B: must be perpendicular to Edge A" \
  "$exe" check "$cracked" --set "Bond Filters/edge crack/Edge B=0 1 4 mm"
expect 1 "Bond Filters/edge crack/Corner: the filter cuts no bond" \
  "$exe" check "$cracked" --set "Bond Filters/edge crack/Corner=0 -6 10 mm"
expect 1 "Impactor/Velocity: unknown unit 'furlongs'" "$exe" check "$deck" --set "Impactor/Velocity=0 0 -1 furlongs"
expect 2 "--set: give Path/Name=value" "$exe" check "$deck" --set "Impactor/Velocity"
OMP_NUM_THREADS=2 timeout 120 "$exe" run "$deck" --output "$work/slow" \
  --set "Impactor/Velocity=0 0 -10 m/s" --set "Output/Snapshots=1" >/dev/null 2>&1
checked=$((checked + 1))
if grep -q "^outcome: rebound" "$work/slow/summary.txt" 2>/dev/null; then
  echo "ok   run --set: the tiny deck's ball at 10 m/s instead of 40 rebounds"
else
  echo "FAIL run --set: $(grep outcome "$work/slow/summary.txt" 2>&1)"; failures=$((failures + 1))
fi
# A forced step 5x the stable one (Force Time Step): the run ends as unstable (exit 3) once its
# energy grows, leaving its history partial and no summary, instead of reporting a shot.
expect 3 "the total energy grew from" "$exe" run "$deck" --output "$work/unstable" \
  --set "Solver/Time Step=1 us" --set "Solver/Force Time Step=true" --set "Output/Snapshots=0"
checked=$((checked + 1))
if [ -f "$work/unstable/history.csv.partial" ] && [ ! -f "$work/unstable/summary.txt" ]; then
  echo "ok   the unstable run leaves history.csv.partial and no summary"
else
  echo "FAIL the unstable run's files: $(ls "$work/unstable" | tr '\n' ' ')"; failures=$((failures + 1))
fi
# Accepted but maybe not meant: warned about in check (exit 0).
sed 's|name="Length" type="string" value="20 mm"|name="Length" type="string" value="20.1 mm"|' \
  "$deck" >"$work/adjusted_spacing.xml"
expect 0 "warning: Regions/plate: its extent along x is 20 spacings of 0.001005 m, not of the Grid Spacing 0.001 m (+0.5 %)" \
  "$exe" check "$work/adjusted_spacing.xml"
sed 's|<Parameter name="Grid Spacing" type="string" value="1 mm"/>|&<Parameter name="Horizon" type="string" value="25 dx"/>|' \
  "$deck" >"$work/horizon_beyond_body.xml"
expect 0 "warning: Discretization/Horizon: the horizon 0.025 m is larger than the whole body" \
  "$exe" check "$work/horizon_beyond_body.xml"
echo "$((checked - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
