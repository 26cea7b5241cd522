#!/usr/bin/env python3
"""The hydro of a validation sweep's grid point run again with its knobs changed: the
coarse-graining kernel (`compare --smoothing-particles` x0.5 and x2 of its 20 particles) and
the amplitude of its start (`--perturbation-scale` 0.5 and 2, the coarse-grained particle
noise scaled). For every seed of the grid point the particles are not run again: the
variant's folder gets the point's case, theory.h5 and particles.h5, and `freecool compare
--reuse` runs the hydro and the analysis only. The results go to WORK/<variant>/<point name>/;
`validation_table.py SWEEP_OUT --variants WORK` prints how far they move.

Usage: /usr/bin/python3 comparisons/report/validation_knobs.py SWEEP_OUT WORK R PHI
"""
import shutil
import sys
from pathlib import Path

import freecool

VARIANTS = {
    "smoothing-x0.5": ["--smoothing-particles", "10"],
    "smoothing-x2": ["--smoothing-particles", "40"],
    "perturbation-x0.5": ["--perturbation-scale", "0.5"],
    "perturbation-x2": ["--perturbation-scale", "2"],
}
REUSED = ("theory.h5", "particles.h5")


def points_of(out, restitution, phi):
    """The point folders of grid point (r, phi) of OUT/sweep.h5 that finished."""
    sweep = freecool.read_result(Path(out) / "sweep.h5")
    p = sweep.points
    for i, name in enumerate(p["name"]):
        if p["finished"][i] and abs(p["restitution"][i] - restitution) < 1e-12 and abs(p["phi"][i] - phi) < 1e-15:
            yield Path(out) / "points" / name


def run_variant(point, work, variant, options):
    folder = Path(work) / variant / point.name
    if (folder / "comparison.h5").exists():
        return folder
    folder.mkdir(parents=True, exist_ok=True)
    for name in REUSED:
        shutil.copy2(point / name, folder / name)
    freecool.run(point / "point.toml", out=folder,
                 options=["--reuse", "--no-report", "--no-stability"] + list(options))
    return folder


def main(out, work, restitution, phi):
    points = list(points_of(out, float(restitution), float(phi)))
    if not points:
        sys.exit("%s: no finished point at r = %s, phi = %s" % (out, restitution, phi))
    for variant, options in VARIANTS.items():
        for point in points:
            print(variant, run_variant(point, work, variant, options), flush=True)


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.exit(__doc__)
    main(*sys.argv[1:])
