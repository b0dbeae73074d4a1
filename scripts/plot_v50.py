#!/usr/bin/env python3
"""Plots of a `pdimpact v50` series: residual against impact velocity with the Lambert-Jonas fit,
P(perforation) against impact velocity with the probit fit and its 95 % band, the impactor's
velocity history per shot, a top-view damage map per shot and an energy balance per shot.

usage: plot_v50.py <v50 directory>
"""
import csv
import os
import sys

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

FT = 0.3048


def save(fig, directory, name):
    fig.tight_layout()
    fig.savefig(os.path.join(directory, name), dpi=120)
    plt.close(fig)


def read_key_values(path):
    with open(path) as f:
        return dict(line.split(": ", 1) for line in f.read().splitlines() if ": " in line)


def shot_history(directory, shot):
    """The shot's history.csv rows, or None where the shot left none."""
    path = os.path.join(directory, shot["directory"], "history.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return list(csv.DictReader(f))


def residual_plot(directory, shots, limit):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for outcome, marker in (("perforation", "o"), ("rebound", "s"), ("embedded", "^"),
                            ("missed", "x"), ("undecided", "+")):
        sel = [s for s in shots if s["outcome"] == outcome]
        if sel:
            ax.plot([float(s["impact_velocity_ft_s"]) for s in sel],
                    [float(s["residual_velocity_m_s"]) / FT for s in sel], marker, label=outcome)
    a, vbl = float(limit["lambert_jonas_a"]), float(limit["lambert_jonas_vbl_m_s"])
    speeds = np.array([float(s["impact_velocity_m_s"]) for s in shots])
    if limit.get("lambert_jonas") == "fitted" and a > 0:
        v = np.linspace(vbl, speeds.max() * 1.05, 200)
        ax.plot(v / FT, a * np.sqrt(np.maximum(v**2 - vbl**2, 0)) / FT, "k-",
                label=f"Lambert-Jonas, v_bl = {vbl / FT:.0f} ft/s")
    v50 = float(limit["v50_m_s"])
    if v50 > 0:
        ax.axvline(v50 / FT, color="tab:red", ls="--", label=f"V50 = {v50 / FT:.0f} ft/s")
    ax.axhline(0, color="gray", lw=0.5)
    ax.set_xlabel("impact velocity [ft/s]")
    ax.set_ylabel("residual velocity [ft/s] (< 0: rebound)")
    ax.legend(fontsize=8)
    save(fig, directory, "v50_residual.png")


def probit_plot(directory, shots, limit):
    """Outcomes (1 perforation, 0 rebound or embedded) and the fitted P(perforation) with band."""
    path = os.path.join(directory, "v50_probit.csv")
    if not os.path.exists(path):
        return
    with open(path) as f:
        curve = list(csv.DictReader(f))
    v = np.array([float(r["speed_m_s"]) for r in curve]) / FT
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.fill_between(v, [float(r["low"]) for r in curve], [float(r["high"]) for r in curve],
                    color="tab:blue", alpha=0.2, label="95 % band (profile likelihood)")
    ax.plot(v, [float(r["probability"]) for r in curve], "tab:blue", label="probit fit")
    for outcome, y, marker in (("perforation", 1, "o"), ("rebound", 0, "s"), ("embedded", 0, "^")):
        sel = [float(s["impact_velocity_ft_s"]) for s in shots if s["outcome"] == outcome]
        if sel:
            ax.plot(sel, [y] * len(sel), marker, mfc="none", label=outcome)
    v50 = float(limit["v50_m_s"]) / FT
    low, high = limit["v50_low_m_s"], limit["v50_high_m_s"]
    interval = ", ".join("unbounded" if x == "unbounded" else f"{float(x) / FT:.0f}"
                         for x in (low, high))
    ax.axvline(v50, color="tab:red", ls="--", label=f"V50 = {v50:.0f} ft/s [{interval}]")
    ax.set_xlabel("impact velocity [ft/s]")
    ax.set_ylabel("P(perforation)")
    ax.set_ylim(-0.05, 1.05)
    ax.legend(fontsize=8)
    save(fig, directory, "v50_probit.png")


def history_plot(directory, shots):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    for s in shots:
        rows = shot_history(directory, s)
        if rows is None:
            continue
        t = np.array([float(r["time_s"]) for r in rows])
        v = np.array([[float(r[f"impactor_v{c}_m_s"]) for c in "xyz"] for r in rows])
        axis = v[0] / np.linalg.norm(v[0])
        ax.plot(t * 1e6, v @ axis / FT, label=f"{float(s['impact_velocity_ft_s']):.0f} ft/s "
                f"({s['outcome']})")
    ax.set_xlabel("time [us]")
    ax.set_ylabel("impactor velocity along its axis [ft/s]")
    ax.legend(fontsize=7)
    save(fig, directory, "v50_velocity_histories.png")


def damage_maps(directory, shots):
    """Top views of the last snapshot: the largest damage through the thickness at each in-plane
    position; for laminates one panel per family (fibre, matrix, delamination), with the damage
    extents from the shot's summary in the title."""
    for s in shots:
        shot_dir = os.path.join(directory, s["directory"])
        snaps = sorted(f for f in os.listdir(shot_dir) if f.startswith("snapshot_"))
        if not snaps or not os.path.exists(os.path.join(shot_dir, "mesh.h5")):
            continue
        with h5py.File(os.path.join(shot_dir, "mesh.h5")) as m, \
                h5py.File(os.path.join(shot_dir, snaps[-1])) as f:
            if "damage" not in f:
                continue
            x = m["coordinates"][...]
            names = [n for n in ("fiber_damage", "matrix_damage", "delamination") if n in f]
            fields = {n: f[n][...] for n in (names or ["damage"])}
            held = (np.all(f["displacement"][...] == 0, axis=1)
                    if "displacement" in f else np.zeros(len(x), dtype=bool))
        keys = np.round(x[:, :2], 9)
        unique, inverse = np.unique(keys, axis=0, return_inverse=True)
        inverse = inverse.ravel()
        outside_clamp = ""
        if "delamination" in fields and held.any():
            # Columns whose nodes are all held (a clamp: displacement exactly 0) are left out.
            clamped = np.ones(len(unique), dtype=bool)
            np.logical_and.at(clamped, inverse, held)
            delaminated = np.zeros(len(unique), dtype=bool)
            np.logical_or.at(delaminated, inverse, fields["delamination"] > 0)
            cell = np.min(np.diff(np.unique(unique[:, 0]))) ** 2
            outside_clamp = (f", {np.count_nonzero(delaminated & ~clamped) * cell / 0.0254**2:.1f}"
                             " in² outside the clamp")
        fig, axes = plt.subplots(1, len(fields), figsize=(4.6 * len(fields), 4.4), squeeze=False)
        for ax, (name, d) in zip(axes[0], fields.items()):
            top = np.zeros(len(unique))
            np.maximum.at(top, inverse, d)
            sc = ax.scatter(unique[:, 0] / 0.0254, unique[:, 1] / 0.0254, c=top, s=3,
                            cmap="inferno", vmin=0, vmax=1, marker="s")
            fig.colorbar(sc, ax=ax, label=f"{name.replace('_', ' ')} (max through thickness)")
            ax.set_aspect("equal")
            ax.set_xlabel("x [in]")
            ax.set_ylabel("y [in]")
        title = f"{float(s['impact_velocity_ft_s']):.0f} ft/s: {s['outcome']}"
        summary_path = os.path.join(shot_dir, "summary.txt")
        if os.path.exists(summary_path):
            summary = read_key_values(summary_path)
            if "damage_extent_x_m" in summary:
                title += (f"; damage extent {float(summary['damage_extent_x_m']) / 0.0254:.1f} x "
                          f"{float(summary['damage_extent_y_m']) / 0.0254:.1f} in, delaminated "
                          f"(projected) {float(summary['projected_delaminated_area_m2']) / 0.0254**2:.1f} in²"
                          f"{outside_clamp}")
        fig.suptitle(title)
        save(fig, directory, f"damage_{s['directory']}.png")


def energy_plots(directory, shots):
    """Each shot's energies from history.csv: panel kinetic and strain, the rate term's viscous
    dissipation, what bond breakage dissipated (laminates), the impactor's kinetic, contact and
    short-range energies, and the rest of the impact energy: the integration's error (and, in
    histories without a breakage column, the breakage)."""
    parts = [("kinetic_energy_J", "panel kinetic"), ("strain_energy_J", "strain"),
             ("viscous_dissipation_J", "viscous (rate term)"),
             ("breakage_dissipation_J", "bond breakage (dissipated)"),
             ("impactor_kinetic_energy_J", "impactor kinetic"), ("contact_energy_J", "contact"),
             ("short_range_energy_J", "short-range")]
    for s in shots:
        rows = shot_history(directory, s)
        if rows is None:
            continue
        t = np.array([float(r["time_s"]) for r in rows]) * 1e6
        fig, ax = plt.subplots(figsize=(6.4, 4.5))
        total = np.zeros(len(t))
        for key, label in parts:
            if key in rows[0]:
                e = np.array([float(r[key]) for r in rows])
                total += e
                ax.plot(t, e, label=label)
        rest = ("rest: the integration's error" if "breakage_dissipation_J" in rows[0]
                else "rest: bond breakage (not counted) + error")
        ax.plot(t, total[0] - total, "k--", label=rest)
        ax.set_xlabel("time [us]")
        ax.set_ylabel("energy [J]")
        ax.set_title(f"{float(s['impact_velocity_ft_s']):.0f} ft/s ({s['outcome']}): energy balance",
                     fontsize=10)
        ax.legend(fontsize=7)
        save(fig, directory, f"energy_{s['directory']}.png")


def main():
    directory = sys.argv[1]
    with open(os.path.join(directory, "shots.csv")) as f:
        shots = list(csv.DictReader(f))
    limit = read_key_values(os.path.join(directory, "v50.txt"))
    residual_plot(directory, shots, limit)
    probit_plot(directory, shots, limit)
    history_plot(directory, shots)
    damage_maps(directory, shots)
    energy_plots(directory, shots)
    print(f"plots written to {directory}/")


if __name__ == "__main__":
    main()
