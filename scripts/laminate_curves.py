#!/usr/bin/python3
"""The reference paper's Fig. 5 for pdimpact's lamina model: runs the shipped coupon decks and
writes the stress-strain plots as PNG, with their figures; with --check it also asserts them
(the regression tests use this).

  off-axis: xml/coupons/off_axis_30.xml, a 30-degree off-axis tension coupon. Gauge strain from
      the mean x-displacement of the nodes within dx/2 of x = -L/4 and +L/4, stress from the held
      grip's reaction over width x thickness. Plotted against the linear CLT line
      sigma = E_x(30) eps, 1/E_x = c^4/E11 + (1/G12 - 2 nu12/E11) s^2 c^2 + s^4/E22 from Table 1.
      Checks: the initial slope (below 15 % of the failure strain) within 5 % of E_x(30); the
      curve bends over, the secant modulus at the last intact snapshot at least 5 % below the
      initial slope (matrix softening C_m0 / (1 + eps / eps_0); none would leave it linear);
      failure inside the gauge length.
  rates: xml/coupons/rate_100_per_s.xml and rate_1000_per_s.xml, a 0-degree strip on a
      homogeneous uniaxial velocity field at 100/s and 1000/s. The rate term gives the viscous
      stress tau C eps-dot, so the two curves differ at equal strain by E tau (1000 - 100)/s, E
      the strip's own modulus (the slope at 100/s, which the viscous term shares bond by bond).
      Check: the mean shift over strains 0.2-1 % within 3 % of that.

usage: laminate_curves.py <pdimpact> <off-axis|rates> <output directory> [--check]
"""
import csv
import math
import os
import re
import subprocess
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

MSI = 6.894757293168361e9
KSI = MSI / 1000  # stresses in ksi beside moduli in Msi, as the paper's Table 1
INCH = 0.0254
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(exe, deck, out):
    env = dict(os.environ, OMP_NUM_THREADS="2", OMP_PROC_BIND="spread", OMP_PLACES="threads")
    subprocess.run([exe, "run", deck, "--output", out], env=env, check=True,
                   stdout=subprocess.DEVNULL, timeout=900)


def history(out):
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def deck_length(deck, name):
    """A length parameter of the deck's region, in m (the decks give it in inches)."""
    text = open(deck).read()
    return float(re.search(rf'name="{name}" type="string" value="([0-9.]+) in"', text).group(1)) * INCH


def thickness(deck):
    text = open(deck).read()
    plies = re.search(r'name="Layup" type="string" value="\[[-0-9]+\](\d+)"', text).group(1)
    ply = float(re.search(r'name="Ply Thickness" type="string" value="([0-9.]+) in"', text).group(1))
    return int(plies) * ply * INCH


def off_axis_modulus(angle_deg):
    e11, e22, g12, nu12 = 22.05 * MSI, 1.355 * MSI, 0.68 * MSI, 0.356  # Table 1
    c, s = math.cos(math.radians(angle_deg)), math.sin(math.radians(angle_deg))
    return 1 / (c**4 / e11 + (1 / g12 - 2 * nu12 / e11) * s * s * c * c + s**4 / e22)


def off_axis(exe, out, check):
    deck = os.path.join(ROOT, "xml", "coupons", "off_axis_30.xml")
    run(exe, deck, out)
    x = h5py.File(os.path.join(out, "mesh.h5"))["coordinates"][...]
    length, width = deck_length(deck, "Length"), deck_length(deck, "Width")
    dx = deck_length(deck, "Grid Spacing")
    area = width * thickness(deck)
    sections = [np.abs(x[:, 0] - target) < 0.5 * dx for target in (-length / 4, length / 4)]
    gauge = x[sections[1], 0].mean() - x[sections[0], 0].mean()
    h = history(out)
    strain, stress, intact, first_damage = [], [], [], None
    for name in sorted(f for f in os.listdir(out) if f.startswith("snapshot_")):
        with h5py.File(os.path.join(out, name)) as f:
            u, damage, step = f["displacement"][...], f["damage"][...], int(f.attrs["step"])
        row = int(np.argmin(np.abs(h["step"] - step)))
        strain.append((u[sections[1], 0].mean() - u[sections[0], 0].mean()) / gauge)
        stress.append(-h["reaction_hold_x_N"][row] / area)
        intact.append(damage.max() == 0)
        if first_damage is None and damage.max() > 0:
            first_damage = x[int(np.argmax(damage)), 0]
    strain, stress, intact = np.array(strain), np.array(stress), np.array(intact)
    last = int(np.nonzero(intact)[0][-1])
    fit = intact & (strain > 0.02 * strain[last]) & (strain < 0.15 * strain[last])
    initial = np.polyfit(strain[fit], stress[fit], 1)[0]
    secant = stress[last] / strain[last]
    clt = off_axis_modulus(30)
    print(f"off-axis 30: initial slope {initial / MSI:.3f} Msi, CLT E_x(30) {clt / MSI:.3f} Msi, "
          f"ratio {initial / clt:.4f}")
    print(f"  failure after strain {strain[last]:.5f}, stress {stress[last] / KSI:.1f} ksi; "
          f"secant {secant / MSI:.3f} Msi = {secant / initial:.3f} of the initial slope; "
          f"first damage at x = {first_damage / INCH:.2f} in")

    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(100 * strain[: last + 2], stress[: last + 2] / KSI, "o-", ms=3, label="pdimpact")
    line = np.array([0, strain[last] * 1.1])
    ax.plot(100 * line, clt * line / KSI, "k--", label=f"linear CLT, E_x = {clt / MSI:.2f} Msi")
    ax.set_xlabel("strain [%]")
    ax.set_ylabel("stress [ksi]")
    ax.set_title("30° off-axis tension, IM7/8552")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "off_axis_30.png"), dpi=120)
    if check:
        assert abs(initial / clt - 1) < 0.05, "initial slope off CLT by more than 5 %"
        assert secant / initial < 0.95, "the curve does not bend over before failure"
        assert abs(first_damage) < length / 2 - 0.8 * INCH, "failure outside the gauge length"


def rates(exe, out, check):
    curves = {}
    for rate in (100, 1000):
        deck = os.path.join(ROOT, "xml", "coupons", f"rate_{rate}_per_s.xml")
        sub = os.path.join(out, f"rate_{rate}")
        run(exe, deck, sub)
        area = deck_length(deck, "Width") * thickness(deck)
        tau = float(re.search(r'name="Rate Time" type="string" value="([0-9.]+) us"',
                              open(deck).read()).group(1)) * 1e-6
        h = history(sub)
        curves[rate] = (rate * h["time_s"], h["reaction_pull_x_N"] / area)
    (e1, s1), (e2, s2) = curves[100], curves[1000]
    low = (e1 > 0.002) & (e1 < 0.006)
    modulus = np.polyfit(e1[low], s1[low], 1)[0]
    grid = np.linspace(0.002, 0.01, 17)
    shift = float(np.mean(np.interp(grid, e2, s2) - np.interp(grid, e1, s1)))
    predicted = modulus * tau * (1000 - 100)
    print(f"rates: strip modulus {modulus / MSI:.3f} Msi ({modulus / (22.05 * MSI):.4f} of E11); "
          f"shift 1000/s - 100/s {shift / KSI:.3f} ksi, predicted E tau (900/s) "
          f"{predicted / KSI:.3f} ksi, ratio {shift / predicted:.4f}")

    fig, ax = plt.subplots(figsize=(6, 4.5))
    for rate, (e, s) in curves.items():
        ax.plot(100 * e, s / KSI, label=f"{rate}/s")
    ax.plot(100 * grid, (np.interp(grid, e1, s1) + predicted) / KSI, "k:",
            label="100/s + E τ (900/s), predicted")
    ax.set_xlabel("strain [%]")
    ax.set_ylabel("stress [ksi]")
    ax.set_title(f"0° strip at two strain rates (τ = {tau * 1e6:g} µs)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "strain_rates.png"), dpi=120)
    if check:
        assert abs(shift / predicted - 1) < 0.03, "rate shift off the prediction by more than 3 %"


def main():
    exe, which, out = sys.argv[1:4]
    check = "--check" in sys.argv[4:]
    os.makedirs(out, exist_ok=True)
    {"off-axis": off_axis, "rates": rates}[which](exe, out, check)
    if check:
        print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
