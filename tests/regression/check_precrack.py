#!/usr/bin/env python3
"""A bond filter (pre-crack) through the CLI, on an edge-cracked PMB plate pulled along x
(tests/regression/decks/precracked_plate.xml: the crack in the plane x = 0 from the edge
y = -5 mm to its tip at y = -2.1 mm, through the thickness):

1. `check` reports as many bonds not made as a brute-force count from mesh.h5's coordinates:
   node pairs closer than the horizon whose segment meets the plane x = 0 at -6 <= y <= -2.1 mm
   (the filter's rectangle; |z| <= 2 mm holds for every node).
2. The plate breaks first at the tip: every damaged node of the first snapshot with damage lies
   within one horizon of the tip's line (x = 0, y = -2.1 mm).
3. The crack then runs from the tip across the ligament: at the end the nodes with damage
   > 0.3 lie within one horizon of the plane x = 0 and reach from the tip to the far edge.

usage: check_precrack.py <pdimpact> <deck> <output directory>
"""
import glob
import os
import re
import subprocess
import sys

import h5py
import numpy as np

HORIZON = 3.015 * 0.5e-3  # the deck's [m]
TIP_Y, EDGE_Y = -2.1e-3, -6e-3


def crossing_pairs(x):
    """Pairs i < j within the horizon whose segment crosses the filter's rectangle."""
    count = 0
    for i in range(len(x)):
        d = x[i + 1:] - x[i]
        near = np.einsum("ij,ij->i", d, d) < HORIZON**2
        j = np.nonzero(near)[0] + i + 1
        xi, xj = x[i, 0], x[j, 0]
        opposite = (xi > 0) != (xj > 0)
        j, xj = j[opposite], xj[opposite]
        along = (0 - xi) / (xj - xi)
        y = x[i, 1] + along * (x[j, 1] - x[i, 1])
        count += int(np.count_nonzero((y >= EDGE_Y) & (y <= TIP_Y)))
    return count


def main():
    exe, deck, out = sys.argv[1:4]
    env = dict(os.environ, OMP_NUM_THREADS="2", OMP_PROC_BIND="spread", OMP_PLACES="threads")
    check = subprocess.run([exe, "check", deck], capture_output=True, text=True, env=env,
                           timeout=120, check=True).stdout
    reported = int(re.search(r"bond filter edge crack: (\d+) bonds not made", check).group(1))
    subprocess.run([exe, "run", deck, "--output", out], env=env, check=True, timeout=300,
                   stdout=subprocess.DEVNULL)
    with h5py.File(os.path.join(out, "mesh.h5")) as mesh:
        x = mesh["coordinates"][...]
    expected = crossing_pairs(x)
    print(f"bonds not made: {reported} reported by check, {expected} counted from the mesh")
    assert reported == expected

    first = None
    for path in sorted(glob.glob(os.path.join(out, "snapshot_*.h5"))):
        with h5py.File(path) as f:
            damage, time = f["damage"][...], f.attrs["time"]
        if first is None and np.any(damage > 0):
            first = (time, damage)
    assert first is not None, "the plate never broke"
    time, damage = first
    hit = damage > 0
    from_tip = np.hypot(x[hit, 0], x[hit, 1] - TIP_Y)
    print(f"first damage at t = {time * 1e6:.2f} us: {hit.sum()} nodes, the farthest "
          f"{from_tip.max() * 1e3:.2f} mm from the tip (horizon {HORIZON * 1e3:.2f} mm)")
    assert from_tip.max() <= HORIZON

    cracked = damage_end = None
    with h5py.File(sorted(glob.glob(os.path.join(out, "snapshot_*.h5")))[-1]) as f:
        damage_end = f["damage"][...]
    cracked = damage_end > 0.3
    reach = x[cracked, 1].max() if cracked.any() else -np.inf
    width = np.abs(x[cracked, 0]).max() if cracked.any() else np.inf
    start = x[cracked, 1].min() if cracked.any() else np.inf
    print(f"at the end: {cracked.sum()} nodes with damage > 0.3, y from {start * 1e3:.2f} to "
          f"{reach * 1e3:.2f} mm, |x| <= {width * 1e3:.2f} mm")
    assert width <= HORIZON and start <= TIP_Y + HORIZON and reach >= x[:, 1].max() - 1e-9
    print("3 passed, 0 failed")


if __name__ == "__main__":
    main()
