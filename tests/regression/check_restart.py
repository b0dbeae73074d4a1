#!/usr/bin/env python3
"""Checkpoint and restart: an impact run (contact, short-range forces, fracture) stopped at a
checkpoint and continued with `pdimpact run --restart` ends bitwise where the uninterrupted
run ends, and their histories agree row by row from the checkpoint on (the restart step's row
too: its short-range energy and total).

With --mpiexec, the run that writes the checkpoint uses 2 MPI ranks and the restart 1 rank:
results do not depend on the ranks (compare_runs.py), so the restarted run still ends bitwise
where the uninterrupted one ends; its kinetic energy, a sum reduced in another order, agrees to
1e-12 relative.

A checkpoint is refused under a deck whose physics differs while its node and bond counts and
time step match (the impactor 1 % faster; the checkpoint's deck fingerprint).

With --velocity and --rate-time the deck's copy gets that impactor velocity and a Rate Time in
its material (compare_runs.py's deck_copy): a laminate impact then also carries the rate term's
dissipation and the interply pairs' cohesive damage across the restart; with --inertia its
Solver/Interply Inertia (the added mass's links are remade from the restored damage); with
--substeps its Solver/Contact Substeps (the checkpoint then carries the contact's forces).

usage: check_restart.py <pdimpact> <impact deck> <work directory> [--mpiexec "<2-rank launcher>"]
                        [--velocity "<impactor velocity>"] [--rate-time "<Rate Time>"]
                        [--inertia "<Interply Inertia>"] [--substeps "<Contact Substeps>"]
"""
import csv
import os
import re
import shlex
import shutil
import subprocess
import sys

import h5py
import numpy as np

from compare_runs import deck_copy


def main():
    exe, deck, work = sys.argv[1:4]
    options = dict(zip(sys.argv[4::2], sys.argv[5::2]))
    launcher = shlex.split(options["--mpiexec"]) if "--mpiexec" in options else []
    os.makedirs(work, exist_ok=True)
    # A copy in the work directory (its included files keep pointing at the deck's own).
    text = open(deck_copy(deck, work, options.get("--velocity"), options.get("--rate-time"))).read()
    solver = ('\n    <Parameter name="Interply Inertia" type="double" value="%s"/>'
              % options["--inertia"] if "--inertia" in options else "")
    solver += ('\n    <Parameter name="Contact Substeps" type="int" value="%s"/>'
               % options["--substeps"] if "--substeps" in options else "")
    text, n = re.subn(r'<Parameter name="End Time" type="string" value="[^"]*"/>',
                      '<Parameter name="Number of Steps" type="int" value="600"/>\n'
                      '    <Parameter name="Stop When Decided" type="bool" value="false"/>' +
                      solver, text)
    assert n == 1, "the deck should give one End Time"
    text, n = re.subn(r'<Parameter name="History Interval" type="int" value="[^"]*"/>',
                      '<Parameter name="History Interval" type="int" value="10"/>\n'
                      '    <Parameter name="Checkpoint Interval" type="int" value="350"/>', text)
    assert n == 1, "the deck should give one History Interval"
    variant = os.path.join(work, "restart.xml")
    with open(variant, "w") as f:
        f.write(text)
    threads = "1" if launcher else "2"
    env = dict(os.environ, OMP_NUM_THREADS=threads, OMP_PROC_BIND="false")
    straight, resumed = os.path.join(work, "straight"), os.path.join(work, "resumed")
    subprocess.run(launcher + [exe, "run", variant, "--output", straight], env=env, check=True,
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
    # The restart's first row (step 350, before any force evaluation) is the straight run's:
    # the short-range energy comes from the checkpoint, so the total energy does not jump.
    for col in ("total_energy_J", "short_range_energy_J"):
        if col in rows["straight"]["350"]:
            a, b = (float(rows[name]["350"][col]) for name in ("straight", "resumed"))
            assert abs(a - b) <= 1e-12 * abs(a), ("350", col, a, b)
    for s in common:
        for col in ("broken_bonds", "impactor_vz_m_s") + (() if launcher else ("kinetic_energy_J",)):
            assert rows["straight"][s][col] == rows["resumed"][s][col], (s, col)
        sums = ["kinetic_energy_J"] + (["viscous_dissipation_J"] if "viscous_dissipation_J" in
                                       rows["straight"][s] else [])
        for col in sums:  # sums over ranks: to 1e-12 when the ranks differ
            a, b = (float(rows[name][s][col]) for name in ("straight", "resumed"))
            assert abs(a - b) <= 1e-12 * abs(a), (s, col, a, b)
    # The continued run records the whole run: the checkpointed run's rows before the restart
    # step (then its own from there, as compared above) and its snapshots before it, linked and
    # indexed in fields.xdmf (a ParaView user opens one index for the whole run).
    assert list(rows["resumed"]) == list(rows["straight"]), "the continued history's steps"
    for s in rows["straight"]:
        if float(s) < 350:
            assert rows["resumed"][s] == rows["straight"][s], ("carried row", s)
    def indexed(d):
        return re.findall(r'snapshot_[0-9]+\.h5(?=:/displacement)', open(os.path.join(d, "fields.xdmf")).read())
    # (the continued run also writes a snapshot at its first step, the restart step)
    expected = sorted(set(indexed(straight)) | {"snapshot_00000350.h5"})
    assert indexed(resumed) == expected, (indexed(resumed), expected)
    for name in indexed(straight):
        assert os.path.isfile(os.path.join(resumed, name)), name
    # The continued run's wall time is the whole run's: the checkpoint's record of the time to
    # its step plus the continued part's (summary.txt prints 10 significant digits).
    with h5py.File(checkpoint) as f:
        before = float(f.attrs["wall_time"])
    summary = dict(line.split(": ", 1) for line in open(os.path.join(resumed, "summary.txt")).read().splitlines())
    assert int(summary["restarted_at_step"]) == 350, summary.get("restarted_at_step")
    whole, since = float(summary["wall_time_s"]), float(summary["wall_time_since_restart_s"])
    assert before > 0 and since > 0, (before, since)
    assert abs(whole - (before + since)) <= 1e-8 * whole, (whole, before, since)
    # A checkpoint of an older pdimpact has no record of the time before it: the continued run
    # says so and counts its wall time from the restart.
    old = os.path.join(work, "old_checkpoint.h5")
    shutil.copyfile(checkpoint, old)
    with h5py.File(old, "a") as f:
        del f.attrs["wall_time"]
    older = subprocess.run([exe, "run", variant, "--output", os.path.join(work, "from_old"),
                            "--restart", old], env=env, capture_output=True, text=True,
                           check=True, timeout=600)
    assert "does not record the wall time before it" in older.stdout, older.stdout[-2000:]
    summary = dict(line.split(": ", 1) for line in
                   open(os.path.join(work, "from_old", "summary.txt")).read().splitlines())
    assert summary["wall_time_s"] == summary["wall_time_since_restart_s"], summary["wall_time_s"]
    # The same checkpoint under a deck whose physics differs but whose node and bond counts and
    # time step are the same (the impactor 1 % faster): refused, naming the checkpoint.
    speed = re.search(r'name="Velocity" type="string" value="0 0 -([0-9.]+) ([a-z/]+)"', text)
    other = os.path.join(work, "other_physics.xml")
    with open(other, "w") as f:
        f.write(text.replace(speed.group(0), speed.group(0).replace(
            speed.group(1), f"{float(speed.group(1)) * 1.01:g}")))
    refused = subprocess.run([exe, "run", other, "--output", os.path.join(work, "other"),
                              "--restart", checkpoint], env=env, capture_output=True, text=True,
                             timeout=600)
    assert refused.returncode == 3 and "was written by a deck with other physics" in refused.stderr, \
        (refused.returncode, refused.stderr[-2000:])
    ranks = " (checkpoint from 2 ranks, restart on 1)" if launcher else ""
    print(f"restart at step 350{ranks}: final fields bitwise equal, {len(common)} history rows equal;"
          f" the earlier rows and {len(indexed(straight))} snapshots carried over; another deck's"
          f" physics refused; wall time {before:.2f} s to the checkpoint + {since:.2f} s after it;"
          " an older checkpoint's restart counts from the restart")
    print("5 passed, 0 failed")


if __name__ == "__main__":
    main()
