#!/usr/bin/env bash
# A write error part-way through a run (the output on a full file system): on 1 rank and on 2
# MPI ranks the run ends within 60 s with exit status 3 and a message naming the file, never a
# hang (2 ranks used to deadlock: one in a collective HDF5 close while unwinding, the other in
# the dataset write). Before it starts, the run (and `check`) warns that its snapshots may not
# fit in the free space. Needs a 2 MiB tmpfs: where mounting is not allowed the test is skipped
# (exit 77).
# usage: check_full_disk.sh <pdimpact> <mpiexec> <deck> <work directory>
set -u
exe=$1
mpiexec=$2
deck=$3
work=$4
mkdir -p "$work/full"
mountpoint -q "$work/full" && umount "$work/full"
if ! mount -t tmpfs -o size=2m tmpfs "$work/full" 2>/dev/null; then
  echo "SKIP: cannot mount a small tmpfs here (needs root in a privileged container)"
  exit 77
fi
trap 'umount "$work/full"' EXIT
failures=0
for launch in "" "$mpiexec -n 2 --oversubscribe --allow-run-as-root"; do
  rm -rf "$work/full/"*
  start=$(date +%s)
  out=$(OMP_NUM_THREADS=1 OMP_PROC_BIND=false timeout 60 $launch "$exe" run "$deck" --output "$work/full/x" 2>&1)
  status=$?
  took=$(($(date +%s) - start))
  ranks=${launch:+2 ranks}
  if [ "$status" -eq 3 ] && grep -qF "(is the disk full?)" <<<"$out" &&
    grep -qF "warning: the snapshots may need up to" <<<"$out"; then
    echo "ok   ${ranks:-1 rank}: exit 3 in ${took} s: $(grep -m1 "run failed" <<<"$out")"
  else
    echo "FAIL ${ranks:-1 rank}: exit $status after ${took} s"; echo "$out" | grep -v "^step" | tail -5
    failures=$((failures + 1))
  fi
done
echo "$((2 - failures)) passed, $failures failed"
[ "$failures" -eq 0 ]
