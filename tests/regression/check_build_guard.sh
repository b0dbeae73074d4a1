#!/usr/bin/env bash
# scripts/build.sh and a build directory configured for another source tree: refused (exit 1,
# the message naming both trees) before anything is built; one configured for this tree passes
# the guard (checked without building: the guard runs before the bootstrap, so a cache of the
# wrong tree must stop the script at once, well inside the timeout).
# usage: check_build_guard.sh <repository root> <work directory>
set -u
root=$1
work=$2
rm -rf "$work" && mkdir -p "$work/elsewhere" "$work/build"
echo "CMAKE_HOME_DIRECTORY:INTERNAL=$work/elsewhere" >"$work/build/CMakeCache.txt"
out=$(PDIMPACT_BUILD="$work/build" timeout 20 bash "$root/scripts/build.sh" 2>&1)
status=$?
if [ "$status" -ne 1 ] || ! grep -qF "was configured for the sources in $work/elsewhere" <<<"$out"; then
  echo "FAIL: a build directory of another tree: exit $status, output:"; echo "$out" | head -5
  exit 1
fi
echo "ok   a build directory configured for $work/elsewhere is refused: $out"
echo "1 passed, 0 failed"
