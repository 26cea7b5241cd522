"""The periodic box of a freecool system: a square (2D) or cube (3D) of side L holding N
particles of unit diameter at packing fraction nu, nu = N pi / (4 L^2) in 2D and
nu = N pi / (6 L^3) in 3D (docs/physics.md section 1)."""
import math
from dataclasses import dataclass

import numpy as np


def particle_volume(dimension):
    """Area (2D) or volume (3D) of one particle of unit diameter."""
    if dimension == 2:
        return math.pi / 4.0
    if dimension == 3:
        return math.pi / 6.0
    raise ValueError("dimension = %r: allowed are 2 and 3" % (dimension,))


def box_side(dimension, particles, packing_fraction):
    """Side L of the periodic square/cube holding N particles at packing fraction nu."""
    volume = particles * particle_volume(dimension) / packing_fraction
    return math.sqrt(volume) if dimension == 2 else math.pow(volume, 1.0 / 3.0)


@dataclass(frozen=True)
class Box:
    """A periodic box with its origin at a corner: positions lie in [0, L) along each axis.
    `lengths` holds one side per dimension; `Lz` is 0 in 2D (the GSD convention)."""

    dimension: int
    lengths: tuple

    @classmethod
    def cube(cls, dimension, side):
        particle_volume(dimension)  # checks the dimension
        return cls(int(dimension), (float(side),) * int(dimension))

    @classmethod
    def from_system(cls, dimension, particles, packing_fraction):
        return cls.cube(dimension, box_side(dimension, particles, packing_fraction))

    @classmethod
    def from_attribute(cls, dimension, value):
        """A box stored as an attribute: one side (a square or cube) or one side per axis."""
        sides = np.atleast_1d(np.asarray(value, dtype=float)).ravel()
        if sides.size == 1:
            return cls.cube(dimension, float(sides[0]))
        if sides.size < dimension or np.any(sides[:dimension] <= 0):
            raise ValueError("box attribute %r does not give %d positive sides" % (value, dimension))
        return cls(int(dimension), tuple(float(s) for s in sides[:dimension]))

    @property
    def Lx(self):
        return self.lengths[0]

    @property
    def Ly(self):
        return self.lengths[1]

    @property
    def Lz(self):
        return self.lengths[2] if self.dimension == 3 else 0.0

    @property
    def side(self):
        """The side of a square or cubic box."""
        if len(set(self.lengths)) != 1:
            raise ValueError("the box %r is not a square or cube" % (self.lengths,))
        return self.lengths[0]

    @property
    def volume(self):
        return float(np.prod(self.lengths))

    def gsd(self):
        """[Lx, Ly, Lz, xy, xz, yz] as GSD's configuration/box (Lz = 0 in 2D, no tilt)."""
        return [self.Lx, self.Ly, self.Lz, 0.0, 0.0, 0.0]

    def centred(self, positions):
        """Each position's periodic image in [-L/2, L/2) along every axis (GSD's and HOOMD's
        convention), in float64."""
        lengths = np.asarray(self.lengths, dtype=float)
        positions = np.asarray(positions, dtype=float)
        return positions - lengths * np.floor(positions / lengths + 0.5)
