#!/usr/bin/env python3
"""Delamination growth in beam specimens against beam theory (xml/delamination/dcb.xml, enf.xml).

The deck is run through the CLI; the load P is the reaction of the loading set (history.csv),
the load-point displacement follows from the prescribed velocity and its ramp. The model's arm
is a stack of n node layers of spacing t (membranes at their centres), so its bending stiffness
per arm is EI = E11 b t^3 n (n^2 - 1) / 12 (b = width), i.e. E = E11 (n^2 - 1) / n^2 in the
closed forms (the discretisation's, not the delamination law's, error; 0.94 for n = 4).

  dcb: G = 12 P^2 a^2 / (E b^2 h^3) = P^2 a^2 / (b EI), h the arm thickness, with the crack
       length a from the compliance of beam theory, delta = 2 P a^3 / (3 EI) (delta the opening
       of the two arms; ASTM D5528 reduces tests the same way, with a from the compliance).
  enf: G = 9 P^2 a^2 / (16 E b^2 h^3) = 9 P^2 a^2 / (16 b^2 (12 EI / b)) with a from the
       compliance delta = (2 L^3 + 3 a^3) P / (96 EI_beam), EI_beam = 8 EI the bonded beam's
       (3-point bending over the span 2L, mid-span load P, deflection delta).

During growth (from the first broken pair beyond the insert, plus one window, to the end of the
run less one window) the energy release rate G from the load's running mean over one period of
the arm's first bending mode (the explicit dynamic run carries its vibration, and each failing
column of pairs rings it), the opening and beam theory must be G_c within 5 % on average over
the growth, with at least 5 spacings grown. Its range is printed: at the paper's grid the crack
advances a column or two at a time (3.6 to 7.2 mm at a = 50 to 70 mm), and at fixed opening
G = 9 EI delta^2 / (4 b a^4) drops by 4 da / a per jump, a sawtooth of about +-15 % that no
tolerance of 5 % per row can hold. A plot of P against delta with the closed-form curve, and of
G against the crack length, is written to the output directory.

What the grid needs (dcb.xml): the arms (0.0864 in) are thinner than the 0.141 in spacing, and
the cohesive zone of a slender DCB arm, (E11 G_Ic / N^2)^(1/4) h^(3/4) = 0.6 mm at N = 60 MPa,
is a sixth of a spacing: with the interface's own strength the tip's column of pairs, loaded
over dx^2 each, reaches N only far above the LEFM load (no growth up to 198 N = 12 G_Ic from the
compliance). The deck's mesh-size adjusted strength (Cohesive Zone Pairs 10: 6.8 MPa) starts
growth at 1.07 G_Ic. Before the layers' zero-energy modes were controlled
(solver/layer_fit.hpp) the arms kinked between the last cracked column and the first bonded one
and the cracked beam was 2.2 times as compliant as beam theory; now 1.67 (Williams' root-rotation
correction for this laminate gives about 1.5).

enf.xml (not in ctest, about 20 min at 1 thread): a beam 81 columns long, pressed on its middle
column, whose 7.5-spacing ligament holds the mode II zone at S = 40 MPa, sqrt(E11 h G_IIc) / S =
11 mm: initiation at 1.007 G_IIc, growth at 0.961 (0.953-0.971). (At S = 30 MPa, a zone reaching
the load point, 0.908; with a nose on two columns, which clamps the beam's turn at the load
point, 1.19; before the broken pairs' crack-face contact the arms fell through each other.)

usage: check_beam_delamination.py <pdimpact> <deck> <output directory> <dcb|enf> <G_c in-lbf/in^2>
       [--peak-only]   (print the peak loads only, raw and of the running mean, and the load at
                        initiation: for the smearing comparison, README "Lamina bond model")
       [--existing]    (analyse the output directory of an earlier run of the deck)
"""
import csv
import os
import re
import subprocess
import sys

import h5py
import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

INCH_LBF_PER_IN2 = 4.4482216152605 / 0.0254  # J/m^2
MSI = 6.894757293168361e9
E11 = 22.05 * MSI  # Table 1


def deck_value(text, name, unit):
    m = re.search(rf'name="{name}" type="string" value="([-0-9.e ]+) {unit}"', text)
    return [float(v) for v in m.group(1).split()]


def run(exe, deck, out, existing):
    if not existing:
        env = dict(os.environ, OMP_NUM_THREADS="2", OMP_PROC_BIND="spread", OMP_PLACES="threads")
        subprocess.run([exe, "run", deck, "--output", out], env=env, check=True,
                       stdout=subprocess.DEVNULL, timeout=3600)
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def geometry(out):
    x = h5py.File(os.path.join(out, "mesh.h5"))["coordinates"][...]
    xs, ys, zs = (np.unique(np.round(x[:, k], 9)) for k in range(3))
    dx = float(np.min(np.diff(xs)))
    t = float(np.min(np.diff(zs)))
    return dx, t, len(ys) * dx, len(zs), float(xs[-1] - xs[0] + dx)


def insert_length(out, dx):
    """The insert's length from the load line (the first column's centre): the last
    delaminated column's centre plus half a spacing."""
    f = h5py.File(os.path.join(out, "snapshot_00000000.h5"))
    x = h5py.File(os.path.join(out, "mesh.h5"))["coordinates"][...]
    cut = f["delamination"][...] > 0
    return float(np.max(x[cut, 0]) - np.min(x[:, 0]) + 0.5 * dx) if cut.any() else dx


def displacement(time, speed, ramp):
    return np.where(time < ramp, 0.5 * speed * time ** 2 / ramp, speed * (time - 0.5 * ramp))


def running_mean(values, width):
    width = max(1, int(width))
    kernel = np.ones(width) / width
    return np.convolve(values, kernel, mode="same")


def main():
    exe, deck, out, kind, g_c = sys.argv[1:6]
    peak_only = "--peak-only" in sys.argv[6:]
    expected = float(g_c) * INCH_LBF_PER_IN2
    text = open(deck).read()
    speed = abs(deck_value(text, "Velocity", "m/s")[2])
    ramp = deck_value(text, "Ramp Time", "ms")[0] * 1e-3
    h = run(exe, deck, out, "--existing" in sys.argv[6:])
    dx, t, b, layers, length = geometry(out)
    n = layers // 2  # node layers per arm
    ei = E11 * b * t ** 3 * n * (n * n - 1) / 12  # one arm [N m^2]
    time = h["time_s"]
    broken = h["broken_bonds"]
    if kind == "dcb":
        load = h["reaction_open_z_N"]
        delta = 2 * displacement(time, speed, ramp)  # the two arms' opening
    else:
        load = -h["reaction_press_z_N"]
        delta = displacement(time, speed, ramp)
    peak = float(np.max(load))
    print(f"{kind}: {layers} node layers (t = {t * 1e3:.4f} mm), width {b * 1e3:.2f} mm, "
          f"arm EI {ei:.4g} N m^2; peak load {peak:.3f} N at delta {delta[np.argmax(load)] * 1e3:.3f} mm")
    rho = 98.6 * 16.01846337  # Table 1: 98.6 lb/ft^3
    area = b * n * t
    a0 = insert_length(out, dx)

    def crack_length(p):  # from the compliance of beam theory
        safe = np.maximum(p, 1e-12)
        if kind == "dcb":  # delta = 2 P a^3 / (3 EI)
            return np.cbrt(3 * ei * delta / (2 * safe))
        # delta / P = (2 L^3 + 3 a^3) / (96 EI), EI of an arm; supports at the end columns'
        # centres: 2L = length - dx
        half_span = 0.5 * (length - dx)
        return np.cbrt(np.maximum((96 * ei * delta / safe - 2 * half_span ** 3) / 3, 0))

    def period(a):  # the first bending mode's period, the window of the running mean
        if kind == "dcb":  # an arm clamped at the crack tip, free at the load line
            arm = np.clip(a, a0, length)
            return 2 * np.pi / (1.875 ** 2 * np.sqrt(ei / (rho * area))) * arm ** 2
        omega = np.pi ** 2 * np.sqrt(8 * ei / (rho * 2 * area)) / (length - dx) ** 2
        return np.full(len(a), 2 * np.pi / omega)

    # The quasi-static load: the load's running mean over the first mode's period (the explicit
    # dynamic run carries the arms' vibration, and each pair column's failure rings them).
    step = float(np.median(np.diff(time)))
    smooth = load
    for _ in range(2):  # the window from the crack length of the previous pass
        windows = period(crack_length(smooth)) / step
        smooth = np.array([running_mean(load, windows[k])[k] for k in range(len(load))])
    a = crack_length(smooth)
    if kind == "dcb":
        g = smooth ** 2 * a ** 2 / (b * ei)  # = 12 P^2 a^2 / (E b^2 h^3)
    else:
        g = 9 * smooth ** 2 * a ** 2 / (16 * b * 12 * ei)  # = 9 P^2 a^2 / (16 E b^2 h^3)
    start = int(np.argmax(broken > broken[0]))  # first pair broken beyond the insert
    if peak_only:  # the vibration-free peak (the raw one rings with the arms)
        print(f"peak of the load's running mean {np.max(smooth):.3f} N; at initiation "
              f"{smooth[start]:.3f} N")
        return
    pairs_per_column = round(b / dx)
    grown = (broken[-1] - broken[0]) / pairs_per_column * dx
    # Growth rows: from initiation plus one window (the running mean's) to the end of the run
    # less one window.
    window = int(np.max(windows))
    rows = np.arange(start + window // 2, len(g) - window // 2)
    if kind == "enf":  # the closed form holds while the crack tip is short of the load point
        rows = rows[a[rows] < 0.5 * (length - dx) - dx]
    print(f"initiation (first pair broken beyond the insert): load {smooth[start]:.2f} N, "
          f"G / G_c {g[start] / expected:.4f}")
    assert broken[-1] > broken[0], "the delamination did not grow: extend the run"
    assert len(rows) > 5, "too few rows of growth"
    ratio = g[rows] / expected
    print(f"growth over {grown * 1e3:.1f} mm ({grown / dx:.1f} spacings) from pair breakage; "
          f"compliance crack length {a[rows[0]] * 1e3:.1f} to {a[rows[-1]] * 1e3:.1f} mm")
    print(f"G / G_c during growth ({len(rows)} rows, from the load's running mean over the first mode): "
          f"mean {np.mean(ratio):.4f}, min {np.min(ratio):.4f}, max {np.max(ratio):.4f}")

    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.2))
    left.plot(delta * 1e3, load, lw=0.5, color="0.6", label="pdimpact")
    left.plot(delta * 1e3, smooth, label="pdimpact, running mean")
    grid = np.linspace(max(delta[start], 1e-9), delta[-1], 100)
    if kind == "dcb":  # P^2 delta = (2/3) (G b)^(3/2) EI^(1/2) at G = G_c
        left.plot(grid * 1e3, np.sqrt((2.0 / 3.0) * (expected * b) ** 1.5 * np.sqrt(ei) / grid),
                  "k--", label="beam theory at G_Ic")
    else:  # at G = G_c: P = sqrt(192 b EI G_c / 9) / a, delta = (2 L^3 + 3 a^3) P / (96 EI)
        half_span = 0.5 * (length - dx)
        cracks = np.linspace(a0, half_span, 100)
        p_c = np.sqrt(192 * b * ei * expected / 9) / cracks
        left.plot((2 * half_span ** 3 + 3 * cracks ** 3) * p_c / (96 * ei) * 1e3, p_c, "k--",
                  label="beam theory at G_IIc, a0 to L")
    left.set_ylim(0, 1.6 * np.max(smooth))  # the raw load's ringing can dwarf the mean
    left.set_xlabel("load-point displacement δ [mm]")
    left.set_ylabel("load P [N]")
    left.legend(fontsize=8)
    left.set_title(os.path.basename(deck))
    right.plot(a[rows] * 1e3, g[rows], label="G from P (running mean), δ and beam theory")
    right.axhline(expected, color="k", ls="--", label="G_c (Table 1)")
    right.axhspan(0.95 * expected, 1.05 * expected, color="0.85")
    right.set_xlabel("crack length a from the compliance [mm]")
    right.set_ylabel("G [J/m²]")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"{kind}_growth.png"), dpi=120)
    assert grown >= 5 * dx, "the delamination grew less than 5 spacings: extend the run"
    assert abs(np.mean(ratio) - 1) < 0.05, "mean G during growth off G_c by more than 5 %"
    print("1 passed, 0 failed")


if __name__ == "__main__":
    main()
