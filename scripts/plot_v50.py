#!/usr/bin/python3
"""Plots of a `pdimpact v50` series or of one run (`pdimpact plot DIR` calls this).

A series (DIR holds shots.csv): residual against impact velocity with the Lambert-Jonas fit,
P(perforation) against impact velocity with the probit fit and its 95 % band, the impactor's
velocity history of every shot, a top-view damage map and an energy balance per shot.
One run (DIR holds summary.txt and history.csv): its energy balance (energy.png), the
impactor's velocity history (velocity_history.png) and the damage map (damage.png).

Lengths, areas and speeds are in the deck's unit system: US (in, in², ft/s) when the deck's
Grid Spacing is in inches or feet, else SI (mm, cm², m/s); --units us or si overrides it.
Every figure is titled with the deck's file name and Title.

usage: plot_v50.py DIR [--units us|si]
"""
import argparse
import csv
import os
import re
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


class Units:
    """The unit system of the plots: names and sizes in SI of a length, an area and a speed."""

    def __init__(self, system):
        us = system == "us"
        self.length, self.length_m = ("in", 0.0254) if us else ("mm", 1e-3)
        self.area, self.area_m2 = ("in²", 0.0254**2) if us else ("cm²", 1e-4)
        self.speed, self.speed_m_s = ("ft/s", 0.3048) if us else ("m/s", 1.0)


def deck_units(run_dir):
    """'us' when the deck as run gives its Grid Spacing in in or ft, else 'si'."""
    path = os.path.join(run_dir, "deck_as_run.xml")
    if os.path.exists(path):
        with open(path) as f:
            found = re.search(r'name="Grid Spacing"[^>]*value="[^"]*?(in|ft)"', f.read())
        if found:
            return "us"
    return "si"


def deck_title(run_dir):
    """'<deck file>: <Title>' from the run's summary.txt, or '' without one."""
    path = os.path.join(run_dir, "summary.txt")
    if not os.path.exists(path):
        return ""
    summary = read_key_values(path)
    deck = os.path.basename(summary.get("deck", "").split(" (")[0])
    return f"{deck}: {summary.get('title', '')}".strip(": ")


def save(fig, directory, name, title):
    if title:
        fig.suptitle(title, fontsize=9, y=1.0)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, name), dpi=120, bbox_inches="tight")
    plt.close(fig)


def read_key_values(path):
    with open(path) as f:
        return dict(line.split(": ", 1) for line in f.read().splitlines() if ": " in line)


def speed(shot, key, u):
    return float(shot[key]) / u.speed_m_s


def residual_plot(directory, shots, limit, u, title):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for outcome, marker in (("perforation", "o"), ("rebound", "s"), ("embedded", "^"),
                            ("missed", "x"), ("undecided", "+")):
        sel = [s for s in shots if s["outcome"] == outcome]
        if sel:
            ax.plot([speed(s, "impact_velocity_m_s", u) for s in sel],
                    [speed(s, "residual_velocity_m_s", u) for s in sel], marker, label=outcome)
    a, vbl = float(limit["lambert_jonas_a"]), float(limit["lambert_jonas_vbl_m_s"])
    speeds = np.array([float(s["impact_velocity_m_s"]) for s in shots])
    if limit.get("lambert_jonas") == "fitted" and a > 0:
        v = np.linspace(vbl, speeds.max() * 1.05, 200)
        ax.plot(v / u.speed_m_s, a * np.sqrt(np.maximum(v**2 - vbl**2, 0)) / u.speed_m_s, "k-",
                label=f"Lambert-Jonas, v_bl = {vbl / u.speed_m_s:.0f} {u.speed}")
    v50 = float(limit["v50_m_s"])
    if v50 > 0:
        ax.axvline(v50 / u.speed_m_s, color="tab:red", ls="--",
                   label=f"V50 = {v50 / u.speed_m_s:.0f} {u.speed}")
    ax.axhline(0, color="gray", lw=0.5)
    ax.set_xlabel(f"impact velocity [{u.speed}]")
    ax.set_ylabel(f"residual velocity [{u.speed}] (< 0: rebound)")
    ax.legend(fontsize=8)
    save(fig, directory, "v50_residual.png", title)


def probit_plot(directory, shots, limit, u, title):
    """Outcomes (1 perforation, 0 rebound or embedded) and the fitted P(perforation) with band."""
    path = os.path.join(directory, "v50_probit.csv")
    if not os.path.exists(path):
        return
    with open(path) as f:
        curve = list(csv.DictReader(f))
    v = np.array([float(r["speed_m_s"]) for r in curve]) / u.speed_m_s
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.fill_between(v, [float(r["low"]) for r in curve], [float(r["high"]) for r in curve],
                    color="tab:blue", alpha=0.2, label="95 % band (profile likelihood)")
    ax.plot(v, [float(r["probability"]) for r in curve], "tab:blue", label="probit fit")
    for outcome, y, marker in (("perforation", 1, "o"), ("rebound", 0, "s"), ("embedded", 0, "^")):
        sel = [speed(s, "impact_velocity_m_s", u) for s in shots if s["outcome"] == outcome]
        if sel:
            ax.plot(sel, [y] * len(sel), marker, mfc="none", label=outcome)
    v50 = float(limit["v50_m_s"]) / u.speed_m_s
    low, high = limit["v50_low_m_s"], limit["v50_high_m_s"]
    interval = ", ".join("unbounded" if x == "unbounded" else f"{float(x) / u.speed_m_s:.0f}"
                         for x in (low, high))
    ax.axvline(v50, color="tab:red", ls="--", label=f"V50 = {v50:.0f} {u.speed} [{interval}]")
    ax.set_xlabel(f"impact velocity [{u.speed}]")
    ax.set_ylabel("P(perforation)")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(fontsize=8)
    save(fig, directory, "v50_probit.png", title)


def history_plot(directory, runs, u, title, name):
    """The impactor's velocity along its initial flight direction, one curve per run."""
    fig, ax = plt.subplots(figsize=(6, 4.5))
    drawn = False
    for run_dir, label in runs:
        rows = read_history(run_dir)
        if rows is None or "impactor_vx_m_s" not in rows[0]:
            continue
        t = np.array([float(r["time_s"]) for r in rows])
        v = np.array([[float(r[f"impactor_v{c}_m_s"]) for c in "xyz"] for r in rows])
        axis = v[0] / np.linalg.norm(v[0])
        ax.plot(t * 1e6, v @ axis / u.speed_m_s, label=label)
        drawn = True
    if not drawn:
        plt.close(fig)
        return
    ax.set_xlabel("time [us]")
    ax.set_ylabel(f"impactor velocity along its axis [{u.speed}]")
    ax.legend(fontsize=7)
    save(fig, directory, name, title)


def damage_map(run_dir, out_dir, name, label, u, title):
    """Top view of the last snapshot: the largest damage through the thickness at each in-plane
    position; for laminates one panel per family (fibre, matrix, delamination, and a hat
    stringer's disbond), with the damage extents from the run's summary in the title."""
    snaps = sorted(f for f in os.listdir(run_dir) if f.startswith("snapshot_"))
    if not snaps or not os.path.exists(os.path.join(run_dir, "mesh.h5")):
        return
    with h5py.File(os.path.join(run_dir, "mesh.h5")) as m, \
            h5py.File(os.path.join(run_dir, snaps[-1])) as f:
        if "damage" not in f:
            return
        x = m["coordinates"][...]
        names = [n for n in ("fiber_damage", "matrix_damage", "delamination", "disbond")
                 if n in f]
        fields = {n: f[n][...] for n in (names or ["damage"])}
        held = (np.all(f["displacement"][...] == 0, axis=1)
                if "displacement" in f else np.zeros(len(x), dtype=bool))
    keys = np.round(x[:, :2], 9)
    unique, inverse = np.unique(keys, axis=0, return_inverse=True)
    inverse = inverse.ravel()
    outside_clamp = ""
    if "delamination" in fields and held.any():
        # Columns as the summary's projected area counts them: cells of the lattice spacing
        # centred on the lattice of the lowest node in x and in y (a stringer's nodes off the
        # skin's lattice fall into the skin's cells). The spacing is any position's distance
        # to its nearest neighbour (also on a lattice turned about z, whose x values
        # interleave).
        spacing = np.min(np.hypot(*(unique[1:] - unique[0]).T))
        origin = np.min(x[:, :2], axis=0) - 0.5 * spacing
        cells = np.floor((x[:, :2] - origin) / spacing)
        _, column = np.unique(cells, axis=0, return_inverse=True)
        column = column.ravel()
        # Columns whose nodes are all held (a clamp: displacement exactly 0) are left out.
        clamped = np.ones(column.max() + 1, dtype=bool)
        np.logical_and.at(clamped, column, held)
        delaminated = np.zeros(column.max() + 1, dtype=bool)
        np.logical_or.at(delaminated, column, fields["delamination"] > 0)
        area = np.count_nonzero(delaminated & ~clamped) * spacing ** 2
        outside_clamp = f", {area / u.area_m2:.1f} {u.area} outside the clamp"
    fig, axes = plt.subplots(1, len(fields), figsize=(4.6 * len(fields), 4.4), squeeze=False)
    for ax, (field, d) in zip(axes[0], fields.items()):
        top = np.zeros(len(unique))
        np.maximum.at(top, inverse, d)
        sc = ax.scatter(unique[:, 0] / u.length_m, unique[:, 1] / u.length_m, c=top, s=3,
                        cmap="inferno", vmin=0, vmax=1, marker="s")
        fig.colorbar(sc, ax=ax, label=f"{field.replace('_', ' ')} (max through thickness)")
        ax.set_aspect("equal")
        ax.set_xlabel(f"x [{u.length}]")
        ax.set_ylabel(f"y [{u.length}]")
    heading = label
    summary_path = os.path.join(run_dir, "summary.txt")
    if os.path.exists(summary_path):
        summary = read_key_values(summary_path)
        if "damage_extent_x_m" in summary:
            heading += (f"; damage extent {float(summary['damage_extent_x_m']) / u.length_m:.1f}"
                        f" x {float(summary['damage_extent_y_m']) / u.length_m:.1f} {u.length},"
                        " delaminated (projected) "
                        f"{float(summary['projected_delaminated_area_m2']) / u.area_m2:.1f}"
                        f" {u.area}{outside_clamp}")
        kinds = [("fiber_damage_extent", "fibre"), ("delamination_extent", "delamination"),
                 ("disbond_extent", "disbond")]
        extents = [f"{kind} {float(summary[key + '_x_m']) / u.length_m:.1f}"
                   f" x {float(summary[key + '_y_m']) / u.length_m:.1f}"
                   for key, kind in kinds if key + "_x_m" in summary]
        if extents:
            heading += f"\nextents (x by y, {u.length}): " + ", ".join(extents)
    save(fig, out_dir, name, f"{title}\n{heading}" if title else heading)


def energy_plot(run_dir, out_dir, name, label, title):
    """A run's energies from history.csv: panel kinetic and strain, the rate term's viscous
    dissipation, what bond breakage dissipated (laminates), the impactor's kinetic, contact and
    short-range energies, and the rest of the initial energy: the integration's error (and, in
    histories without a breakage column, the breakage)."""
    rows = read_history(run_dir)
    if rows is None:
        return
    impactor = "impactor_kinetic_energy_J" in rows[0]
    parts = [("kinetic_energy_J", "panel kinetic" if impactor else "kinetic"),
             ("strain_energy_J", "strain"), ("viscous_dissipation_J", "viscous (rate term)"),
             ("breakage_dissipation_J", "bond breakage (dissipated)"),
             ("impactor_kinetic_energy_J", "impactor kinetic"), ("contact_energy_J", "contact"),
             ("short_range_energy_J", "short-range")]
    t = np.array([float(r["time_s"]) for r in rows]) * 1e6
    fig, ax = plt.subplots(figsize=(6.4, 4.5))
    total = np.zeros(len(t))
    for key, part in parts:
        if key in rows[0]:
            e = np.array([float(r[key]) for r in rows])
            total += e
            ax.plot(t, e, label=part)
    rest = ("rest: the integration's error" if "breakage_dissipation_J" in rows[0]
            else "rest: bond breakage (not counted) + error")
    ax.plot(t, total[0] - total, "k--", label=rest)
    ax.set_xlabel("time [us]")
    ax.set_ylabel("energy [J]")
    ax.set_title(f"{label}: energy balance", fontsize=10)
    ax.legend(fontsize=7)
    save(fig, out_dir, name, title)


def read_history(run_dir):
    """A run's history.csv rows, or None where it left none."""
    path = os.path.join(run_dir, "history.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return list(csv.DictReader(f))


def plot_series(directory, u):
    with open(os.path.join(directory, "shots.csv")) as f:
        shots = list(csv.DictReader(f))
    limit = read_key_values(os.path.join(directory, "v50.txt"))
    shot_dirs = [os.path.join(directory, s["directory"]) for s in shots]
    title = next((deck_title(d) for d in shot_dirs if deck_title(d)), "")
    labels = [f"{speed(s, 'impact_velocity_m_s', u):.0f} {u.speed} ({s['outcome']})"
              for s in shots]
    residual_plot(directory, shots, limit, u, title)
    probit_plot(directory, shots, limit, u, title)
    history_plot(directory, list(zip(shot_dirs, labels)), u, title,
                 "v50_velocity_histories.png")
    for s, run_dir, label in zip(shots, shot_dirs, labels):
        if os.path.isdir(run_dir):
            damage_map(run_dir, directory, f"damage_{s['directory']}.png", label, u, title)
            energy_plot(run_dir, directory, f"energy_{s['directory']}.png", label, title)


def plot_run(directory, u):
    title = deck_title(directory)
    summary = read_key_values(os.path.join(directory, "summary.txt"))
    label = "the run"
    if "outcome" in summary:
        label = (f"{float(summary['impact_velocity_m_s']) / u.speed_m_s:.0f} {u.speed} "
                 f"({summary['outcome']})")
    history_plot(directory, [(directory, label)], u, title, "velocity_history.png")
    damage_map(directory, directory, "damage.png", label, u, title)
    energy_plot(directory, directory, "energy.png", label, title)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("directory")
    parser.add_argument("--units", choices=("us", "si"), default=None)
    args = parser.parse_args()
    directory = args.directory
    series = os.path.exists(os.path.join(directory, "shots.csv"))
    if not series and not os.path.exists(os.path.join(directory, "summary.txt")):
        sys.exit(f"error: {directory} holds neither a series (shots.csv) nor a finished run "
                 "(summary.txt)")
    if args.units is None:
        first = directory
        if series:
            shot_dirs = sorted(d for d in os.listdir(directory) if d.startswith("shot_"))
            first = os.path.join(directory, shot_dirs[0]) if shot_dirs else directory
        args.units = deck_units(first)
    u = Units(args.units)
    (plot_series if series else plot_run)(directory, u)
    print(f"plots written to {directory}/ (units: {u.length}, {u.area}, {u.speed})")


if __name__ == "__main__":
    main()
