#!/usr/bin/env python3
"""The phase diagram of a finished sweep as a table: per point the final persistent state, the
sequence of persistent states with the tau and Gamma = |phi|/T_g at which each began, and
Gamma at the end of the run (docs/paper/README.md).

Usage: /usr/bin/python3 comparisons/report/phase_diagram_table.py OUT/sweep.h5 [--markdown]
"""
import sys

import h5py
import numpy as np


def gamma_at(tau, temperature, phi, when):
    """|phi| / T_g at tau = when, T_g interpolated in log-log between samples."""
    if phi == 0.0:
        return 0.0
    positive = tau > 0
    if when <= tau[positive][0]:
        return abs(phi) / temperature[0]
    log_t = np.interp(np.log(when), np.log(tau[positive]), np.log(temperature[positive]))
    return abs(phi) / np.exp(log_t)


def rows(path):
    with h5py.File(path, "r") as sweep:
        points = sweep["points"]
        for i, name in enumerate(points["name"][()]):
            point = points[name.decode()]
            tau = point["tau"][()]
            temperature = point["granular_temperature"][()]
            phi = float(points["phi"][i])
            states = [s.decode() for s in point["sequence/state"][()]]
            starts = point["sequence/start_tau"][()]
            steps = ["%s (tau %.3g, Gamma %.2g)" % (s, t, gamma_at(tau, temperature, phi, t))
                     for s, t in zip(states, starts)]
            yield (float(points["restitution"][i]), phi, int(points["seed"][i]),
                   points["final_state"][i].decode(), " > ".join(steps), tau[-1],
                   gamma_at(tau, temperature, phi, tau[-1]))


def main(path, style=""):
    table = sorted(rows(path))
    if style == "--markdown":
        print("| r | phi | seed | final | sequence (tau, Gamma at its start) | tau reached | Gamma at the end |")
        print("|---|---|---|---|---|---|---|")
        for r, phi, seed, final, sequence, tau, gamma in table:
            print("| %g | %g | %d | %s | %s | %.0f | %.3g |" % (r, phi, seed, final, sequence, tau, gamma))
    else:
        for r, phi, seed, final, sequence, tau, gamma in table:
            print("%5.3g %8.1e %3d %s  tau %6.0f  Gamma %8.3g  %s" % (r, phi, seed, final, tau, gamma, sequence))


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(*sys.argv[1:])
