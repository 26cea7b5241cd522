"""Shared pieces of the pytest suites of the freecool Python package: tiny cases (seconds to
run) and the run folders made from them. CTest runs each test_*.py with FREECOOL_BINARY set
to this build's binary and PYTHONPATH to the source tree's python/."""
import os
from pathlib import Path

import pytest

import freecool

SOURCE_DIR = Path(os.environ.get("FREECOOL_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BUILD_DIR = Path(os.environ.get("FREECOOL_BUILD_DIR", SOURCE_DIR / "build"))

# 2D, N = 400 at nu = 0.05 with a weak well, cooled to tau = 1: a compare of a few seconds.
TINY_CASE = """\
[system]
dimension = 2
particles = 400
packing_fraction = 0.05
restitution = 0.8
[potential]
phi = -1e-3
[preparation]
equilibration_collisions = 5
[run]
stop_tau = 1.0
[output]
samples_per_decade = 5
snapshots_tau = [0, 0.5, 1]
[hydro]
cells = 8
[stability]
restitution_points = 20
harmonics = 2
"""

# 3D, N = 108 (an FCC lattice of 3^3 cells) at nu = 0.05, to tau = 0.5.
TINY_3D_CASE = """\
[system]
dimension = 3
particles = 108
packing_fraction = 0.05
restitution = 0.8
[preparation]
equilibration_collisions = 5
[run]
stop_tau = 0.5
[output]
snapshots_tau = [0, 0.5]
"""


def write_case(folder, name, text):
    path = Path(folder) / name
    path.write_text(text)
    return path


@pytest.fixture(scope="session")
def tiny_case(tmp_path_factory):
    return write_case(tmp_path_factory.mktemp("cases"), "tiny.toml", TINY_CASE)


@pytest.fixture(scope="session")
def tiny_3d_case(tmp_path_factory):
    return write_case(tmp_path_factory.mktemp("cases3d"), "tiny3d.toml", TINY_3D_CASE)


@pytest.fixture(scope="session")
def compare_run(tiny_case, tmp_path_factory):
    """A `freecool compare` folder of the tiny case (every stage, report included)."""
    return freecool.run(tiny_case, out=tmp_path_factory.mktemp("compare") / "run", subcommand="compare")


@pytest.fixture(scope="session")
def particles_run(tiny_case, tmp_path_factory):
    return freecool.run(tiny_case, out=tmp_path_factory.mktemp("particles") / "run", subcommand="particles",
                        options=["--quiet"])
