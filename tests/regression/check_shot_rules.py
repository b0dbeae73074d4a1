#!/usr/bin/env python3
"""Issue 13 shot outcome rules on the tiny impact deck (tests/regression/decks/v50_tiny.xml):
- a shot that has made its hole and flies on free of the target at End Time, not yet past it,
  is extended and ends a perforation (before, it was reported "embedded" with its residual
  speed); with no extension allowed it is "undecided", with a warning, not "embedded";
- with the path-clear rule (Solver/Perforation When Path Clear, the default) the same shot is
  a perforation as soon as nothing ahead of the ball's widest section can brake it, earlier
  than by the rear rule and with the residual speed the rear rule finds later, less what the
  hole's rim adds pushing on the ball's back half (forward only); likewise for the
  hemispherical-nosed cylinder;
- an impactor that overlaps the target at t = 0, or whose path misses the target (aimed past
  it, flying away from it, or sideways above it), that starts too far away to reach the target
  within End Time and the Maximum Extension, or that is so fast that it would cross more than a
  node spacing in a step, is refused by `check` with exit status 1 and a message naming the
  parameter.

usage: check_shot_rules.py <pdimpact> <deck> <work directory>
"""
import os
import subprocess
import sys


def summary(path):
    with open(path) as f:
        return dict(line.split(": ", 1) for line in f.read().splitlines())


def variant(text, work, name, replacements):
    for old, new in replacements:
        assert old in text, old
        text = text.replace(old, new)
    path = os.path.join(work, name + ".xml")
    with open(path, "w") as f:
        f.write(text)
    return path


def main():
    exe, deck, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    text = open(deck).read()
    env = dict(os.environ, OMP_NUM_THREADS="2", OMP_PROC_BIND="false")
    speed = ('name="Velocity" type="string" value="0 0 -40 m/s"',
             'name="Velocity" type="string" value="0 0 -30 m/s"')
    extension = ('name="Maximum Extension" type="string" value="5 ms"',
                 'name="Maximum Extension" type="string" value="0 s"')
    end = '<Parameter name="End Time" type="string" value="0.5 ms"/>'
    rear_rule = (end, end + '<Parameter name="Perforation When Path Clear" type="bool" '
                 'value="false"/>')
    # At 30 m/s the ball leaves the hole at about 10.8 m/s and is still 0.4 mm short of the
    # exit plane at End Time (0.5 ms).
    for name, replacements, expected in (("free_flight", [speed, rear_rule], "perforation"),
                                         ("no_extension", [speed, extension, rear_rule],
                                          "undecided")):
        out = os.path.join(work, name)
        log = subprocess.run([exe, "run", variant(text, work, name, replacements), "--output", out],
                             env=env, capture_output=True, text=True, timeout=300)
        assert log.returncode == 0, log.stderr
        s = summary(os.path.join(out, "summary.txt"))
        assert s["outcome"] == expected, (name, s["outcome"], log.stdout[-2000:])
        assert "shot undecided at t = 0.000500" in log.stdout or expected == "undecided", log.stdout
        assert ("warning: the shot is undecided" in log.stdout) == (expected == "undecided"), \
            log.stdout[-2000:]
        print(f"{name}: {s['outcome']} at t = {float(s['end_time_s']) * 1e3:.3f} ms, residual "
              f"{float(s['residual_velocity_m_s']):.2f} m/s")

    # The path-clear rule against the rear rule, on the sphere and the hemispherical nose.
    sphere = 'name="Shape" type="string" value="Sphere"/>'
    length = '<Parameter name="Length" type="string" value="3 mm"/>'
    nose = (sphere, sphere.replace("Sphere", "Hemispherical Cylinder") + length)
    for shape, extra in (("sphere", []), ("hemispherical", [nose])):
        runs = {}
        for rule, replacements in (("path_clear", [speed] + extra),
                                   ("rear_past_far_face", [speed, rear_rule] + extra)):
            name = f"{shape}_{rule}"
            out = os.path.join(work, name)
            log = subprocess.run([exe, "run", variant(text, work, name, replacements), "--output",
                                  out], env=env, capture_output=True, text=True, timeout=300)
            assert log.returncode == 0, log.stderr
            runs[rule] = summary(os.path.join(out, "summary.txt"))
            assert runs[rule]["outcome"] == "perforation", (name, runs[rule]["outcome"])
            assert runs[rule]["perforation_rule"] == rule, (name, runs[rule]["perforation_rule"])
        early, late = runs["path_clear"], runs["rear_past_far_face"]
        t_early, t_late = float(early["end_time_s"]), float(late["end_time_s"])
        v_early = float(early["residual_velocity_m_s"])
        v_late = float(late["residual_velocity_m_s"])
        assert t_early < t_late, (shape, t_early, t_late)
        # Behind its widest section the rim can only push it on: never slower later, and here
        # by under 1 % of the residual (the rim's push on the back half).
        assert v_early <= v_late * (1 + 1e-12) and v_late - v_early < 0.01 * v_late, \
            (shape, v_early, v_late)
        print(f"{shape}: path clear at {t_early * 1e3:.3f} ms ({v_early:.4f} m/s), rear past the "
              f"far face at {t_late * 1e3:.3f} ms ({v_late:.4f} m/s)")

    position = 'name="Position" type="string" value="0 0 3.1 mm"'
    velocity = 'name="Velocity" type="string" value="0 0 -40 m/s"'
    refused = (
        ("overlapping", position, position.replace("0 0 3.1 mm", "0 0 1.5 mm"),
         "Impactor/Position: the impactor overlaps the target at t = 0"),
        ("aimed_past", position, position.replace("0 0 3.1 mm", "30 0 3.1 mm"),
         "Impactor/Velocity: the impactor misses the target"),
        ("flying_away", velocity, velocity.replace("0 0 -40", "0 0 40"),
         "Impactor/Velocity: the impactor misses the target"),
        ("sideways", velocity, velocity.replace("0 0 -40", "40 0 0"),
         "Impactor/Velocity: the impactor misses the target"),
        # 5.5 ms at 40 m/s is 220 mm: 1 m away it cannot arrive (it would be labelled
        # "undecided" after the whole extension)
        ("too_far", position, position.replace("0 0 3.1 mm", "0 0 1000 mm"),
         "Impactor/Position: at 40 m/s the impactor flies"),
        # the deck's step, well under a microsecond, times 1e7 m/s is metres a step
        ("too_fast", velocity, velocity.replace("0 0 -40", "0 0 -1e7"),
         "Impactor/Velocity: at 1e+07 m/s the impactor moves"),
    )
    for name, old, new, message in refused:
        result = subprocess.run([exe, "check", variant(text, work, name, [(old, new)])], env=env,
                                capture_output=True, text=True, timeout=60)
        assert result.returncode == 1, (name, result.returncode, result.stderr)
        assert message in result.stderr, (name, result.stderr)
        print(f"{name}: refused: {result.stderr.strip()[:150]}")
    # Every impactor shape passes check and is named in its report with a bound on its flight
    # before contact: the top node layer is at z = 0.5 mm; the sphere's and the hemispherical
    # nose's lowest point at 1.1 mm (0.6 mm to fly), the cylinders' faces at 3.1 mm (2.6 mm;
    # the bound, taken with the tube's radius, may be lower).
    chamfer = '<Parameter name="Chamfer" type="string" value="0.5 mm"/>'
    for shape, extra, flight in (("Sphere", "", 0.6e-3), ("Flat Cylinder", length, 2.6e-3),
                                 ("Hemispherical Cylinder", length, 0.6e-3),
                                 ("Chamfered Cylinder", length + chamfer, 2.6e-3)):
        path = variant(text, work, "shape_" + shape.split()[0].lower(),
                       [(sphere, sphere.replace("Sphere", shape) + extra)])
        result = subprocess.run([exe, "check", path], env=env, capture_output=True, text=True,
                                timeout=60)
        assert result.returncode == 0, (shape, result.returncode, result.stderr[-2000:])
        assert f"impactor: {shape.lower()}, radius" in result.stdout, (shape, result.stdout[-3000:])
        bound = float(result.stdout.split("no contact before ")[1].split(" m ")[0])
        exact = shape in ("Sphere", "Hemispherical Cylinder")
        assert (abs(bound - flight) < 1e-9) if exact else (0 < bound <= flight + 1e-9), (shape, bound)
        print(f"{shape}: check names it; no contact before {bound * 1e3:.2f} mm of flight")
    print("14 passed, 0 failed")


if __name__ == "__main__":
    main()
