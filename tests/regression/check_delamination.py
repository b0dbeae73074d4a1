#!/usr/bin/env python3
"""Issue 3, mode I and mode II interply fracture: a bonded ply pair (xml/delamination/) is opened
or slid through the CLI until every interply bond has failed. The dissipated energy is the work
of the supports on the moving layer, W = integral of R . v dt (R the reaction of the pulled set,
v its prescribed velocity; trapezoidal rule over the history rows), less the strain and kinetic
energy the run still holds at the end beyond its start. Per interface area (nodes per layer x
dx^2, each node standing for one dx^2 cell of the interface) it must equal G_Ic = 1.14 or
G_IIc = 3.52 in-lbf/in^2 (Table 1) within 10 % (the issue's tolerance). The summary's
delaminated area and the last snapshot's per-family damage fields must agree with it, and so
must history.csv's breakage_dissipation_J (the kernel's own count) within 1 %.

usage: check_delamination.py <pdimpact> <deck> <output directory> <G in in-lbf/in^2>
"""
import csv
import os
import re
import subprocess
import sys

import h5py
import numpy as np

INCH_LBF_PER_IN2 = 4.4482216152605 / 0.0254  # J/m^2


def prescribed_velocity(deck):
    """The pulled set's velocity [m/s] from the deck (the one Prescribed Velocity in it)."""
    text = open(deck).read()
    value = re.search(r'name="Velocity" type="string" value="([^"]+) m/s"', text).group(1)
    return np.array([float(v) for v in value.split()])


def main():
    exe, deck, out = sys.argv[1:4]
    expected = float(sys.argv[4]) * INCH_LBF_PER_IN2
    env = dict(os.environ, OMP_NUM_THREADS="2", OMP_PROC_BIND="spread", OMP_PLACES="threads")
    subprocess.run([exe, "run", deck, "--output", out], env=env, check=True,
                   stdout=subprocess.DEVNULL, timeout=300)
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    column = lambda name: np.array([float(r[name]) for r in rows])
    t = column("time_s")
    reaction = np.stack([column(f"reaction_pull_{a}_N") for a in "xyz"], axis=1)
    power = reaction @ prescribed_velocity(deck)
    work = float(np.sum(0.5 * (power[1:] + power[:-1]) * np.diff(t)))
    held = column("strain_energy_J") + column("kinetic_energy_J")
    dissipated = work - (held[-1] - held[0])

    x = h5py.File(os.path.join(out, "mesh.h5"))["coordinates"][...]
    top = x[:, 2] > 0
    dx = np.min(np.diff(np.unique(np.round(x[top, 0], 12))))
    area = top.sum() * dx * dx
    broken, bonds = column("broken_bonds")[-1], top.sum()
    print(f"work {work:.6e} J, still held {held[-1] - held[0]:.3e} J, interply bonds broken "
          f"{broken:.0f} of {bonds}")
    ratio = dissipated / area / expected
    print(f"dissipated per area {dissipated / area:.2f} J/m^2, expected {expected:.2f} J/m^2, "
          f"ratio {ratio:.4f}")
    assert broken == bonds, "not every interply bond failed: extend the run"
    # The summary and the last snapshot report the same delamination.
    summary = dict(line.split(": ", 1) for line in open(os.path.join(out, "summary.txt")).read().splitlines())
    assert abs(float(summary["delaminated_area_m2"]) / area - 1) < 1e-9, "summary area differs"
    last = sorted(f for f in os.listdir(out) if f.startswith("snapshot_"))[-1]
    with h5py.File(os.path.join(out, last)) as f:
        assert np.all(f["delamination"][...] == 1), "delamination field is not 1 everywhere"
        assert np.all(f["fiber_damage"][...] == 0) and np.all(f["matrix_damage"][...] == 0)
    assert abs(ratio - 1) < 0.10, "dissipated energy off by more than 10 %"
    # The kernel's own count of what the cohesive law dissipated (history.csv), against the
    # supports' work less what the run holds: 1 % (the work's trapezoidal rule over the rows).
    counted = column("breakage_dissipation_J")[-1]
    print(f"breakage_dissipation_J {counted:.6e} J, work-based {dissipated:.6e} J, ratio "
          f"{counted / dissipated:.5f}")
    assert abs(counted / dissipated - 1) < 0.01, "breakage dissipation off the work by over 1 %"
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
