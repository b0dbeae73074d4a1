#!/usr/bin/env python3
"""The same deck gives the same results on 1 and 2 OpenMP threads, and on 1 and 2 MPI ranks.

Each node sums its own bonds in a fixed order (full bond list; under MPI the owned nodes keep
their bonds in global order, pairs are oriented by global id, contact partners are summed in
global id order and the impactor's force in global node order), so fields, damage, broken-bond
counts, the impactor's motion and the outcome are bitwise identical. Only global sums (energies,
reactions) are reduced in a thread- or rank-dependent order: they agree to 1e-12 relative
(round-off of a sum of ~1e4 terms). Output is written in global node order on any number of
ranks, so the files are compared node by node: mesh.h5 and every snapshot dataset bitwise.

usage: compare_runs.py <pdimpact> <deck> <work directory> [--mpiexec "<launcher, e.g. mpirun -np 2>"]
                       [--velocity "<impactor velocity>"] [--rate-time "<Rate Time>"]
                       [--end-time "<End Time>"] [--set "<Path=value>"]
  without --mpiexec: 1 thread against 2 threads;
  with it: 1 rank against the launcher's ranks (launcher + pdimpact), 1 thread each;
  --velocity: run a copy of the deck with this Impactor/Velocity;
  --rate-time: ... with this Rate Time in its material (the rate term's split step);
  --end-time: run both with this Solver/End Time (--set);
  --set: run both with this deck value changed (pdimpact's --set; may be repeated).
"""
import csv
import os
import re
import shlex
import subprocess
import sys

import h5py
import numpy as np


def run(command, deck, out, threads, extra):
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_PROC_BIND="false")
    result = subprocess.run(command + ["run", deck, "--output", out] + extra, env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True,
                            timeout=600)
    if result.returncode != 0:
        raise SystemExit(f"FAIL {' '.join(command)} exited {result.returncode}:\n{result.stderr}")


def history(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


def summary(path):
    with open(path) as f:
        return dict(line.split(": ", 1) for line in f.read().splitlines())


def deck_copy(deck, work, velocity=None, rate_time=None):
    """A copy of the deck in `work` (included files keep pointing at the deck's own) with the
    impactor's velocity replaced and/or a Rate Time added to the material that includes a File."""
    deck_dir = os.path.dirname(os.path.abspath(deck))
    text = re.sub(r'(name="File" type="string" value=")([^"/][^"]*)"',
                  lambda m: m.group(1) + os.path.join(deck_dir, m.group(2)) + '"', open(deck).read())
    if velocity is not None:
        text, replaced = re.subn(r'(name="Velocity" type="string" value=")[^"]*"',
                                 lambda m: m.group(1) + velocity + '"', text, count=1)
        assert replaced == 1, "the deck has no impactor velocity"
    if rate_time is not None:
        text, replaced = re.subn(
            r'(<Parameter name="File" type="string" value="[^"]*"/>)',
            lambda m: m.group(1) + f'<Parameter name="Rate Time" type="string" value="{rate_time}"/>',
            text, count=1)
        assert replaced == 1, "the deck has no material File to add a Rate Time to"
    path = os.path.join(work, "deck.xml")
    with open(path, "w") as f:
        f.write(text)
    return path


def main():
    exe, deck, work = sys.argv[1:4]
    options = dict(zip(sys.argv[4::2], sys.argv[5::2]))
    os.makedirs(work, exist_ok=True)
    if "--velocity" in options or "--rate-time" in options:
        deck = deck_copy(deck, work, options.get("--velocity"), options.get("--rate-time"))
    if "--mpiexec" in options:
        launcher = shlex.split(options["--mpiexec"])
        ranks = next((launcher[k + 1] for k, a in enumerate(launcher[:-1]) if a in ("-np", "-n")),
                     "several")
        runs = {"1 rank": ([exe], 1), f"{ranks} ranks": (launcher + [exe], 1)}
    else:
        runs = {"1 thread": ([exe], 1), "2 threads": ([exe], 2)}
    (a_name, b_name) = runs
    dirs = {name: os.path.join(work, name.replace(" ", "_")) for name in runs}
    extra = ["--set", "Solver/End Time=" + options["--end-time"]] if "--end-time" in options else []
    for flag, value in zip(sys.argv[4::2], sys.argv[5::2]):
        if flag == "--set":
            extra += ["--set", value]
    for name, (command, threads) in runs.items():
        run(command, deck, dirs[name], threads, extra)
    a, b = dirs[a_name], dirs[b_name]
    files = sorted(os.listdir(a))
    assert files == sorted(os.listdir(b)), f"{a_name} and {b_name} wrote different files"
    datasets = sorted(f for f in files if f.endswith(".h5"))
    assert len(datasets) >= 3, datasets  # mesh.h5 and at least two snapshots
    compared = 0
    for name in datasets:
        with h5py.File(os.path.join(a, name)) as fa, h5py.File(os.path.join(b, name)) as fb:
            assert sorted(fa.keys()) == sorted(fb.keys())
            # every attribute but a checkpoint's record of the wall time
            attrs = [{k: v for k, v in f.attrs.items() if k != "wall_time"} for f in (fa, fb)]
            assert attrs[0] == attrs[1], f"{name}: attributes differ"
            for key in fa.keys():
                x, y = fa[key][...], fb[key][...]
                if x.shape != y.shape or not np.array_equal(x, y):
                    diff = np.max(np.abs(x - y)) if x.shape == y.shape else "shape"
                    raise SystemExit(f"FAIL {name}:/{key} differs between {a_name} and {b_name} "
                                     f"(max |diff| {diff})")
                compared += 1
    with open(os.path.join(a, "fields.xdmf")) as fa, open(os.path.join(b, "fields.xdmf")) as fb:
        assert fa.read() == fb.read(), "fields.xdmf differs"
    head1, h1 = history(os.path.join(a, "history.csv"))
    head2, h2 = history(os.path.join(b, "history.csv"))
    assert head1 == head2 and h1.shape == h2.shape
    exact = [head1.index(c) for c in ("step", "broken_bonds")]
    exact += [k for k, c in enumerate(head1) if c.startswith("impactor_") and c.endswith("_m_s")]
    assert np.array_equal(h1[:, exact], h2[:, exact]), \
        "broken-bond counts or impactor velocities differ"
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
    s1, s2 = summary(os.path.join(a, "summary.txt")), summary(os.path.join(b, "summary.txt"))
    for key in s1:
        if key.startswith(("broken", "outcome", "impact_velocity", "residual_velocity",
                           "impactor_velocity", "impactor_position", "steps", "max_damage",
                           "delaminated", "projected", "damage_extent", "delamination_extent",
                           "fiber_damage_extent", "matrix_damage_extent", "disbond")):
            assert s1[key] == s2[key], f"summary {key}: {s1[key]} ({a_name}) vs {s2[key]}"
    outcome = f"; {s1['outcome']}, residual {s1['residual_velocity_m_s']} m/s" \
        if "outcome" in s1 else ""
    print(f"{compared} datasets bitwise equal; histories within {rel:.1e} relative; "
          f"{int(h1[-1, exact[1]])} broken bonds in both{outcome} ({a_name} vs {b_name})")
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
