#!/usr/bin/python3
"""How far the phase boundaries of a finished sweep move when the classification criteria
change: the sweep is collected again (`freecool sweep SWEEP --out OUT --collect --result
WORK/<variant>/sweep.h5 <criteria>`, which decides every point's states again from the spectra
its comparison.h5 stores and leaves OUT as it is) with the cluster and shear thresholds at
0.5x and 2x (each alone and both), the band threshold at 0.5x and 2x, the modes 2 -> 3, 4 and
the persistence at 0.5x and 2x, and each grid's states are held against those of the default
criteria.

Boundary shift of a variant, in grid steps: for every grid point whose state differs from the
reference, the distance (Chebyshev, in steps along the r and phi axes, within the same values
of the other axes) to the nearest grid point that has that state in the reference; the largest
such distance. 0: nothing changed; 1: every change sits next to a reference region of its new
state (a boundary moved by at most one step); "new" when the reference has that state nowhere.
Grid points without a state on either side ("none": unfinished, not yet persisted, or the T_g
line not reached) are counted apart. Reported for the final persistent state and for the state
at each temperature line, with the four states and again with CL and SB as one class (the band
criterion splits density structure; the other boundaries are the paper's).

System size: when the sweep has more than one particle count (an N axis, e.g.
cases/paper/phase-diagram-size.sweep.toml), the states of each larger N under the default
criteria are also held against those of the smallest N at the same (r, phi) and other axes.

Usage: PYTHON classification_robustness.py SWEEP.toml OUT WORK [--quick]
Writes WORK/robustness.txt (the table it prints) and WORK/<variant>/sweep.h5. The freecool
binary: $FREECOOL_BINARY, `freecool` on PATH, or the source checkout's build.
"""
import math
import os
import subprocess
import sys

import freecool
import numpy as np
from freecool.runner import find_binary

DEFAULTS = {"cluster-threshold": 4.0, "shear-threshold": 4.0, "band-threshold": 10.0, "modes": 2, "persistence": 0.25}
VARIANTS = [
    ("cluster x0.5", {"cluster-threshold": 2.0}), ("cluster x2", {"cluster-threshold": 8.0}),
    ("shear x0.5", {"shear-threshold": 2.0}), ("shear x2", {"shear-threshold": 8.0}),
    ("both x0.5", {"cluster-threshold": 2.0, "shear-threshold": 2.0}),
    ("both x2", {"cluster-threshold": 8.0, "shear-threshold": 8.0}),
    ("band x0.5", {"band-threshold": 5.0}), ("band x2", {"band-threshold": 20.0}),
    ("modes 3", {"modes": 3}), ("modes 4", {"modes": 4}),
    ("persistence x0.5", {"persistence": 0.125}), ("persistence x2", {"persistence": 0.5}),
]


def grid_coordinates(grid):
    """Per grid point: (the values of the axes other than r and phi, r index, phi index)."""
    r, phi = np.asarray(grid["restitution"]), np.asarray(grid["phi"])
    others = list(zip(*(np.asarray(grid[name]) for name in ("dimension", "particles", "packing_fraction", "width"))))
    r_steps, phi_steps = np.unique(r), np.unique(phi)
    return [(o, int(np.searchsorted(r_steps, a)), int(np.searchsorted(phi_steps, b))) for o, a, b in zip(others, r, phi)]


def boundary_shift(reference, variant, coordinates):
    """(changed, unclassified, shift) of a variant's states against the reference's, one label
    per grid point each ("none" for no state); shift in grid steps, math.inf for "new"."""
    changed = unclassified = 0
    shift = 0.0
    for g, (before, after) in enumerate(zip(reference, variant)):
        if before == after:
            continue
        if before == "none" or after == "none":
            unclassified += 1
            continue
        changed += 1
        slice_, i, j = coordinates[g]
        distances = [max(abs(i - k), abs(j - m)) for h, (other, k, m) in enumerate(coordinates)
                     if other == slice_ and reference[h] == after]
        shift = max(shift, min(distances) if distances else math.inf)
    return changed, unclassified, shift


def size_pairs(grid):
    """For each particle count above the smallest: (N, indices of its grid points, indices of
    the smallest N's grid points at the same other values), matched point by point."""
    particles = np.asarray(grid["particles"])
    sizes = sorted(set(particles.tolist()))
    names = ("dimension", "packing_fraction", "width", "restitution", "phi")
    key = [tuple(np.asarray(grid[n])[g] for n in names) for g in range(len(particles))]
    smallest = {key[g]: g for g in range(len(particles)) if particles[g] == sizes[0]}
    pairs = []
    for n in sizes[1:]:
        mine = [g for g in range(len(particles)) if particles[g] == n and key[g] in smallest]
        pairs.append((int(n), mine, [smallest[key[g]] for g in mine]))
    return int(sizes[0]), pairs


def size_table(grid, coordinates, reference):
    """Lines holding each larger N's states against the smallest N's (default criteria)."""
    smallest, pairs = size_pairs(grid)
    lines = []
    for n, mine, theirs in pairs:
        sub = [coordinates[g] for g in theirs]
        for title, states in (("states HC, SS, CL, SB", reference), ("CL and SB as one class", merged(reference))):
            cells = []
            for view in states:
                labels = states[view]
                cells.append(cell_text(*boundary_shift([labels[g] for g in theirs], [labels[g] for g in mine], sub)))
            lines.append("N %d -> %d, %-24s %s" % (smallest, n, title + ":", "  ".join(cells)))
    return lines


def grid_states(sweep_file):
    """The grid's most probable final state and its most probable state at each temperature line."""
    sweep = freecool.read_result(sweep_file)
    grid = sweep["grid"]
    states = {"final": [str(s) for s in grid["most_probable_state"]]}
    for line, temperature in enumerate(np.asarray(sweep["lines/temperatures"])):
        states["T_g < %.3g" % temperature] = [str(s) for s in grid["at_temperature/%02d" % line]["most_probable_state"]]
    return grid_coordinates(grid), states, grid


def collect(sweep, out, work, name, criteria, quick):
    result = os.path.join(work, name.replace(" ", "_"), "sweep.h5")
    command = [find_binary(), "sweep", sweep, "--out", out, "--collect", "--no-draw", "--result", result]
    command += ["--quick"] if quick else []
    for option, value in {**DEFAULTS, **criteria}.items():
        command += ["--" + option, str(value)]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit("%s failed (status %d):\n%s" % (" ".join(command), done.returncode, done.stdout + done.stderr))
    return result


def merged(states):
    """CL and SB as one class, density structure: the band criterion splits it, the boundaries
    between structure, shear and homogeneous cooling are the paper's."""
    return {view: ["CL/SB" if s in ("CL", "SB") else s for s in labels] for view, labels in states.items()}


def table(reference, variants, coordinates):
    lines = ["%-18s %s" % ("variant", "  ".join("%-16s" % view for view in reference))]
    for name, states in variants:
        cells = []
        for view in reference:
            cells.append(cell_text(*boundary_shift(reference[view], states[view], coordinates)))
        lines.append("%-18s %s" % (name, "  ".join(cells)))
    return lines


def cell_text(changed, unclassified, shift):
    """One table cell: "changed / shift", with " +n" for n grid points that gained or lost a state."""
    return "%-16s" % ("%d / %s%s" % (changed, text_of_shift(shift), " +%d" % unclassified if unclassified else ""))


def text_of_shift(shift):
    return "new" if math.isinf(shift) else "%d" % shift


def main(sweep, out, work, quick=False):
    os.makedirs(work, exist_ok=True)
    coordinates, reference, grid = grid_states(collect(sweep, out, work, "reference", {}, quick))
    variants = [(name, grid_states(collect(sweep, out, work, name, criteria, quick))[1]) for name, criteria in VARIANTS]
    lines = ["criteria against the defaults (%s); per view: changed grid points / boundary shift in grid steps "
             "(+n: n grid points gained or lost a state)" % ", ".join("--%s %s" % kv for kv in DEFAULTS.items()),
             "states HC, SS, CL, SB:"]
    lines += table(reference, variants, coordinates)
    lines += ["", "CL and SB as one class (density structure):"]
    lines += table(merged(reference), [(name, merged(states)) for name, states in variants], coordinates)
    if len(set(np.asarray(grid["particles"]).tolist())) > 1:
        lines += ["", "system size, default criteria, against the smallest N (views as above):"]
        lines += size_table(grid, coordinates, reference)
    text = "\n".join(lines) + "\n"
    with open(os.path.join(work, "robustness.txt"), "w", encoding="utf-8") as handle:
        handle.write(text)
    print(text, end="")


if __name__ == "__main__":
    arguments = [a for a in sys.argv[1:] if a != "--quick"]
    if len(arguments) != 3:
        sys.exit(__doc__)
    main(*arguments, quick="--quick" in sys.argv[1:])
