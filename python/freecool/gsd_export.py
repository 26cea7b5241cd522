"""Particle snapshots as a GSD trajectory (the HOOMD schema), which HOOMD-blue, freud, OVITO
and MDAnalysis read: one frame per snapshot of particles.h5, with the box (Lz = 0 in 2D),
N, positions as periodic images in [-L/2, L/2) (GSD's convention; freecool stores [0, L))
with their image counts (so that position + image L is the unwrapped position, as in
particles.h5), velocities, unit diameter and mass, one particle type, and each frame's
freecool time and tau in its log."""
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


def _padded(values, dimension, particles, dtype=np.float32):
    """[N, D] as GSD's [N, 3] (z = 0 in 2D)."""
    out = np.zeros((particles, 3), dtype=dtype)
    out[:, :dimension] = values
    return out


def centred_image(box, position, centred, image):
    """The image counts of the centred positions: the stored counts plus the side taken off
    by centring (1 where a coordinate moved from [L/2, L) to [-L/2, 0)), so that
    centred + image L is the same unwrapped position as position + stored image L."""
    lengths = np.asarray(box.lengths, dtype=float)
    shift = np.rint((position - centred.astype(float)) / lengths).astype(np.int64)
    return (image + shift).astype(np.int32)


def frame_of(snapshot, frame_type, images=True):
    """The GSD frame of one particle snapshot (with its image counts when `images`)."""
    particles, dimension = snapshot.particles, snapshot.dimension
    frame = frame_type()
    frame.configuration.step = snapshot.index
    frame.configuration.dimensions = dimension
    frame.configuration.box = snapshot.box.gsd()
    frame.particles.N = particles
    frame.particles.types = [PARTICLE_TYPE]
    frame.particles.typeid = np.zeros(particles, dtype=np.uint32)
    centred = centred_float32(snapshot.box, snapshot.position)
    frame.particles.position = _padded(centred, dimension, particles)
    if images:
        image = centred_image(snapshot.box, snapshot.position, centred, snapshot.image)
        frame.particles.image = _padded(image, dimension, particles, np.int32)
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
    # A GSD frame without a chunk takes frame 0's: image counts go in every frame or in none
    # (then readers see GSD's default, 0).
    images = all(snapshot.image is not None for snapshot in particles.snapshots)
    output = Path(output) if output is not None else run_dir / "particles.gsd"
    temporary = output.with_name(output.name + ".partial")
    try:
        with hoomd.open(str(temporary), mode) as trajectory:
            for snapshot in particles.snapshots:
                trajectory.append(frame_of(snapshot, frame_type, images))
        os.replace(temporary, output)
    finally:
        if temporary.exists():
            temporary.unlink()
    return output
