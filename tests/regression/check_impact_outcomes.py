#!/usr/bin/env python3
"""Issue 4 tests 4-5 on the quick impact deck (xml/impact/pmb_plate_quick.xml):
- the ball rebounds at 10 m/s and perforates at 120 m/s (pdimpact run, summary.txt);
- `pdimpact v50` with a listed series writes its table, V50 bracket, fit and plots.

usage: check_impact_outcomes.py <pdimpact> <deck> <work directory>
"""
import csv
import os
import subprocess
import sys


def summary(path):
    with open(path) as f:
        return dict(line.split(": ", 1) for line in f.read().splitlines())


def main():
    exe, deck, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    text = open(deck).read()
    assert "0 0 -60 m/s" in text, "the quick deck's impactor velocity changed"
    env = dict(os.environ, OMP_NUM_THREADS="2", OMP_PROC_BIND="spread", OMP_PLACES="threads")
    for speed, expected in ((10, "rebound"), (120, "perforation")):
        variant = os.path.join(work, f"quick_{speed}.xml")
        with open(variant, "w") as f:
            f.write(text.replace("0 0 -60 m/s", f"0 0 -{speed} m/s"))
        out = os.path.join(work, f"run_{speed}")
        subprocess.run([exe, "run", variant, "--output", out], env=env, check=True,
                       stdout=subprocess.DEVNULL, timeout=600)
        s = summary(os.path.join(out, "summary.txt"))
        assert s["outcome"] == expected, f"{speed} m/s: {s['outcome']}, expected {expected}"
        residual = float(s["residual_velocity_m_s"])
        assert (residual < 0) == (expected == "rebound"), residual
        print(f"{speed} m/s: {s['outcome']}, residual {residual:.2f} m/s, "
              f"residual energy {float(s['residual_energy_fraction']):.3f}")

    series = os.path.join(work, "series.xml")
    with open(series, "w") as f:
        f.write(text.replace('<Parameter name="Lower Velocity"',
                             '<Parameter name="Velocities" type="string" value="10 120 m/s"/>\n'
                             '    <Parameter name="Lower Velocity"'))
    out = os.path.join(work, "v50")
    subprocess.run([exe, "v50", series, "--output", out], env=env, check=True,
                   stdout=subprocess.DEVNULL, timeout=600)
    with open(os.path.join(out, "shots.csv")) as f:
        shots = list(csv.DictReader(f))
    assert [s["outcome"] for s in shots] == ["rebound", "perforation"], shots
    limit = summary(os.path.join(out, "v50.txt"))
    assert float(limit["v50_m_s"]) == 65.0 and limit["bracketed"] == "yes", limit
    for png in ("v50_residual.png", "v50_velocity_histories.png", "damage_shot_01.png"):
        assert os.path.getsize(os.path.join(out, png)) > 1000, png
    print("2 passed, 0 failed")


if __name__ == "__main__":
    main()
