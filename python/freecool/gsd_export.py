"""Particle snapshots as a GSD trajectory (the HOOMD schema), which HOOMD-blue, freud, OVITO
and MDAnalysis read: one frame per snapshot of particles.h5, with the box (Lz = 0 in 2D),
N, positions as periodic images in [-L/2, L/2) (GSD's convention; freecool stores [0, L)),
velocities, unit diameter and mass, one particle type, and each frame's freecool time and
tau in its log. Image counts are not written: the snapshots hold wrapped positions only."""
import os
from pathlib import Path

import numpy as np

from .results import ParticlesResult

PARTICLE_TYPE = "grain"


class ExportError(ValueError):
    """A run folder that cannot be exported (no particles.h5, no snapshots)."""


def _gsd():
    try:
        import gsd
        import gsd.hoomd
    except ImportError as error:
        raise ImportError("freecool export --gsd needs the gsd package (Debian: python3-gsd)") from error
    major = int(gsd.__version__.split(".")[0])
    frame_type = getattr(gsd.hoomd, "Frame", None) or gsd.hoomd.Snapshot
    return gsd.hoomd, frame_type, "w" if major >= 3 else "wb"


def centred_float32(box, position):
    """Positions as float32 periodic images in [-L/2, L/2), rounding included: a coordinate
    that rounds up to L/2 is moved to its image at -L/2."""
    lengths = np.asarray(box.lengths, dtype=np.float32)
    centred = box.centred(position).astype(np.float32)
    half = lengths / np.float32(2)
    centred = np.where(centred >= half, centred - lengths, centred)
    return np.where(centred < -half, centred + lengths, centred).astype(np.float32)


def _padded(values, dimension, particles):
    """[N, D] as GSD's [N, 3] (z = 0 in 2D)."""
    out = np.zeros((particles, 3), dtype=np.float32)
    out[:, :dimension] = values
    return out


def frame_of(snapshot, frame_type):
    """The GSD frame of one particle snapshot."""
    particles, dimension = snapshot.particles, snapshot.dimension
    frame = frame_type()
    frame.configuration.step = snapshot.index
    frame.configuration.dimensions = dimension
    frame.configuration.box = snapshot.box.gsd()
    frame.particles.N = particles
    frame.particles.types = [PARTICLE_TYPE]
    frame.particles.typeid = np.zeros(particles, dtype=np.uint32)
    frame.particles.position = _padded(centred_float32(snapshot.box, snapshot.position), dimension, particles)
    frame.particles.velocity = _padded(snapshot.velocity, dimension, particles)
    frame.particles.diameter = np.ones(particles, dtype=np.float32)
    frame.particles.mass = np.ones(particles, dtype=np.float32)
    frame.log["freecool/time"] = np.array([snapshot.time], dtype=np.float64)
    frame.log["freecool/tau"] = np.array([snapshot.tau], dtype=np.float64)
    return frame


def export_gsd(run_dir, output=None):
    """Writes the particle snapshots of run_dir/particles.h5 to a GSD file (default
    run_dir/particles.gsd), under a temporary name renamed when complete; returns its path."""
    run_dir = Path(run_dir)
    source = run_dir / "particles.h5"
    if not source.is_file():
        raise ExportError("%s: no particles.h5 to export (run `freecool particles` or `compare` into it)" % run_dir)
    particles = ParticlesResult(source)
    if not particles.snapshots:
        raise ExportError("%s holds no snapshots (set output.snapshots_tau in the case)" % source)
    hoomd, frame_type, mode = _gsd()
    output = Path(output) if output is not None else run_dir / "particles.gsd"
    temporary = output.with_name(output.name + ".partial")
    try:
        with hoomd.open(str(temporary), mode) as trajectory:
            for snapshot in particles.snapshots:
                trajectory.append(frame_of(snapshot, frame_type))
        os.replace(temporary, output)
    finally:
        if temporary.exists():
            temporary.unlink()
    return output
