"""Snapshots of a run: particle positions, image counts and velocities (particles.h5
/snapshots/NNNN) and hydro fields (hydro.h5 /fields/NNNN), each with its time, tau and
periodic box. The arrays are read from the file when first used, so loading a run with large
snapshots stays cheap."""
from functools import cached_property

import numpy as np

from .tables import attributes


class _LazySnapshot:
    def __init__(self, path, group, box):
        import h5py

        self.path = path
        self.group = group
        self.index = int(group.rsplit("/", 1)[-1])
        with h5py.File(path, "r") as handle:
            self.attrs = attributes(handle[group])
        self.time = float(self.attrs.get("time", np.nan))
        self.tau = float(self.attrs.get("tau", np.nan))
        self.box = box

    def _read(self, name):
        import h5py

        with h5py.File(self.path, "r") as handle:
            return np.asarray(handle[self.group][name][()])

    def _has(self, name):
        import h5py

        with h5py.File(self.path, "r") as handle:
            return name in handle[self.group]

    @property
    def dimension(self):
        return self.box.dimension


class ParticleSnapshot(_LazySnapshot):
    """Positions [N, D] in [0, L), image counts [N, D] and velocities [N, D] at `time` and
    `tau`; `box` is the periodic box (the snapshot's own `box` attribute when stored, else the
    case's)."""

    @cached_property
    def position(self):
        return self._read("position")

    @cached_property
    def image(self):
        """Integer [N, D]: the signed number of times each particle crossed the periodic
        boundary along each axis since cooling started (0 in the prepared state), or None when
        the snapshot holds no image counts."""
        return self._read("image").astype(np.int64) if self._has("image") else None

    @cached_property
    def unwrapped(self):
        """Unwrapped positions [N, D], position + image * L: differences between snapshots
        are the true displacements (mean-square displacement, diffusion)."""
        if self.image is None:
            raise ValueError("%s %s holds no image counts: unwrapped positions are unknown" % (self.path, self.group))
        return self.position + self.image * np.asarray(self.box.lengths, dtype=float)

    @cached_property
    def velocity(self):
        return self._read("velocity")

    @property
    def particles(self):
        return int(self.position.shape[0])

    @property
    def granular_temperature(self):
        """T = sum |v|^2 / (D N) with unit mass, as in the time series (2 E_kin / (D N))."""
        return float((self.velocity ** 2).sum(axis=1).mean() / self.dimension)

    def __repr__(self):
        return "ParticleSnapshot(%d: tau=%.4g, time=%.4g, box=%s)" % (self.index, self.tau, self.time, self.box.lengths)


class FieldSnapshot(_LazySnapshot):
    """Hydro fields at `time` and `tau` on a grid of `cells` = (nx, ny[, nz]) cells, as arrays
    indexed [y, x] (2D) or [z, y, x] (3D), x fastest as stored: packing_fraction,
    granular_temperature, and velocity with the D components last."""

    def __init__(self, path, group, box, cells):
        super().__init__(path, group, box)
        self.cells = tuple(int(c) for c in cells)

    def _grid(self, name, components=()):
        return self._read(name).reshape(tuple(reversed(self.cells)) + tuple(components))

    @cached_property
    def packing_fraction(self):
        return self._grid("packing_fraction")

    @cached_property
    def granular_temperature(self):
        return self._grid("granular_temperature")

    @cached_property
    def velocity(self):
        return self._grid("velocity", (self.dimension,))

    def __repr__(self):
        return "FieldSnapshot(%d: tau=%.4g, time=%.4g, cells=%s)" % (self.index, self.tau, self.time, self.cells)


def numbered(group):
    """The names of the NNNN subgroups of an h5py group, in order."""
    return sorted(name for name in group.keys() if name.isdigit())
