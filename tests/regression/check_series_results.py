#!/usr/bin/python3
"""scripts/series_results.py on a committed series (docs/results/stringer_h3_shots): `seed`
gives each finished shot the directory shots.csv names (shot_NN) with its shot.csv and
summary.txt, byte for byte, and the series' tables; a second `seed` into the same directory is
refused (exit 1) and leaves it alone; `collect` back into an empty directory gives the committed
files again under their results names (shot_NN_<speed>ft_s), and a shots.csv with every shot
when the run's own holds the nominal shots only (as while a series runs), and v50.txt only
where it counts every finished shot (a stale one, from before the last shots, is left out and
named); a directory without shots.csv is refused by both.

usage: check_series_results.py <repository root> <work directory>
"""
import csv
import filecmp
import os
import shutil
import subprocess
import sys

root, work = sys.argv[1], sys.argv[2]
tool = os.path.join(root, "scripts", "series_results.py")
results = os.path.join(root, "docs", "results", "stringer_h3_shots")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
run, back = os.path.join(work, "run"), os.path.join(work, "back")
failures = []


def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)


def tool_run(*args):
    return subprocess.run([sys.executable, tool, *args], capture_output=True, text=True)


with open(os.path.join(results, "shots.csv"), newline="") as f:
    shots = list(csv.DictReader(f))
check(len(shots) >= 3, f"the committed series has {len(shots)} finished shots")

seeded = tool_run("seed", results, run)
check(seeded.returncode == 0, f"seed: exit {seeded.returncode} {seeded.stderr.strip()}")
for shot in shots:
    speed = float(shot["impact_velocity_ft_s"])
    committed = os.path.join(results, f"shot_{int(shot['shot']):02d}_{speed:.1f}ft_s")
    for name in ("shot.csv", "summary.txt"):
        source, seeded_file = os.path.join(committed, name), os.path.join(run, shot["directory"], name)
        if os.path.isfile(source):
            check(os.path.isfile(seeded_file) and filecmp.cmp(source, seeded_file, shallow=False),
                  f"seed: {shot['directory']}/{name} is {os.path.relpath(source, root)}")
for name in ("shots.csv", "series.txt"):
    check(filecmp.cmp(os.path.join(results, name), os.path.join(run, name), shallow=False),
          f"seed: {name} as committed")

marker = os.path.join(run, "shots.csv")
before = os.path.getmtime(marker)
again = tool_run("seed", results, run)
check(again.returncode == 1 and "already holds a series" in again.stderr
      and os.path.getmtime(marker) == before,
      f"a second seed into {run} is refused (exit {again.returncode}): {again.stderr.strip()}")

# A running series' shots.csv holds its nominal shots only; the ensemble's finished shots are
# in their own shot.csv: collect takes both.
with open(marker) as f:
    lines = f.read().splitlines()
nominal = [s for s in shots if s["seed"] == "0"]
with open(marker, "w") as f:
    f.write("\n".join(lines[:1 + len(nominal)]) + "\n")
collected = tool_run("collect", run, back)
check(collected.returncode == 0, f"collect: exit {collected.returncode} {collected.stderr.strip()}")
for shot in shots:
    speed = float(shot["impact_velocity_ft_s"])
    name = f"shot_{int(shot['shot']):02d}_{speed:.1f}ft_s"
    for f in ("shot.csv", "summary.txt"):
        source = os.path.join(results, name, f)
        if os.path.isfile(source):
            check(filecmp.cmp(source, os.path.join(back, name, f), shallow=False),
                  f"collect: {name}/{f} round trips")

with open(os.path.join(back, "shots.csv"), newline="") as f:
    back_rows = list(csv.DictReader(f))
check([(r["shot"], r["outcome"], r["seed"]) for r in back_rows] ==
      [(r["shot"], r["outcome"], r["seed"]) for r in shots],
      f"collect: shots.csv has all {len(shots)} shots, {len(nominal)} of them from the series' "
      "table and the rest from their own shot.csv")

check(filecmp.cmp(os.path.join(results, "v50.txt"), os.path.join(back, "v50.txt"), shallow=False),
      "collect: v50.txt, which counts every finished shot, round trips")
with open(os.path.join(run, "v50.txt")) as f:
    stale = f.read().replace(f"shots: {len(shots)}\n", f"shots: {len(shots) - 1}\n")
with open(os.path.join(run, "v50.txt"), "w") as f:
    f.write(stale)
again_back = os.path.join(work, "back_stale")
collected = tool_run("collect", run, again_back)
check(collected.returncode == 0 and not os.path.exists(os.path.join(again_back, "v50.txt"))
      and f"counts {len(shots) - 1} of the {len(shots)} finished shots" in collected.stdout,
      f"collect: a v50.txt counting {len(shots) - 1} of {len(shots)} shots is left out and named: "
      f"{collected.stdout.strip()}")

empty = os.path.join(work, "empty")
os.makedirs(empty)
for command in (("seed", empty, os.path.join(work, "x")), ("collect", empty, os.path.join(work, "y"))):
    r = tool_run(*command)
    check(r.returncode == 1 and "holds no series" in r.stderr,
          f"{command[0]} from a directory without shots.csv: exit {r.returncode}: {r.stderr.strip()}")

print(f"{len(failures)} failed" if failures else "all passed")
sys.exit(1 if failures else 0)
