#!/usr/bin/env python3
"""Issue 3 coupons: a tension coupon of IM7/8552 (xml/coupons/tension_*.xml) run through the
CLI. The modulus is the slope of gauge stress (reaction at the held grip over the
coupon's cross-section) against gauge strain (mean x-displacement difference of the sections at
-L/4 and +L/4 over their distance) below 0.15 of the failure strain (the initial modulus). Expected: the modulus
(E11 = 22.05 Msi for 0 degrees, E22 = 1.355 Msi for 90, Table 1; the quasi-isotropic CLT
modulus 8.3575 Msi) within 3 %, G12 = 0.68 Msi of the +-45 laminate within 5 %, and failure (the
first broken bond, outside the tabs) at the failure strain (e_ft0 = 0.01578, e_mt0 = 0.00715)
within 3 %.

usage: check_coupon.py <pdimpact> <deck> <output directory> <modulus Msi> <failure strain>
       [--modulus-only]   (the strain only scales the fit range; the coupon need not fail)
       [--shear]          (+-45 laminate: the modulus is G12 = stress / (2 (eps_x - eps_y)), with
                          eps_y from the gauge's outer rows)
"""
import csv
import os
import subprocess
import sys

import h5py
import numpy as np

MSI = 6.894757293168361e9
INCH = 0.0254


def main():
    exe, deck, out = sys.argv[1:4]
    expected_modulus, expected_failure = float(sys.argv[4]) * MSI, float(sys.argv[5])
    modulus_only = "--modulus-only" in sys.argv[6:]
    shear = "--shear" in sys.argv[6:]
    tolerance = 0.05 if shear else 0.03  # the tolerances: G12 5 %, moduli 3 %
    env = dict(os.environ, OMP_NUM_THREADS="2", OMP_PROC_BIND="spread", OMP_PLACES="threads")
    subprocess.run([exe, "run", deck, "--output", out], env=env, check=True,
                   stdout=subprocess.DEVNULL, timeout=900)
    x = h5py.File(os.path.join(out, "mesh.h5"))["coordinates"][...]
    with open(os.path.join(out, "history.csv")) as f:
        history = {int(float(r["step"])): r for r in csv.DictReader(f)}
    length = x[:, 0].max() - x[:, 0].min()
    sections = []
    for target in (-length / 4, length / 4):
        column = x[np.argmin(np.abs(x[:, 0] - target)), 0]
        sections.append(np.abs(x[:, 0] - column) < 1e-9)
    gauge = x[sections[1], 0][0] - x[sections[0], 0][0]
    in_gauge = np.abs(x[:, 0]) <= length / 4
    rows = [in_gauge & (np.abs(x[:, 1] - x[:, 1].min()) < 1e-9),
            in_gauge & (np.abs(x[:, 1] - x[:, 1].max()) < 1e-9)]
    width = x[:, 1].max() - x[:, 1].min()
    spacing = 0.141 * INCH
    area = (x[:, 1].max() - x[:, 1].min() + spacing) * (x[:, 2].max() - x[:, 2].min() + 0.0072 * INCH)
    strain, stress, intact = [], [], []
    for name in sorted(f for f in os.listdir(out) if f.startswith("snapshot_")):
        with h5py.File(os.path.join(out, name)) as f:
            u = f["displacement"][...]
            step = int(f.attrs["step"])
            intact.append(f["damage"][...].max() == 0)
        row = history[min(history, key=lambda k: abs(k - step))]
        axial = (u[sections[1], 0].mean() - u[sections[0], 0].mean()) / gauge
        lateral = (u[rows[1], 1].mean() - u[rows[0], 1].mean()) / width
        strain.append(2 * (axial - lateral) if shear else axial)
        stress.append(-float(row["reaction_hold_x_N"]) / area)
    strain, stress, intact = np.array(strain), np.array(stress), np.array(intact)
    last = int(np.nonzero(intact)[0][-1])  # the last snapshot before any bond broke
    assert modulus_only or last < len(strain) - 1, "the coupon did not fail"
    # The initial modulus: matrix bonds soften as 1/(1 + eps/eps_0), so the fit stays below
    # 15 % of the failure strain (under 1 % softening of the matrix at 90 degrees).
    fit = (strain > 0.02 * expected_failure) & (strain < 0.15 * expected_failure) & intact
    modulus = np.polyfit(strain[fit], stress[fit], 1)[0]
    failure = strain[last]
    print(f"modulus {modulus / MSI:.4f} Msi, ratio {modulus / expected_modulus:.4f}")
    if not modulus_only:
        print(f"failure after gauge strain {failure:.5f} (stress {stress[last] / 1e6:.1f} MPa), "
              f"ratio {failure / expected_failure:.4f}")
    assert abs(modulus / expected_modulus - 1) < tolerance, f"modulus off by more than {tolerance:.0%}"
    # 100 snapshots to beyond failure: the last intact one lies within about 1.5 % below it.
    assert modulus_only or abs(failure / expected_failure - 1) < 0.03, "failure strain off by more than 3 %"
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
