#!/usr/bin/python3
"""Moves a `pdimpact v50` series between its run directory and its committed results.

A paper series runs for hours and outlives a session, but a session's machine may keep nothing:
the run directory (checkpoints, snapshots: gigabytes) is then lost, the results directory in
docs/results/ (the series' tables and each finished shot's small files) is committed.

  seed RESULTS RUN     make RUN a directory `pdimpact v50 --resume` continues: the series'
                       shots.csv and series.txt and each finished shot's files under the
                       directory name shots.csv gives it (results name it shot_NN_<speed>ft_s).
                       Refuses a RUN that already holds a series.
  collect RUN RESULTS  copy back what RUN has finished: series.txt, each finished shot's
                       shot.csv and summary.txt as shot_NN_<speed>ft_s, and shots.csv with
                       every finished shot (while a series runs, its shots.csv holds the
                       nominal shots only: the ensemble's finished ones are in their own
                       shot.csv until the series ends); v50.txt only if it counts every
                       finished shot (pdimpact writes it when a series or a --report ends, so
                       a series cut off leaves an older one: then make it with `pdimpact v50
                       ... --report` on a copy of RUN).

usage: series_results.py seed RESULTS RUN | collect RUN RESULTS
"""
import csv
import os
import re
import shutil
import sys

SERIES_FILES = ("shots.csv", "series.txt", "v50.txt")
SHOT_DIRECTORY = re.compile(r"shot_\d+")
SHOT_FILES = ("shot.csv", "summary.txt")


def finished_shots(directory):
    """The rows of DIRECTORY/shots.csv (the series' finished shots), or an error naming it."""
    path = os.path.join(directory, "shots.csv")
    if not os.path.isfile(path):
        sys.exit(f"error: {path} is missing: {directory} holds no series")
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def results_name(shot):
    """The results directory's name of a shot: its number and nominal speed in ft/s."""
    return f"shot_{int(shot['shot']):02d}_{float(shot['impact_velocity_ft_s']):.1f}ft_s"


def copy_present(names, source, target):
    os.makedirs(target, exist_ok=True)
    for name in names:
        path = os.path.join(source, name)
        if os.path.isfile(path):
            shutil.copy2(path, os.path.join(target, name))


def seed(results, run):
    shots = finished_shots(results)
    if os.path.exists(os.path.join(run, "shots.csv")):
        sys.exit(f"error: {run} already holds a series (shots.csv); resume it as it is")
    for shot in shots:
        source = os.path.join(results, results_name(shot))
        if not os.path.isdir(source):
            sys.exit(f"error: {source} is missing: shot {shot['shot']} of {results}/shots.csv")
        copy_present(SHOT_FILES, source, os.path.join(run, shot["directory"]))
    copy_present(SERIES_FILES, results, run)
    print(f"{run}: {len(shots)} finished shots from {results}")


def all_finished_shots(run):
    """The header of RUN/shots.csv and its rows with those of the shots finished since, from
    their own shot.csv, by shot number."""
    rows = {int(r["shot"]): r for r in finished_shots(run)}
    with open(os.path.join(run, "shots.csv"), newline="") as f:
        header = next(csv.reader(f))
    for name in sorted(os.listdir(run)):
        own = os.path.join(run, name, "shot.csv")
        if SHOT_DIRECTORY.fullmatch(name) and os.path.isfile(own):
            with open(own, newline="") as f:
                for r in csv.DictReader(f):
                    rows.setdefault(int(r["shot"]), r)
    return header, [rows[k] for k in sorted(rows)]


def counted_shots(v50):
    """The `shots:` count of a v50.txt, or None where there is none."""
    if not os.path.isfile(v50):
        return None
    with open(v50) as f:
        for line in f:
            if line.startswith("shots:"):
                return int(line.split(":")[1])
    return None


def collect(run, results):
    header, shots = all_finished_shots(run)
    for shot in shots:
        copy_present(SHOT_FILES, os.path.join(run, shot["directory"]),
                     os.path.join(results, results_name(shot)))
    copy_present(["series.txt"], run, results)
    v50 = os.path.join(run, "v50.txt")
    counted = counted_shots(v50)
    if counted == len(shots):
        copy_present(["v50.txt"], run, results)
    elif counted is not None:
        print(f"{v50} counts {counted} of the {len(shots)} finished shots: not copied; make it "
              "with `pdimpact v50 ... --report` on a copy of the run directory")
    table = os.path.join(results, "shots.csv")
    with open(table + ".partial", "w", newline="") as f:  # complete or absent, as pdimpact's
        writer = csv.DictWriter(f, fieldnames=header, lineterminator="\n")
        writer.writeheader()
        writer.writerows(shots)
    os.replace(table + ".partial", table)
    print(f"{results}: {len(shots)} finished shots from {run}")


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in ("seed", "collect"):
        sys.exit(__doc__)
    (seed if sys.argv[1] == "seed" else collect)(sys.argv[2], sys.argv[3])


if __name__ == "__main__":
    main()
