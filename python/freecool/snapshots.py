"""Snapshots of a run: particle positions and velocities (particles.h5 /snapshots/NNNN) and
hydro fields (hydro.h5 /fields/NNNN), each with its time, tau and periodic box. The arrays are
read from the file when first used, so loading a run with large snapshots stays cheap."""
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

    @property
    def dimension(self):
        return self.box.dimension


class ParticleSnapshot(_LazySnapshot):
    """Positions [N, D] in [0, L) and velocities [N, D] at `time` and `tau`; `box` is the
    periodic box (the snapshot's own `box` attribute when stored, else the case's)."""

    @cached_property
    def position(self):
        return self._read("position")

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
