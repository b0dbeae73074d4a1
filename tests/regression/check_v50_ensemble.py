#!/usr/bin/env python3
"""Issue 13 tests of `pdimpact v50` with a perturbed ensemble (tests/regression/decks/v50_tiny.xml):
- the series: its ensemble rows carry distinct seeds and perturbations within the deck's scatter;
  v50.txt has the probit V50 inside its 95 % interval, V10 < V50 < V90, the MIL-STD-662F style
  and Lambert-Jonas lines; the probit curve rises; the plots are written;
- the series run again gives the same shots.csv (all but the wall times), and every shot the
  same fields (each snapshot dataset bitwise) and impactor motion and broken-bond counts
  (history.csv, bitwise; global energy sums may differ in the last bits between rank counts,
  see compare_runs.py): a seed and the deck reproduce a shot;
- nominal shots that do not bracket V50 (10 and 12 m/s, both rebounds) stop the series before
  the ensemble with exit 1 and a message that says which speed to add;
- with --mpiexec "<launcher of 2 ranks>": the second series instead runs on 2 ranks with
  --groups 2 (each ensemble shot on one rank) and must give the same; then, as after a kill
  during the ensemble (shots.csv with the nominal shots only, the last shot unfinished),
  --resume takes the nominal shots from shots.csv and the finished ensemble shots from their
  own shot.csv without running them, runs the last one, and gives the same table;
- a series stopped part way (the last two ensemble shots not run): --report runs no shot and
  writes v50.txt from the finished ones (their bracket, shots_not_run 2), and --resume after it
  runs the two and ends as the whole series; --report where no series ran is refused;
- a finished series resumed with Added Velocities runs only the added shot, with its own seed,
  keeps the earlier rows and counts it; a list without its unit is refused;
- a kill in the middle of a shot after its checkpoint (Output/Checkpoint Interval): --resume
  continues that shot from its checkpoint, and the series, the shot's history and snapshots are
  those of a series that never stopped; another shot's checkpoint in its place is refused with a
  warning and the shot runs from t = 0.

usage: check_v50_ensemble.py <pdimpact> <deck> <work directory> [--mpiexec "<launcher>"]
"""
import csv
import math
import os
import re
import shlex
import shutil
import subprocess
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from compare_runs import history  # noqa: E402


def key_values(path):
    with open(path) as f:
        return dict(line.split(": ", 1) for line in f.read().splitlines())


def table(directory):
    with open(os.path.join(directory, "shots.csv")) as f:
        return list(csv.DictReader(f))


def without_wall_time(rows):
    return [{k: v for k, v in r.items() if k != "wall_time_s"} for r in rows]


def series(command, deck, out, env, extra=()):
    result = subprocess.run(command + ["v50", deck, "--output", out, *extra], env=env,
                            capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    return result.stdout


def no_bracket_says_what_to_add(exe, deck, out, env):
    result = subprocess.run([exe, "v50", deck, "--output", out, "--set",
                             "Ballistic Limit/Velocities=10 12 m/s"], env=env,
                            capture_output=True, text=True, timeout=600)
    message = result.stderr.strip().splitlines()[-1] if result.stderr.strip() else ""
    assert result.returncode == 1, (result.returncode, result.stderr[-2000:])
    assert "Ensemble Shots" in message and "none perforated: add a speed above 12 m/s" in message, \
        message
    print(f"no bracket: {message}")


def same_series(a, b):
    ta, tb = table(a), table(b)
    assert without_wall_time(ta) == without_wall_time(tb), (ta, tb)
    for row in ta:
        da, db = (os.path.join(d, row["directory"]) for d in (a, b))
        (head, ha), (_, hb) = history(os.path.join(da, "history.csv")), \
            history(os.path.join(db, "history.csv"))
        exact = [k for k, c in enumerate(head)
                 if c in ("step", "broken_bonds") or c.startswith("impactor_")]
        assert ha.shape == hb.shape and np.array_equal(ha[:, exact], hb[:, exact]), da
        snapshots = sorted(f for f in os.listdir(da) if f.endswith(".h5"))
        assert snapshots == sorted(f for f in os.listdir(db) if f.endswith(".h5")), da
        for name in snapshots:
            with h5py.File(os.path.join(da, name)) as fa, h5py.File(os.path.join(db, name)) as fb:
                for key in fa.keys():
                    assert np.array_equal(fa[key][...], fb[key][...]), f"{da}/{name}:/{key}"
    va, vb = key_values(os.path.join(a, "v50.txt")), key_values(os.path.join(b, "v50.txt"))
    assert va == vb, (va, vb)


def reports_a_series_stopped_part_way(exe, deck, work, env):
    """--report on a series whose last two ensemble shots never ran: no shot runs, v50.txt comes
    from the finished shots (its bracket is theirs, worked out here from their rows), and a
    --resume afterwards finishes the series as one that never stopped."""
    first, partial = os.path.join(work, "first"), os.path.join(work, "partial")
    shutil.copytree(first, partial)
    rows = table(partial)
    nominal = sum(1 for r in rows if int(r["seed"]) == 0)
    for r in rows[-2:]:
        shutil.rmtree(os.path.join(partial, r["directory"]))
    with open(os.path.join(partial, "shots.csv")) as f:
        lines = f.read().splitlines()
    with open(os.path.join(partial, "shots.csv"), "w") as f:
        f.write("\n".join(lines[:1 + nominal]) + "\n")
    for name in ("v50.txt", "v50_probit.csv", "v50_probit.png"):
        os.remove(os.path.join(partial, name))
    log = series([exe], deck, partial, env, ["--report"])
    assert log.count("not run (--report)") == 2 and "2 planned shots not run" in log, log
    for r in rows[-2:]:
        assert not os.path.exists(os.path.join(partial, r["directory"])), "a shot ran"
    done = rows[:-2]
    limit = key_values(os.path.join(partial, "v50.txt"))
    assert int(limit["shots"]) == len(done) and int(limit["shots_not_run"]) == 2, limit
    counted = [r for r in done if r["outcome"] in ("perforation", "rebound", "embedded")]
    stopped = [float(r["impact_velocity_m_s"]) for r in counted if r["outcome"] != "perforation"]
    through = [float(r["impact_velocity_m_s"]) for r in counted if r["outcome"] == "perforation"]
    assert int(limit["counted_shots"]) == len(counted), limit
    assert math.isclose(float(limit["highest_non_perforating_m_s"]), max(stopped, default=0),
                        rel_tol=1e-7), limit
    assert math.isclose(float(limit["lowest_perforating_m_s"]), min(through, default=0),
                        rel_tol=1e-7), limit
    assert without_wall_time(table(partial)) == without_wall_time(done)
    series([exe], deck, partial, env, ["--resume"])
    same_series(first, partial)
    # Stopped inside the bisection: its last shot unfinished, so the ensemble is not planned.
    bisecting = os.path.join(work, "bisecting")
    shutil.copytree(first, bisecting)
    with open(os.path.join(bisecting, "shots.csv"), "w") as f:
        f.write("\n".join(lines[:nominal]) + "\n")
    for r in rows[nominal - 1:]:
        shutil.rmtree(os.path.join(bisecting, r["directory"]))
    log = series([exe], deck, bisecting, env, ["--report"])
    ensemble = len(rows) - nominal
    assert "ensemble: not planned yet" in log, log
    early = key_values(os.path.join(bisecting, "v50.txt"))
    assert int(early["shots"]) == nominal - 1 and \
        int(early["shots_not_run"]) == 1 + ensemble, early
    nowhere = subprocess.run([exe, "v50", deck, "--output", os.path.join(work, "nowhere"),
                              "--report"], env=env, capture_output=True, text=True, timeout=60)
    assert nowhere.returncode != 0 and "shots.csv is missing" in nowhere.stderr, nowhere.stderr
    print(f"--report of {len(done)} of {len(rows)} shots: V50 {float(limit['v50_m_s']):.2f} m/s, "
          "no shot run; --resume then ends as the whole series; stopped inside the bisection: "
          f"{nominal - 1} shots, the ensemble not planned; refused where no series ran")


def adds_shots_to_a_finished_series(exe, deck, work, env):
    """A finished series resumed with Added Velocities: every earlier shot comes from the table
    (none runs again), the added one runs as the next shot with its own seed and perturbation,
    and the estimates count it."""
    first, more = os.path.join(work, "first"), os.path.join(work, "added")
    shutil.copytree(first, more)
    rows = table(more)
    before = key_values(os.path.join(more, "v50.txt"))
    speed = float(before["v50_m_s"])
    log = series([exe], deck, more, env,
                 ["--resume", "--set", f"Ballistic Limit/Added Velocities={speed!r} m/s"])
    assert log.count("from shots.csv") == len(rows), log
    assert "then 1 added" in log, log
    grown = table(more)
    assert without_wall_time(grown[:-1]) == without_wall_time(rows), "earlier shots changed"
    new = grown[-1]
    assert new["directory"] == f"shot_{len(rows) + 1:02d}", new
    assert math.isclose(float(new["impact_velocity_m_s"]), speed, rel_tol=1e-9), new
    assert int(new["seed"]) > 0 and new["seed"] not in {r["seed"] for r in rows}, new
    assert 0 < float(new["impact_offset_m"]), new
    after = key_values(os.path.join(more, "v50.txt"))
    counts = new["outcome"] in ("perforation", "rebound", "embedded")
    assert int(after["shots"]) == len(rows) + 1, after
    assert int(after["counted_shots"]) == int(before["counted_shots"]) + counts, after
    bad = subprocess.run([exe, "v50", deck, "--output", os.path.join(work, "bad_added"), "--set",
                          "Ballistic Limit/Added Velocities=20"], env=env, capture_output=True,
                         text=True, timeout=60)
    assert bad.returncode != 0 and "Added Velocities" in bad.stderr, bad.stderr
    print(f"an added shot at {speed:.2f} m/s: {new['outcome']}, seed {new['seed']}; the "
          f"{len(rows)} earlier shots kept; a speed without its unit refused")


def resumes_a_shot_cut_off(exe, deck, work, env):
    """A kill in the middle of the last ensemble shot, after its checkpoint: --resume goes on
    from that checkpoint (not from t = 0) and the series ends as one that never stopped: the
    same table, the shot's whole history and every snapshot bitwise, indexed in fields.xdmf."""
    every = ["--set", "Output/Checkpoint Interval=100"]
    straight, cut = os.path.join(work, "straight"), os.path.join(work, "cut")
    series([exe], deck, straight, env, every)
    shutil.copytree(straight, cut)
    rows = table(cut)
    last = os.path.join(cut, rows[-1]["directory"])
    with h5py.File(os.path.join(last, "checkpoint.h5")) as f:
        checkpoint = int(f.attrs["step"])
    # What the kill leaves: the rows to 20 steps past the checkpoint in history.csv.partial,
    # the last of them cut short, no later snapshot, no shot.csv, summary or v50.txt.
    with open(os.path.join(last, "history.csv")) as f:
        lines = f.read().splitlines()
    kept = [lines[0]] + [r for r in lines[1:] if int(float(r.split(",")[0])) <= checkpoint + 20]
    with open(os.path.join(last, "history.csv.partial"), "w") as f:
        f.write("\n".join(kept) + "\n" + lines[len(kept)][:7])
    os.remove(os.path.join(last, "history.csv"))
    for name in os.listdir(last):
        step = re.fullmatch(r"snapshot_(\d+)\.h5", name)
        if name in ("shot.csv", "summary.txt") or (step and int(step.group(1)) > checkpoint):
            os.remove(os.path.join(last, name))
    with open(os.path.join(cut, "shots.csv")) as f:
        table_lines = f.read().splitlines()
    nominal = sum(1 for r in rows if int(r["seed"]) == 0)
    with open(os.path.join(cut, "shots.csv"), "w") as f:
        f.write("\n".join(table_lines[:1 + nominal]) + "\n")
    os.remove(os.path.join(cut, "v50.txt"))
    log = series([exe], deck, cut, env, every + ["--resume"])
    assert f"continuing from {last}.interrupted/checkpoint.h5 (step {checkpoint})" in log, log
    assert not os.path.exists(last + ".interrupted"), "the interrupted copy stays"
    assert without_wall_time(table(cut)) == without_wall_time(rows)
    assert key_values(os.path.join(cut, "v50.txt")) == key_values(os.path.join(straight, "v50.txt"))
    done = os.path.join(straight, rows[-1]["directory"])
    (head, ha), (_, hb) = history(os.path.join(done, "history.csv")), \
        history(os.path.join(last, "history.csv"))
    exact = [k for k, c in enumerate(head)
             if c in ("step", "broken_bonds") or c.startswith("impactor_")]
    assert ha.shape == hb.shape and np.array_equal(ha[:, exact], hb[:, exact]), "history"
    index = open(os.path.join(last, "fields.xdmf")).read()
    snapshots = sorted(f for f in os.listdir(done) if f.startswith("snapshot_"))
    for name in snapshots:
        assert f"{name}:/displacement" in index, (name, "not in fields.xdmf")
        with h5py.File(os.path.join(done, name)) as fa, h5py.File(os.path.join(last, name)) as fb:
            for key in fa.keys():
                assert np.array_equal(fa[key][...], fb[key][...]), f"{name}:/{key}"
    # Another shot's checkpoint in its place (the series' speeds changed since): refused with a
    # warning, and the shot runs from t = 0 to the same end.
    other = os.path.join(straight, rows[-2]["directory"], "checkpoint.h5")
    shutil.copy(other, os.path.join(last, "checkpoint.h5"))
    os.remove(os.path.join(last, "shot.csv"))
    with open(os.path.join(cut, "shots.csv"), "w") as f:
        f.write("\n".join(table_lines[:1 + nominal]) + "\n")
    log = series([exe], deck, cut, env, every + ["--resume"])
    assert "was written by a deck with other physics" in log and \
        f"{rows[-1]['directory']} runs from t = 0" in log, log
    assert without_wall_time(table(cut)) == without_wall_time(rows)
    print(f"a shot cut off after its checkpoint (step {checkpoint}) continues from it: the same "
          f"table, history and {len(snapshots)} snapshots; another shot's checkpoint in its "
          "place is refused and the shot runs from t = 0")


def main():
    exe, deck, work = sys.argv[1:4]
    options = sys.argv[4:]
    launcher = shlex.split(options[options.index("--mpiexec") + 1]) if "--mpiexec" in options else []
    text = open(deck).read()
    ensemble = int(re.search(r'name="Ensemble Shots" type="int" value="(\d+)"', text).group(1))
    scatter_mm = float(re.search(r'name="Impact Point Scatter" type="string" value="([0-9.]+) mm"',
                                 text).group(1))
    obliquity_deg = float(re.search(r'name="Obliquity Scatter" type="string" value="([0-9.]+) deg"',
                                    text).group(1))
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    # The sequential series on 2 threads, the grouped one on 2 ranks of 1 thread: results do not
    # depend on either.
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_PROC_BIND="false")
    first = os.path.join(work, "first")
    series([exe], deck, first, dict(env, OMP_NUM_THREADS="2"))

    rows = table(first)
    perturbed = [r for r in rows if int(r["seed"]) > 0]
    assert len(perturbed) == ensemble, rows
    assert len({r["seed"] for r in perturbed}) == ensemble, perturbed
    for r in perturbed:
        assert 0 < float(r["impact_offset_m"]) <= scatter_mm * 1e-3, r
        assert 0 < float(r["obliquity_deg"]) <= obliquity_deg + 1e-9, r
    limit = key_values(os.path.join(first, "v50.txt"))
    assert limit["probit"] in ("fitted", "separated (no overlap zone: sigma's estimate is 0)"), limit
    v50 = float(limit["v50_m_s"])
    low = -math.inf if limit["v50_low_m_s"] == "unbounded" else float(limit["v50_low_m_s"])
    high = math.inf if limit["v50_high_m_s"] == "unbounded" else float(limit["v50_high_m_s"])
    assert low <= v50 <= high, limit
    assert float(limit["v10_m_s"]) <= v50 <= float(limit["v90_m_s"]), limit
    for k in ("mil_std_v50_m_s", "lambert_jonas", "sigma_m_s", "counted_shots"):
        assert k in limit, k
    with open(os.path.join(first, "v50_probit.csv")) as f:
        p = [float(r["probability"]) for r in csv.DictReader(f)]
    assert all(b >= a for a, b in zip(p, p[1:])) and p[0] < 0.5 < p[-1], p
    for png in ("v50_probit.png", "v50_residual.png"):
        assert os.path.getsize(os.path.join(first, png)) > 1000, png
    print(f"series: {len(rows)} shots, V50 {v50:.2f} m/s [{low:.2f}, {high:.2f}], "
          f"MIL-STD {limit['mil_std_v50_m_s']}")

    no_bracket_says_what_to_add(exe, deck, os.path.join(work, "no_bracket"), env)

    second = os.path.join(work, "second")
    if not launcher:
        series([exe], deck, second, dict(env, OMP_NUM_THREADS="2"))
        same_series(first, second)
        print("a second run reproduces every shot bitwise")
        reports_a_series_stopped_part_way(exe, deck, work, env)
        adds_shots_to_a_finished_series(exe, deck, work, env)
        resumes_a_shot_cut_off(exe, deck, work, env)
        print("6 passed, 0 failed")
        return
    log = series(launcher + [exe], deck, second, env, ["--groups", "2"])
    assert "2 groups of ranks at once" in log, log
    same_series(first, second)
    print("2 ranks in 2 groups: the same shots bitwise")

    # A kill during the ensemble leaves shots.csv with the nominal shots only, and no v50.txt;
    # say the last ensemble shot had not finished.
    nominal = [r for r in rows if int(r["seed"]) == 0]
    with open(os.path.join(second, "shots.csv")) as f:
        lines = f.read().splitlines()
    with open(os.path.join(second, "shots.csv"), "w") as f:
        f.write("\n".join(lines[:1 + len(nominal)]) + "\n")
    os.remove(os.path.join(second, "v50.txt"))
    last = perturbed[-1]["directory"]
    shutil.rmtree(os.path.join(second, last))
    stamp = lambda r: os.stat(os.path.join(second, r["directory"], "history.csv")).st_mtime_ns
    before = {r["directory"]: stamp(r) for r in rows if r["directory"] != last}
    log = series(launcher + [exe], deck, second, env, ["--groups", "2", "--resume"])
    assert log.count("from shots.csv") == len(nominal), log
    assert {d: stamp({"directory": d}) for d in before} == before, "finished shots ran again"
    assert os.path.exists(os.path.join(second, last, "shot.csv")), "the last shot did not run"
    same_series(first, second)
    print("resumed after a kill: the same table")
    reports_a_series_stopped_part_way(exe, deck, work, env)
    adds_shots_to_a_finished_series(exe, deck, work, env)
    resumes_a_shot_cut_off(exe, deck, work, env)
    print("7 passed, 0 failed")


if __name__ == "__main__":
    main()
