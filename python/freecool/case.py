"""The case a result file was made from: every freecool result file stores the complete case
(defaults filled in, overrides applied) as TOML text in its root attribute `case`."""
import tomllib

from .box import Box


def parse_case(text):
    """The case text as nested dicts ({"system": {"particles": ...}, ...}); None for no text."""
    return tomllib.loads(text) if text else None


def case_box(case):
    """The periodic box of a parsed case (from system.dimension, particles, packing_fraction)."""
    system = case["system"]
    return Box.from_system(int(system["dimension"]), int(system["particles"]), float(system["packing_fraction"]))
