#!/usr/bin/env python3
"""Density and shear growth of shoulders against linear theory with psi (docs/paper/README.md,
"Shoulders between the heat-mode line and the paper's line"), from a finished particle sweep
such as cases/paper/shoulder-lines.sweep.toml.

Per (r, phi), over the seeds of that grid point, at each tau of --tau: Gamma = phi/T_g, the
particles' density and shear enhancements (comparison.h5 /classification: S(k)/S_hom and S_T
over the modes 0 < |n| <= 2) as mean +- standard error, and the linear theory's (comparison.h5
/structure_factor/linear: the particles' tau = 0 values carried by exp(2 int lambda dC) along
the mean-field cooling, with psi(phi/T)). Then the Gamma at which each seed's density
enhancement peaks (after tau = 0.1) and that peak.

Usage: /usr/bin/python3 comparisons/report/shoulder_window_table.py SWEEP_OUT [--tau T ...]
"""
import argparse
import math
from collections import defaultdict
from pathlib import Path

import numpy as np

import freecool
from validation_table import interpolate_log, mean_se

DEFAULT_TAU = (0.3, 1.0, 3.0, 10.0, 100.0)
PEAK_AFTER_TAU = 0.1


def density_peak(tau, density, gamma):
    """(Gamma at the largest density enhancement after PEAK_AFTER_TAU, that enhancement); (nan,
    nan) when no sample lies after PEAK_AFTER_TAU."""
    tau, density, gamma = (np.asarray(x, float) for x in (tau, density, gamma))
    later = np.flatnonzero(tau > PEAK_AFTER_TAU)
    if later.size == 0:
        return math.nan, math.nan
    i = later[np.argmax(density[later])]
    return float(gamma[i]), float(density[i])


def point_measures(comparison, phi, taus):
    """Per tau: Gamma, particle and linear density and shear enhancements; and the peak."""
    c = comparison["classification"]
    linear = comparison["structure_factor"]["linear"]
    tau, temperature = np.asarray(c["tau"], float), np.asarray(c["granular_temperature"], float)
    gamma = abs(phi) / temperature
    at = {}
    for t in taus:
        at[t] = {"gamma": interpolate_log(tau, gamma, t) if phi != 0 else 0.0,
                 "density": interpolate_log(tau, c["density_enhancement"], t),
                 "shear": interpolate_log(tau, c["shear_enhancement"], t),
                 "density_linear": interpolate_log(linear["tau"], linear["density_enhancement"], t),
                 "shear_linear": interpolate_log(linear["tau"], linear["shear_enhancement"], t)}
    return {"at": at, "peak": density_peak(tau, c["density_enhancement"], gamma)}


def read_sweep(out, taus):
    """{(r, phi): [measures of each finished seed]}."""
    out = Path(out)
    points = freecool.read_result(out / "sweep.h5").points
    grid = defaultdict(list)
    for i, name in enumerate(points["name"]):
        path = out / "points" / name / "comparison.h5"
        if not points["finished"][i] or not path.exists():
            continue
        r, phi = float(points["restitution"][i]), float(points["phi"][i])
        grid[(r, phi)].append(point_measures(freecool.read_result(path), phi, taus))
    return grid


def text(values, digits=2):
    mean, se, n = mean_se(values)
    if n == 0:
        return "-"
    return ("%.*f" % (digits, mean)) + ("" if not np.isfinite(se) else " +- %.*f" % (digits, se))


def print_point(key, seeds, taus):
    r, phi = key
    print("r = %g, phi = %g (%d seeds)" % (r, phi, len(seeds)))
    print("  %-22s %s" % ("tau", "  ".join("%-15g" % t for t in taus)))
    for label, field in (("Gamma", "gamma"), ("density, particles", "density"),
                         ("density, linear", "density_linear"), ("shear, particles", "shear"),
                         ("shear, linear", "shear_linear")):
        print("  %-22s %s" % (label, "  ".join("%-15s" % text([s["at"][t][field] for s in seeds]) for t in taus)))
    if phi != 0:
        print("  density peak: at Gamma %s, enhancement %s" % (
            text([s["peak"][0] for s in seeds]), text([s["peak"][1] for s in seeds])))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("out", help="the sweep's output folder (holds sweep.h5 and points/)")
    parser.add_argument("--tau", type=float, nargs="+", default=list(DEFAULT_TAU))
    args = parser.parse_args(argv)
    grid = read_sweep(args.out, args.tau)
    if not grid:
        raise SystemExit("no finished points in %s" % args.out)
    for key in sorted(grid):
        print_point(key, grid[key], args.tau)


if __name__ == "__main__":
    main()
