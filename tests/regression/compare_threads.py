#!/usr/bin/env python3
"""Must show 6: the same deck run with 1 and 2 OpenMP threads gives the same results.

Each node sums its own bonds in a fixed order (full bond list), so fields, damage and broken-bond
counts are bitwise identical. Only global sums (energies, reactions) are reduced in a
thread-dependent order: they agree to 1e-12 relative (round-off of a sum of ~1e4 terms).

usage: compare_threads.py <pdimpact> <deck> <work directory>
"""
import csv
import os
import subprocess
import sys

import h5py
import numpy as np


def run(exe, deck, out, threads):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_PROC_BIND="spread",
               OMP_PLACES="threads")
    subprocess.run([exe, "run", deck, "--output", out], env=env, check=True,
                   stdout=subprocess.DEVNULL, timeout=600)


def history(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


def main():
    exe, deck, work = sys.argv[1:4]
    dirs = {t: os.path.join(work, f"threads_{t}") for t in (1, 2)}
    for t, d in dirs.items():
        run(exe, deck, d, t)
    snapshots = sorted(f for f in os.listdir(dirs[1]) if f.startswith("snapshot_"))
    assert snapshots == sorted(f for f in os.listdir(dirs[2]) if f.startswith("snapshot_"))
    assert len(snapshots) >= 2, snapshots
    compared = 0
    for name in snapshots:
        with h5py.File(os.path.join(dirs[1], name)) as a, h5py.File(os.path.join(dirs[2], name)) as b:
            assert sorted(a.keys()) == sorted(b.keys())
            for key in a.keys():
                x, y = a[key][...], b[key][...]
                if not np.array_equal(x, y):
                    raise SystemExit(f"FAIL {name}:/{key} differs between 1 and 2 threads "
                                     f"(max |diff| {np.max(np.abs(x - y)):.3e})")
                compared += 1
    head1, h1 = history(os.path.join(dirs[1], "history.csv"))
    head2, h2 = history(os.path.join(dirs[2], "history.csv"))
    assert head1 == head2 and h1.shape == h2.shape
    exact = [head1.index(c) for c in ("step", "broken_bonds")]
    assert np.array_equal(h1[:, exact], h2[:, exact]), "broken-bond counts differ"
    assert h1[-1, head1.index("broken_bonds")] > 0, "the deck should break bonds"
    # Each column relative to its own magnitude; force components relative to the largest force
    # (a component that is zero in exact arithmetic holds only round-off noise).
    scale = np.max(np.abs(h1), axis=0)
    reactions = [k for k, c in enumerate(head1)
                 if c.startswith("reaction_") or c.startswith("contact_force_")]
    if reactions:
        scale[reactions] = np.max(scale[reactions])
    scale = scale + 1e-300
    rel = np.max(np.abs(h1 - h2) / scale)
    assert rel < 1e-12, f"history differs by {rel:.3e} relative"
    print(f"{compared} datasets bitwise equal; histories within {rel:.1e} relative; "
          f"{int(h1[-1, exact[1]])} broken bonds in both")
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
