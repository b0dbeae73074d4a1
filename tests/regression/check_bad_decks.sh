#!/usr/bin/env bash
# Must show 7 at the CLI: each bad deck makes `pdimpact check` exit 1 (no crash, no hang) with a
# message naming the file, the parameter's path and what was expected.
# usage: check_bad_decks.sh <pdimpact executable> <bad_decks directory>
set -u
exe=$1
dir=$2
failures=0
checked=0
while IFS='|' read -r deck expected; do
  case "$deck" in ''|'#'*) continue ;; esac
  checked=$((checked + 1))
  stderr=$(cd "$dir" && timeout 60 "$exe" check "$deck" 2>&1 >/dev/null)
  status=$?
  if [ "$status" -ne 1 ]; then
    echo "FAIL $deck: exit status $status, expected 1"; failures=$((failures + 1)); continue
  fi
  if ! grep -qF -- "$deck: $expected" <<<"$stderr"; then
    echo "FAIL $deck: message lacks '$deck: $expected'; got:"; echo "$stderr"
    failures=$((failures + 1)); continue
  fi
  echo "ok   $deck"
done <"$dir/expected.txt"
[ "$checked" -ge 8 ] || { echo "FAIL: only $checked bad decks checked"; exit 1; }
echo "$((checked - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
