"""freecool from Python: read the results of freecool runs, run the freecool command, and
export particle trajectories in a standard format.

    import freecool
    r = freecool.load("runs/demo")
    r.particles.timeseries["granular_temperature"]   # numpy array, one value per sample
    r.particles.snapshots[-1].box                    # the periodic box of a snapshot
    r.comparison.state_sequence                      # the persistent states, e.g. HC>CL>HC
    freecool.run("cases/demo.toml", set={"system.restitution": 0.8}, out="runs/r0.8",
                 subcommand="particles")

Result names follow docs/interface.md; docs/python.md describes the package.
"""
__version__ = "0.1.0"

from .box import Box, box_side
from .gsd_export import export_gsd
from .results import (ComparisonResult, HydroResult, ParticlesResult, StabilityResult,
                      SweepResult, TheoryResult, read_result)
from .run_folder import Run, load
from .runner import RunError, find_binary, run
from .snapshots import FieldSnapshot, ParticleSnapshot
from .tables import Table

__all__ = [
    "Box", "box_side", "export_gsd", "load", "read_result", "run", "find_binary", "Run",
    "RunError", "Table", "ParticleSnapshot", "FieldSnapshot", "TheoryResult", "ParticlesResult",
    "HydroResult", "StabilityResult", "ComparisonResult", "SweepResult",
]
