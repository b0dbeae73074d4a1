#!/usr/bin/python3
"""Where the contact's substeps (Solver/Contact Substeps) stay stable: a model, not a benchmark.

A free chain of N equal nodes joined by equal springs (the bonds, highest mode omega_b), every
node also on a spring of its own (the contact penalty, omega_c): one step is a half kick of the
bonds' force over dt, then n substeps of velocity Verlet with the springs alone, then the
other half kick (impulse multiple time stepping, as Simulation::step_with_contact_substeps).
With the step at the Safety Factor s of the bonds' bound (omega_b dt = 2 s), this prints for
each s and n the least omega_c dt at which the step's amplification matrix has an eigenvalue
beyond 1 (the resonance of impulse MTS), and the bound pdimpact enforces, 2.5 sqrt(1 - s^2).
Plain velocity Verlet (n = 1) is stable only while (omega_b dt)^2 + (omega_c dt)^2 <= 4.

usage: perf/contact_substep_stability.py
"""
import numpy as np

N = 40


def step_matrix(bonds, springs, dt, n):
    h = dt / n
    eye, zero = np.eye(N), np.zeros((N, N))

    def kick(k, t):
        return np.block([[eye, zero], [-k * t, eye]])

    drift = np.block([[eye, eye * h], [zero, eye]])
    inner = np.eye(2 * N)
    for _ in range(n):
        inner = kick(springs, h / 2) @ drift @ kick(springs, h / 2) @ inner
    return kick(bonds, dt / 2) @ inner @ kick(bonds, dt / 2)


def main():
    bonds = np.zeros((N, N))
    for i in range(N - 1):
        bonds[i, i] += 1
        bonds[i + 1, i + 1] += 1
        bonds[i, i + 1] -= 1
        bonds[i + 1, i] -= 1
    omega_b = np.sqrt(np.linalg.eigvalsh(bonds).max())
    print("safety s | n = 1 | n = 2 | n = 3 | n = 4 | enforced 2.5 sqrt(1 - s^2)")
    for s in (0.5, 0.6, 0.7, 0.8, 0.85, 0.9):
        dt = 2 * s / omega_b
        limits = []
        for n in (1, 2, 3, 4):
            limit = float("nan")
            for wc_dt in np.arange(0.05, 3.0, 0.05):
                springs = np.eye(N) * (wc_dt / dt) ** 2
                if np.abs(np.linalg.eigvals(step_matrix(bonds, springs, dt, n))).max() > 1 + 1e-9:
                    limit = wc_dt
                    break
            limits.append(limit)
        print(f"{s:.2f} | " + " | ".join(f"{v:.2f}" for v in limits) +
              f" | {2.5 * np.sqrt(1 - s * s):.2f}")


if __name__ == "__main__":
    main()
