#!/usr/bin/env python3
"""Issue 4, small-indentation force against Hertz: xml/verification/hertz_sphere.xml presses a
rigid sphere into an elastic PMB block through the CLI. The indentation delta is how far the
sphere's lowest point has passed the top node layer (the contact acts on node centres); the
force is the contact force on the impactor. A least-squares fit of F = k delta^(3/2) over
delta = 0.3 - 0.9 mm (contact radius sqrt(R delta) = 2.4 - 4.2 grid spacings; earlier the first
contact's ringing dominates) must give k within 10 % of Hertz's 4/3 E* sqrt(R), with
E* = E / (1 - nu^2), E = 3K (1 - 2 nu), nu = 1/4 (bond-based PMB). The finite block held at its
base is somewhat stiffer than a half-space.

usage: check_hertz.py <pdimpact> <deck> <output directory>
"""
import csv
import os
import subprocess
import sys

import numpy as np

RADIUS, BULK, NU, DX = 0.02, 10e9, 0.25, 1e-3  # as in the deck


def main():
    exe, deck, out = sys.argv[1:4]
    env = dict(os.environ, OMP_NUM_THREADS="2", OMP_PROC_BIND="spread", OMP_PLACES="threads")
    subprocess.run([exe, "run", deck, "--output", out], env=env, check=True,
                   stdout=subprocess.DEVNULL, timeout=600)
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    z = np.array([float(r["impactor_z_m"]) for r in rows])
    force = np.array([float(r["contact_force_z_N"]) for r in rows])
    top_layer = -0.5 * DX  # the block's top face is z = 0
    delta = top_layer - (z - RADIUS)
    fit = (delta > 0.3e-3) & (delta < 0.9e-3)
    basis = delta[fit] ** 1.5
    k = float(basis @ force[fit] / (basis @ basis))
    e_star = 3 * BULK * (1 - 2 * NU) / (1 - NU**2)
    hertz = 4 / 3 * e_star * np.sqrt(RADIUS)
    print(f"fit over {fit.sum()} rows: k = {k:.4e} N/m^1.5, Hertz {hertz:.4e}, ratio {k / hertz:.4f}")
    assert abs(k / hertz - 1) < 0.10, "indentation force off Hertz by more than 10 %"
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
