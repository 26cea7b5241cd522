"""The case a result file was made from: every freecool result file stores the complete case
(defaults filled in, overrides applied) as TOML text in its root attribute `case`."""
try:
    import tomllib
except ModuleNotFoundError:  # Python < 3.11
    tomllib = None

from .box import Box


def parse_case(text):
    """The case text as nested dicts ({"system": {"particles": ...}, ...}); None when the
    interpreter cannot parse TOML (Python < 3.11 has no tomllib)."""
    if tomllib is None or not text:
        return None
    return tomllib.loads(text)


def case_box(case):
    """The periodic box of a parsed case (from system.dimension, particles, packing_fraction)."""
    system = case["system"]
    return Box.from_system(int(system["dimension"]), int(system["particles"]), float(system["packing_fraction"]))
