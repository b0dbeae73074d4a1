#!/usr/bin/env python3
"""Issue 4 tests on a quick impact deck (xml/impact/pmb_plate_quick.xml,
xml/impact/flat_panel_quick.xml, xml/impact/stringer_panel_quick.xml):
- the impactor rebounds at a low speed and perforates at a high one (pdimpact run, summary.txt);
- with --series, `pdimpact v50` on those two speeds writes its table, V50 bracket (their middle),
  fit and plots; cut back to its first shot, `--resume` takes that shot from the table, runs the
  second again and gives the same result;
- with --mpiexec "<launcher>", all of it on MPI ranks (1 thread each);
- with --balance <tolerance>, each run's energy balance (history.csv: kinetic + strain +
  impactor + contact + short-range + breakage + viscous, total_energy_J) at its end against the
  impact energy. On the quick composite panel the zero-energy-mode control's energy that leaves
  with the broken bonds (solver/lamina_forces.hpp, pass 4) was once not counted: at 800 ft/s
  the total then ended about 9 % low after 0.1 ms.

usage: check_impact_outcomes.py <pdimpact> <deck> <work directory> <low> <high> [--series]
                                [--mpiexec "<launcher>"] [--balance <tolerance>]
       (speeds in m/s; they replace the deck's impactor velocity "0 0 -<v> <unit>")
"""
import re
import csv
import os
import shlex
import subprocess
import sys


def summary(path):
    with open(path) as f:
        return dict(line.split(": ", 1) for line in f.read().splitlines())


def main():
    exe, deck, work = sys.argv[1:4]
    low, high = float(sys.argv[4]), float(sys.argv[5])
    options = sys.argv[6:]
    launcher = shlex.split(options[options.index("--mpiexec") + 1]) if "--mpiexec" in options else []
    pdimpact = launcher + [exe]
    os.makedirs(work, exist_ok=True)
    # Variants live in the work directory: included files keep pointing at the deck's own.
    deck_dir = os.path.dirname(os.path.abspath(deck))
    text = re.sub(r'(name="File" type="string" value=")([^"/][^"]*)"',
                  lambda m: m.group(1) + os.path.join(deck_dir, m.group(2)) + '"', open(deck).read())
    velocity = re.search(r'name="Velocity" type="string" value="(0 0 -[0-9.]+ [a-z/]+)"', text)
    assert velocity, "the deck's impactor does not fly along -z"
    with_speed = lambda v: text.replace(velocity.group(1), f"0 0 -{v:g} m/s")
    env = dict(os.environ, OMP_NUM_THREADS="1" if launcher else "2", OMP_PROC_BIND="false")
    for speed, expected in ((low, "rebound"), (high, "perforation")):
        variant = os.path.join(work, f"quick_{speed:g}.xml")
        with open(variant, "w") as f:
            f.write(with_speed(speed))
        out = os.path.join(work, f"run_{speed}")
        subprocess.run(pdimpact + ["run", variant, "--output", out], env=env, check=True,
                       stdout=subprocess.DEVNULL, timeout=600)
        s = summary(os.path.join(out, "summary.txt"))
        assert s["outcome"] == expected, f"{speed} m/s: {s['outcome']}, expected {expected}"
        residual = float(s["residual_velocity_m_s"])
        assert (residual < 0) == (expected == "rebound"), residual
        print(f"{speed} m/s: {s['outcome']}, residual {residual:.2f} m/s, "
              f"residual energy {float(s['residual_energy_fraction']):.3f}")
        if "fiber_damage_extent_x_m" in s:  # laminates: each kind's extent within all damage's
            for kind in ("fiber_damage", "matrix_damage", "delamination"):
                for axis in "xy":
                    part, whole = (float(s[f"{k}_extent_{axis}_m"]) for k in (kind, "damage"))
                    assert 0 <= part <= whole, (kind, axis, part, whole)
            if expected == "perforation":  # a projectile through the plate breaks fibres
                assert float(s["fiber_damage_extent_x_m"]) > 0, s["fiber_damage_extent_x_m"]
            print(f"  extents x/y: fibre {float(s['fiber_damage_extent_x_m']) * 1e3:.1f}/"
                  f"{float(s['fiber_damage_extent_y_m']) * 1e3:.1f} mm, all damage "
                  f"{float(s['damage_extent_x_m']) * 1e3:.1f}/"
                  f"{float(s['damage_extent_y_m']) * 1e3:.1f} mm")
        if "--balance" in options:
            with open(os.path.join(out, "history.csv")) as f:
                rows = list(csv.DictReader(f))
            error = float(rows[-1]["total_energy_J"]) / float(rows[0]["total_energy_J"]) - 1
            print(f"  energy balance at {float(rows[-1]['time_s']) * 1e3:.3f} ms: {error:+.2e} "
                  f"of the impact energy")
            assert abs(error) < float(options[options.index("--balance") + 1]), error

    if "--series" not in options:
        print("1 passed, 0 failed")
        return
    series = os.path.join(work, "series.xml")
    with open(series, "w") as f:
        f.write(text.replace('<Parameter name="Lower Velocity"',
                             f'<Parameter name="Velocities" type="string" value="{low:g} {high:g} m/s"/>\n'
                             '    <Parameter name="Lower Velocity"'))
    out = os.path.join(work, "v50")
    subprocess.run(pdimpact + ["v50", series, "--output", out], env=env, check=True,
                   stdout=subprocess.DEVNULL, timeout=600)
    with open(os.path.join(out, "shots.csv")) as f:
        shots = list(csv.DictReader(f))
    assert [s["outcome"] for s in shots] == ["rebound", "perforation"], shots
    limit = summary(os.path.join(out, "v50.txt"))
    assert float(limit["v50_m_s"]) == 0.5 * (low + high) and limit["bracketed"] == "yes", limit
    for png in ("v50_residual.png", "v50_velocity_histories.png", "damage_shot_01.png"):
        assert os.path.getsize(os.path.join(out, png)) > 1000, png

    # An interrupted series (its table cut after the first shot, no v50.txt) resumed: the first
    # shot comes from the table, the second is run again, and the result is the same.
    table = open(os.path.join(out, "shots.csv")).read().splitlines()
    expected = open(os.path.join(out, "v50.txt")).read()
    with open(os.path.join(out, "shots.csv"), "w") as f:
        f.write("\n".join(table[:2]) + "\n")
    os.remove(os.path.join(out, "v50.txt"))
    log = subprocess.run(pdimpact + ["v50", series, "--output", out, "--resume"], env=env, check=True,
                         capture_output=True, text=True, timeout=600).stdout
    assert "shot_01: " in log and "from shots.csv: rebound" in log, log
    assert "shot_02" in log and log.count("from shots.csv") == 1, log
    assert open(os.path.join(out, "v50.txt")).read() == expected
    print("3 passed, 0 failed")


if __name__ == "__main__":
    main()
