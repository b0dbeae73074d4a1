#!/usr/bin/env python3
"""Checkpoint and restart: an impact run (contact, short-range forces, fracture) stopped at a
checkpoint and continued with `pdimpact run --restart` ends bitwise where the uninterrupted
run ends, and their histories agree row by row after the checkpoint.

usage: check_restart.py <pdimpact> <impact deck> <work directory>
"""
import csv
import os
import subprocess
import sys

import h5py
import numpy as np


def main():
    exe, deck, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    text = open(deck).read()
    old = '<Parameter name="End Time" type="string" value="1 ms"/>'
    assert old in text, "the quick deck's end time changed"
    text = text.replace(old, '<Parameter name="Number of Steps" type="int" value="600"/>\n'
                             '    <Parameter name="Stop When Decided" type="bool" value="false"/>')
    text = text.replace('<Parameter name="History Interval" type="int" value="10"/>',
                        '<Parameter name="History Interval" type="int" value="10"/>\n'
                        '    <Parameter name="Checkpoint Interval" type="int" value="350"/>')
    variant = os.path.join(work, "restart.xml")
    with open(variant, "w") as f:
        f.write(text)
    env = dict(os.environ, OMP_NUM_THREADS="2", OMP_PROC_BIND="spread", OMP_PLACES="threads")
    straight, resumed = os.path.join(work, "straight"), os.path.join(work, "resumed")
    subprocess.run([exe, "run", variant, "--output", straight], env=env, check=True,
                   stdout=subprocess.DEVNULL, timeout=600)
    checkpoint = os.path.join(straight, "checkpoint.h5")
    with h5py.File(checkpoint) as f:
        assert int(f.attrs["step"]) == 350, f.attrs["step"]
    subprocess.run([exe, "run", variant, "--output", resumed, "--restart", checkpoint], env=env,
                   check=True, stdout=subprocess.DEVNULL, timeout=600)
    final = "snapshot_00000600.h5"
    with h5py.File(os.path.join(straight, final)) as a, h5py.File(os.path.join(resumed, final)) as b:
        for key in a.keys():
            assert np.array_equal(a[key][...], b[key][...]), f"{key} differs after restart"
    rows = {}
    for name, d in (("straight", straight), ("resumed", resumed)):
        with open(os.path.join(d, "history.csv")) as f:
            rows[name] = {r["step"]: r for r in csv.DictReader(f)}
    common = [s for s in rows["resumed"] if float(s) > 350]
    assert common, "no history after the checkpoint"
    for s in common:
        for col in ("broken_bonds", "impactor_vz_m_s", "kinetic_energy_J"):
            assert rows["straight"][s][col] == rows["resumed"][s][col], (s, col)
    print(f"restart at step 350: final fields bitwise equal, {len(common)} history rows equal")
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
