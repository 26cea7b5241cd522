"""A freecool run folder (`--out DIR`) with every result it holds: `load(dir)`."""
from functools import cached_property
from pathlib import Path

from .case import parse_case
from .results import RESULT_FILES


class Run:
    """The results of one run folder. Each of `theory`, `particles`, `hydro`, `stability`,
    `comparison`, `sweep` and `hydro_initial` is the file's result object, or None when the
    folder does not hold that file. `case` is the folder's resolved case (`case.toml`, else
    the case stored in a result file), `report` the HTML report when there is one, and for a
    sweep `points` maps each point's name to its own Run."""

    def __init__(self, directory, results):
        self.directory = Path(directory)
        self.results = results
        for name in RESULT_FILES:
            setattr(self, name, results.get(name))

    @cached_property
    def case(self):
        resolved = self.directory / "case.toml"
        if resolved.is_file():
            return parse_case(resolved.read_text())
        for result in self.results.values():
            if result.case is not None and result is not self.sweep:
                return result.case
        return None

    @property
    def report(self):
        for page in (self.directory / "report" / "index.html", self.directory / "phase_diagram.html"):
            if page.is_file():
                return page
        return None

    @cached_property
    def points(self):
        """A sweep's points: name -> Run of DIR/points/<name> (loaded when first used)."""
        if self.sweep is None:
            return {}
        return _LazyRuns(self.directory / "points", self.sweep.point_names)

    def __repr__(self):
        return "Run(%s: %s)" % (self.directory, ", ".join(self.results) or "no results")


class _LazyRuns(dict):
    def __init__(self, folder, names):
        super().__init__((name, None) for name in names)
        self._folder = folder

    def __getitem__(self, name):
        value = super().__getitem__(name)
        if value is None:
            value = load(self._folder / name)
            self[name] = value
        return value

    def values(self):
        return [self[name] for name in self]

    def items(self):
        return [(name, self[name]) for name in self]


def load(directory):
    """Every result file in a run folder (theory.h5, particles.h5, hydro.h5, stability.h5,
    comparison.h5, sweep.h5, hydro_initial.h5), as a Run. Files under their partial name
    (a run still going or stopped) are not results and are left out."""
    directory = Path(directory)
    if not directory.is_dir():
        raise FileNotFoundError("run folder %s does not exist" % directory)
    results = {}
    for name, (file_name, kind) in RESULT_FILES.items():
        path = directory / file_name
        if path.is_file():
            results[name] = kind(path)
    if not results:
        expected = ", ".join(f for f, _ in RESULT_FILES.values())
        raise FileNotFoundError("%s holds no freecool result file (looked for %s)" % (directory, expected))
    return Run(directory, results)
