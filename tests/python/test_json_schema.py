"""`freecool keys --json-schema`: the schema is a valid JSON Schema (draft 2020-12, checked by
python3-jsonschema's meta-schema), every shipped case and sweep file satisfies it, and the
inputs the program refuses with exit 2 for a range, a choice, an unknown or a missing key
the schema refuses too."""
import json
import os
import subprocess
import tomllib
from pathlib import Path

import jsonschema
import pytest

from conftest import SOURCE_DIR

BINARY = os.environ.get("FREECOOL_BINARY", str(SOURCE_DIR / "build" / "apps" / "freecool"))


def schema(*flags):
    out = subprocess.run([BINARY, "keys", "--json-schema", *flags], check=True,
                         capture_output=True, text=True).stdout
    document = json.loads(out)
    jsonschema.Draft202012Validator.check_schema(document)
    return jsonschema.Draft202012Validator(document)


CASE_FILES = sorted(p for p in (SOURCE_DIR / "cases").rglob("*.toml")
                    if not p.name.endswith(".sweep.toml"))
SWEEP_FILES = sorted((SOURCE_DIR / "cases").rglob("*.sweep.toml"))

BASE = {"system": {"dimension": 2, "particles": 400, "packing_fraction": 0.05,
                   "restitution": 0.8}}


def test_the_shipped_files_satisfy_their_schemas():
    assert CASE_FILES and SWEEP_FILES
    case, sweep = schema(), schema("--sweep")
    for path in CASE_FILES:
        errors = list(case.iter_errors(tomllib.loads(path.read_text())))
        assert not errors, f"{path}: {errors[0].message}"
    for path in SWEEP_FILES:
        errors = list(sweep.iter_errors(tomllib.loads(path.read_text())))
        assert not errors, f"{path}: {errors[0].message}"


def with_changes(section, key, value):
    document = json.loads(json.dumps(BASE))
    document.setdefault(section, {})[key] = value
    return document


@pytest.mark.parametrize("section, key, value", [
    ("system", "restitution", 1.5),       # range
    ("system", "dimension", 4),           # choice of integers
    ("run", "tc_units", "seconds"),       # choice of strings
    ("hydro", "cells", "automatic"),      # integer or "auto"
    ("hydro", "cells", 2),
    ("system", "restitutoin", 0.8),       # unknown key
])
def test_what_the_program_refuses_the_schema_refuses(tmp_path, section, key, value):
    document = with_changes(section, key, value)
    assert not schema().is_valid(document)
    # The program itself: exit 2 for the same file.
    text = "\n".join(f"[{s}]\n" + "\n".join(f"{k} = {json.dumps(v)}" for k, v in t.items())
                     for s, t in document.items())
    case_file = tmp_path / "case.toml"
    case_file.write_text(text + "\n")
    run = subprocess.run([BINARY, "theory", str(case_file), "--out", str(tmp_path / "out")],
                         capture_output=True, text=True)
    assert run.returncode == 2, run.stderr


def test_accepted_values_and_a_missing_required_key():
    validator = schema()
    assert validator.is_valid(with_changes("hydro", "cells", "auto"))
    assert validator.is_valid(with_changes("hydro", "cells", 64))
    missing = json.loads(json.dumps(BASE))
    del missing["system"]["restitution"]
    assert not validator.is_valid(missing)
    assert not validator.is_valid({})


def test_the_sweep_seeds_are_a_count_or_a_list():
    # freecool sweep takes `seeds = 8` (a count) and `seeds = [3, 5]` (the seeds themselves).
    validator = schema("--sweep")
    base = {"case": "system-2d.toml", "restitution": [0.9], "phi": [0.0]}
    for seeds in (8, [3, 5]):
        assert validator.is_valid(dict(base, seeds=seeds)), seeds
    assert not validator.is_valid(dict(base, seeds="eight"))
