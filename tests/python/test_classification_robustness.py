"""comparisons/report/classification_robustness.py: the boundary shift, in grid steps, of
constructed state maps whose boundary moved by a known number of steps; and the script end to
end on a tiny finished sweep, classified again under every variant without touching it."""
import math
import sys

import numpy as np
import pytest

import freecool
from conftest import SOURCE_DIR

sys.path.insert(0, str(SOURCE_DIR / "comparisons" / "report"))
import classification_robustness as robustness  # noqa: E402


def square_grid(rows, columns, sizes=(6400,)):
    """A /grid-like table: rows of r x columns of phi (x each particle count), r outermost."""
    grid = {"restitution": [], "phi": [], "dimension": [], "particles": [], "packing_fraction": [], "width": []}
    for n in sizes:
        for i in range(rows):
            for j in range(columns):
                for name, value in (("restitution", 0.6 + 0.05 * i), ("phi", -1e-3 + 1e-4 * j), ("dimension", 2),
                                    ("particles", n), ("packing_fraction", 0.057), ("width", 1.5)):
                    grid[name].append(value)
    return {k: np.asarray(v) for k, v in grid.items()}


def states_with_boundary(rows, columns, boundary):
    """CL for phi index < boundary(row), HC from there on."""
    return ["CL" if j < boundary(i) else "HC" for i in range(rows) for j in range(columns)]


def test_boundary_moved_by_known_steps():
    grid = square_grid(4, 7)
    coordinates = robustness.grid_coordinates(grid)
    reference = states_with_boundary(4, 7, lambda i: 3)
    assert robustness.boundary_shift(reference, reference, coordinates) == (0, 0, 0)
    one = states_with_boundary(4, 7, lambda i: 4)          # one step to larger phi, every row
    assert robustness.boundary_shift(reference, one, coordinates) == (4, 0, 1)
    two = states_with_boundary(4, 7, lambda i: 1)          # two steps back
    assert robustness.boundary_shift(reference, two, coordinates) == (8, 0, 2)
    tilted = states_with_boundary(4, 7, lambda i: 3 + (i == 2) * 3)  # one row moves 3 steps
    assert robustness.boundary_shift(reference, tilted, coordinates) == (3, 0, 3)


def test_new_states_and_missing_states_are_told_apart():
    grid = square_grid(2, 3)
    coordinates = robustness.grid_coordinates(grid)
    reference = ["CL", "HC", "HC", "CL", "HC", "none"]
    variant = ["CL", "SS", "HC", "CL", "HC", "HC"]
    changed, unclassified, shift = robustness.boundary_shift(reference, variant, coordinates)
    assert (changed, unclassified) == (1, 1)
    assert math.isinf(shift)  # SS is nowhere in the reference


def test_merged_classes():
    assert robustness.merged({"final": ["CL", "SB", "SS", "HC", "none"]}) == {"final": ["CL/SB", "CL/SB", "SS", "HC", "none"]}


def test_other_axes_are_separate_slices():
    grid = square_grid(1, 4, sizes=(6400, 25600))
    coordinates = robustness.grid_coordinates(grid)
    reference = ["CL", "CL", "HC", "HC"] + ["HC", "HC", "HC", "HC"]
    variant = ["CL", "CL", "HC", "HC"] + ["CL", "HC", "HC", "HC"]
    # The CL of N = 6400 is not next to the changed point of N = 25600: it is a new state there.
    assert math.isinf(robustness.boundary_shift(reference, variant, coordinates)[2])


def test_a_larger_system_is_held_against_the_smallest_point_by_point():
    grid = square_grid(4, 7, sizes=(6400, 25600))
    coordinates = robustness.grid_coordinates(grid)
    small = states_with_boundary(4, 7, lambda i: 3)
    large = states_with_boundary(4, 7, lambda i: 4 if i < 2 else 3)  # two rows move one step
    smallest, pairs = robustness.size_pairs(grid)
    assert smallest == 6400 and [n for n, _, _ in pairs] == [25600]
    lines = robustness.size_table(grid, coordinates, {"final": small + large})
    assert lines[0].startswith("N 6400 -> 25600, states HC, SS, CL, SB:") and lines[0].split(":")[1].split() == ["2", "/", "1"]
    moved = states_with_boundary(4, 7, lambda i: 6)  # three steps in every row
    lines = robustness.size_table(grid, coordinates, {"final": small + moved})
    assert lines[0].split(":")[1].split() == ["12", "/", "3"]


SWEEP = """\
case = "tiny.toml"
restitution = [0.5, 0.8]
phi = [0.0]
snapshots_per_decade = 3
set = ["run.stop_tau=5"]
"""


def test_the_script_on_a_finished_sweep(tiny_case, tmp_path):
    sweep_file = tiny_case.parent / "robustness.sweep.toml"
    sweep_file.write_text(SWEEP)
    out = tmp_path / "sweep"
    freecool.run(sweep_file, out=out, subcommand="sweep", options=["--no-draw"])
    own = (out / "sweep.h5").read_bytes()
    robustness.main(str(sweep_file), str(out), str(tmp_path / "work"))
    table = (tmp_path / "work" / "robustness.txt").read_text().splitlines()
    names = [name for name, _ in robustness.VARIANTS]
    first = table[3:3 + len(names)]                      # after the legend, "states ..." and the header
    second = table[6 + len(names):6 + 2 * len(names)]    # after a blank line, the merged table's two
    for rows in (first, second):
        assert [line.split()[0] + " " + line.split()[1] for line in rows] == names
    assert (out / "sweep.h5").read_bytes() == own  # the sweep is left as it was
    reference = freecool.read_result(tmp_path / "work" / "reference" / "sweep.h5")
    assert list(reference.grid["most_probable_state"]) == list(freecool.read_result(out / "sweep.h5").grid["most_probable_state"])
    modes = freecool.read_result(tmp_path / "work" / "modes_4" / "sweep.h5")
    assert modes["points"].attrs["modes"] == 4
