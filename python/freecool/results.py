"""The result files of a freecool run folder as Python objects (names of docs/interface.md):
one class per file, each exposing its groups as Tables of named numpy arrays, and `load(dir)`
which reads every result the folder holds."""
from functools import cached_property
from pathlib import Path

import numpy as np

from .box import Box
from .case import case_box, parse_case
from .snapshots import FieldSnapshot, ParticleSnapshot, numbered
from .tables import Table, attributes, read_table


class ResultFile:
    """One result file: `attrs` (root attributes), `case_text` and `case` (the complete case
    it was made from, as TOML text and as nested dicts), `version`, `created`, and every group
    as a Table (`result["timeseries"]`, `result.table`)."""

    lazy_groups = ()  # groups of numbered snapshots, read on demand

    def __init__(self, path):
        import h5py

        self.path = Path(path)
        with h5py.File(self.path, "r") as handle:
            self.table = read_table(handle, skip=self.lazy_groups)
            self._read_more(handle)
        self.attrs = self.table.attrs
        self.case_text = self.attrs.get("case", "")
        self.case = parse_case(self.case_text)
        self.version = self.attrs.get("freecool_version")
        self.created = self.attrs.get("created")

    def _read_more(self, handle):
        """What a subclass reads beyond the tables, while the file is open."""

    def __getitem__(self, key):
        return self.table[key]

    def __contains__(self, key):
        return key in self.table

    def group(self, name):
        """The Table `name`, or None when the file does not hold it (a skipped stage)."""
        return self.table[name] if name in self.table else None

    def __repr__(self):
        return "%s(%s)" % (type(self).__name__, self.path)


class TheoryResult(ResultFile):
    """theory.h5: the mean-field cooling ODE."""

    @property
    def cooling(self):
        return self.table["cooling"]


class ParticlesResult(ResultFile):
    """particles.h5: the event-driven run's time series, snapshots and performance."""

    lazy_groups = ("snapshots",)

    def _read_more(self, handle):
        self._snapshot_groups = ["snapshots/" + n for n in numbered(handle["snapshots"])] if "snapshots" in handle else []
        self._snapshot_boxes = [attributes(handle[g]).get("box") for g in self._snapshot_groups]

    @property
    def timeseries(self):
        return self.table["timeseries"]

    @cached_property
    def energy(self):
        """The energies of the whole system per sample, as the time series holds them: a Table
        of time, tau, kinetic_energy, potential_energy (phi times the pairs inside the step),
        total_energy (their sum) and energy_dissipated (cumulative; total_energy +
        energy_dissipated stays the prepared total energy)."""
        series = self.timeseries
        names = ("time", "tau", "kinetic_energy", "potential_energy", "energy_dissipated")
        arrays = {name: series[name] for name in names}
        arrays["total_energy"] = arrays["kinetic_energy"] + arrays["potential_energy"]
        units = {name: series.dataset_attrs[name] for name in names if name in series.dataset_attrs}
        if "kinetic_energy" in units:
            units["total_energy"] = units["kinetic_energy"]
        return Table(series.path, arrays, {}, units)

    @property
    def performance(self):
        return self.table["performance"].attrs if "performance" in self.table else {}

    @property
    def box(self):
        """The periodic box of the case."""
        return case_box(self.case)

    @cached_property
    def snapshots(self):
        """The snapshots in order, each with its time, tau and box."""
        result = []
        for group, stored in zip(self._snapshot_groups, self._snapshot_boxes):
            box = self.box if stored is None else Box.from_attribute(self.box.dimension, stored)
            result.append(ParticleSnapshot(self.path, group, box))
        return result


class HydroResult(ResultFile):
    """hydro.h5: the finite-volume run's time series, fields and solver record."""

    lazy_groups = ("fields",)

    def _read_more(self, handle):
        self._field_groups = ["fields/" + n for n in numbered(handle["fields"])] if "fields" in handle else []
        self.fields_attrs = attributes(handle["fields"]) if "fields" in handle else {}

    @property
    def timeseries(self):
        return self.table["timeseries"]

    @property
    def solver(self):
        return self.table["solver"].attrs if "solver" in self.table else {}

    @property
    def performance(self):
        return self.table["performance"].attrs if "performance" in self.table else {}

    @property
    def box(self):
        if "box_side" in self.fields_attrs:
            return Box.cube(int(self.case["system"]["dimension"]), float(self.fields_attrs["box_side"]))
        return case_box(self.case)

    @cached_property
    def fields(self):
        dimension = self.box.dimension
        stored = self.fields_attrs.get("cells", self.case["hydro"]["cells"])
        cells = list(np.atleast_1d(stored).astype(int))[:dimension]
        cells = cells * dimension if len(cells) == 1 else cells
        return [FieldSnapshot(self.path, group, self.box, cells) for group in self._field_groups]


class StabilityResult(ResultFile):
    """stability.h5: critical restitutions and sizes, transition lines, modes."""

    @property
    def critical(self):
        return self.table["critical"].attrs

    @property
    def lines(self):
        """Table of the transition lines: `lines["paper/theory/well"]["phi_c"]`, ..."""
        return self.table["lines"]

    @property
    def dispersion(self):
        return self.group("modes/dispersion")

    @property
    def growth(self):
        return self.group("modes/growth")

    @property
    def notes(self):
        return self.attrs.get("stability_notes", "")


class ComparisonResult(ResultFile):
    """comparison.h5: the analysis of `freecool compare` (the report's numbers)."""

    @property
    def classification(self):
        """Per analysed particle snapshot: tau, state ("HC", "CL", "SS", "SB"), the
        persistent state ("none" before any state persisted) and the measured numbers behind
        each decision; the sequence and the states at the T_g lines."""
        return self.table["classification"]

    @property
    def hydro_classification(self):
        return self.group("hydro_classification")

    @property
    def engines(self):
        """The engines analysed: ("particles", "hydro"), or one of them (`compare
        --no-particles`, `--no-hydro`)."""
        return tuple(str(self.attrs.get("engines", "")).split())

    @property
    def final_state(self):
        """The particles' last persistent state: "HC", "CL", "SS", "SB" or "none" (no state
        persisted); None when no particles were run (`compare --no-particles`: the hydro's
        state is `hydro_final_state`)."""
        return self.attrs.get("final_state")

    @property
    def state_sequence(self):
        """The particles' persistent states in order, e.g. "HC>CL>HC" ("none" if none); None
        when no particles were run."""
        return self.attrs.get("state_sequence")

    @property
    def hydro_final_state(self):
        """The hydro's last persistent state ("HC", "CL", "SS", "SB" or "none"); None when
        the hydro was not run (`compare --no-hydro`)."""
        return self.attrs.get("hydro_final_state")

    @property
    def hydro_state_sequence(self):
        """The hydro's persistent states in order; None when the hydro was not run."""
        return self.attrs.get("hydro_state_sequence")

    @property
    def box(self):
        return Box.cube(int(self.attrs["dimension"]), float(self.attrs["box_side"]))

    @property
    def structure_factor(self):
        return self.group("structure_factor")

    @property
    def clusters(self):
        return self.group("clusters")

    @property
    def kurtosis(self):
        return self.group("kurtosis")

    @property
    def energy(self):
        """The particles' energies and pressure at the analysed samples, with the kinetic-energy
        bump (None when no particles were run)."""
        return self.group("energy")

    @property
    def cooling(self):
        return self.group("cooling")

    @property
    def onset(self):
        return self.group("onset")


class SweepResult(ResultFile):
    """sweep.h5: every point's parameters and states, and the phase diagrams' lines."""

    @property
    def points(self):
        """Table of one entry per point: name, restitution, phi, ..., final_state,
        state_sequence, transient."""
        return self.table["points"]

    @property
    def point_names(self):
        return list(self.points["name"])

    def point(self, name):
        """The Table of one point's series (tau, granular_temperature, state, ...)."""
        return self.points.groups[name]

    @property
    def grid(self):
        """Table of one entry per grid point: its parameters, realisations, finished and the
        state probabilities over its seeds (probability_HC, ..., most_probable_state) of the
        final state, and in `grid.groups["at_temperature"]` of the state at each T_g line."""
        return self.table["grid"]

    @property
    def lines(self):
        return self.table["lines"]


class InitialFields(ResultFile):
    """hydro_initial.h5: the coarse-grained particle state the hydro of `compare` starts from."""


RESULT_FILES = {
    "theory": ("theory.h5", TheoryResult),
    "particles": ("particles.h5", ParticlesResult),
    "hydro": ("hydro.h5", HydroResult),
    "stability": ("stability.h5", StabilityResult),
    "comparison": ("comparison.h5", ComparisonResult),
    "sweep": ("sweep.h5", SweepResult),
    "hydro_initial": ("hydro_initial.h5", InitialFields),
}


def read_result(path):
    """One result file, by its name (theory.h5, particles.h5, ...)."""
    path = Path(path)
    for file_name, kind in RESULT_FILES.values():
        if path.name == file_name:
            return kind(path)
    allowed = ", ".join(f for f, _ in RESULT_FILES.values())
    raise ValueError("%s: not a freecool result file name (allowed: %s)" % (path, allowed))
