"""freecool.run: each subcommand of the binary run on a tiny case, its overrides reaching the
stored case, and what it returns loaded; bad input named; the binary found as documented."""
import os
import stat
from pathlib import Path

import numpy as np
import pytest

import freecool
from freecool import runner


@pytest.mark.parametrize("subcommand, result", [("theory", "theory"), ("particles", "particles"),
                                                ("hydro", "hydro"), ("stability", "stability")])
def test_each_case_subcommand_runs_with_its_overrides(tiny_case, tmp_path, subcommand, result):
    run = freecool.run(tiny_case, set={"system.restitution": 0.7}, out=tmp_path / "out", subcommand=subcommand)
    assert set(run.results) == {result}
    assert run.results[result].case["system"]["restitution"] == 0.7
    assert run.directory == tmp_path / "out"


def test_theory_of_hard_particles_follows_haffs_law(tiny_case, tmp_path):
    run = freecool.run(tiny_case, set={"potential.phi": 0.0, "run.stop_tau": 10.0}, out=tmp_path, subcommand="theory")
    cooling = run.theory.cooling
    # psi = 1: T_g/T0 = (1 + tau)^-2 (Haff; physics.md section 3)
    np.testing.assert_allclose(cooling["granular_temperature"], (1.0 + cooling["tau"]) ** -2, rtol=1e-7)
    assert cooling["tau"][-1] == pytest.approx(10.0, rel=1e-6)


def test_list_and_string_overrides_are_toml(tiny_case, tmp_path):
    run = freecool.run(tiny_case, set={"output.snapshots_tau": [0, 0.25], "hydro.initial": "homogeneous",
                                       "hydro.cells": 4, "run.stop_tau": 0.25},
                       out=tmp_path, subcommand="hydro")
    assert [f.tau for f in run.hydro.fields] == pytest.approx([0.0, 0.25], rel=1e-9)
    assert run.hydro.fields[0].packing_fraction.shape == (4, 4)
    # homogeneous start: every cell at nu
    np.testing.assert_allclose(run.hydro.fields[0].packing_fraction, 0.05, rtol=1e-12)
    assert run.hydro.case["hydro"]["initial"] == "homogeneous"


def test_particles_with_options(particles_run):
    assert [s.tau for s in particles_run.particles.snapshots] == pytest.approx([0.0, 0.5, 1.0], rel=1e-9)
    assert particles_run.particles.timeseries["tau"][-1] == pytest.approx(1.0, rel=1e-6)
    assert particles_run.particles.performance["events"] > 0


SWEEP = """\
case = "tiny.toml"
restitution = [0.8]
phi = [-1e-3, 0.0]
hydro = false
snapshots_per_decade = 2
"""


def test_sweep_runs_points_and_draws_the_phase_diagrams(tiny_case, tmp_path):
    sweep_file = Path(tiny_case).parent / "tiny.sweep.toml"
    sweep_file.write_text(SWEEP)
    run = freecool.run(sweep_file, out=tmp_path / "sweep", subcommand="sweep")
    sweep = run.sweep
    assert len(sweep.point_names) == 2
    assert list(sweep.points.name) == sweep.point_names  # a dataset, also by attribute
    np.testing.assert_allclose(sorted(sweep.points["phi"]), [-1e-3, 0.0])
    assert set(sweep.points["final_state"]) <= {"HC", "CL", "SS", "SB", "none"}
    assert sweep.case["restitution"] == [0.8]  # the sweep file
    for name in sweep.point_names:
        point = run.points[name]
        assert point.comparison is not None and point.hydro is None
        index = sweep.point_names.index(name)
        assert point.comparison.final_state == sweep.points["final_state"][index]
        assert point.comparison.state_sequence == sweep.points["state_sequence"][index]
        np.testing.assert_allclose(sweep.point(name)["tau"], point.comparison.classification["tau"])
    assert "r_phi" in sweep.lines.groups
    assert list(sweep.grid["realisations"]) == [1, 1]  # one seed per grid point
    for g, state in enumerate(sweep.grid["most_probable_state"]):
        assert sweep.grid["probability_" + state][g] == 1.0
    assert run.report == run.directory / "phase_diagram.html"  # drawn by the report script over freecool
    assert (run.directory / "phase_diagram_r_phi.png").is_file()


def test_bad_input_is_named(tiny_case, tmp_path):
    with pytest.raises(freecool.RunError) as error:
        freecool.run(tiny_case, set={"system.no_such_key": 1}, out=tmp_path, subcommand="theory")
    assert error.value.status == 2 and "system.no_such_key" in error.value.stderr
    assert "system.no_such_key" in str(error.value)
    with pytest.raises(freecool.RunError) as error:
        freecool.run(tiny_case, set={"system.restitution": 1.5}, out=tmp_path, subcommand="theory")
    assert error.value.status == 2 and "system.restitution" in error.value.stderr
    with pytest.raises(ValueError, match="subcommand = 'simulate': allowed are theory, particles"):
        freecool.run(tiny_case, subcommand="simulate")
    with pytest.raises(ValueError, match="a sweep takes no --set"):
        freecool.run(tiny_case, set={"system.restitution": 0.5}, subcommand="sweep")


def test_toml_values():
    assert runner.toml_value(True) == "true"
    assert runner.toml_value(3) == "3"
    assert runner.toml_value(1e-05) == "1e-05"
    assert runner.toml_value(float("inf")) == "inf"
    assert runner.toml_value('say "hi"') == '"say \\"hi\\""'
    assert runner.toml_value([0, 0.5]) == "[0, 0.5]"
    with pytest.raises(TypeError, match="allowed are bool, int, float, str"):
        runner.toml_value({"a": 1})


def test_default_run_folder_is_the_binarys():
    argv, out = runner.command_line("cases/demo.toml", binary="freecool")
    assert out == Path("runs/demo") and argv == ["freecool", "compare", "cases/demo.toml", "--out", "runs/demo"]
    _, out = runner.command_line("cases/paper/phase-diagram.sweep.toml", subcommand="sweep", options=["--quick"],
                                 binary="freecool")
    assert out == Path("runs/phase-diagram-quick")


def _fake_binary(folder):
    fake = Path(folder) / "freecool"
    fake.write_text("#!/bin/sh\n")
    fake.chmod(fake.stat().st_mode | stat.S_IXUSR)
    return fake


def test_binary_from_the_environment_then_path_then_the_build_tree(tmp_path, monkeypatch):
    fake = _fake_binary(tmp_path)
    monkeypatch.setenv("FREECOOL_BINARY", str(fake))
    assert freecool.find_binary() == str(fake)
    monkeypatch.setenv("FREECOOL_BINARY", str(tmp_path / "missing"))
    with pytest.raises(FileNotFoundError, match="FREECOOL_BINARY="):
        freecool.find_binary()
    monkeypatch.delenv("FREECOOL_BINARY")
    monkeypatch.setenv("PATH", str(tmp_path))
    assert freecool.find_binary() == str(fake)
    monkeypatch.setenv("PATH", str(tmp_path / "empty"))
    checkout = Path(runner.__file__).resolve().parents[2] / "build" / "apps" / "freecool"
    if checkout.is_file():
        assert freecool.find_binary() == str(checkout)
    else:
        with pytest.raises(FileNotFoundError, match="no freecool binary"):
            freecool.find_binary()


def test_run_output_goes_through_when_not_quiet(tiny_case, tmp_path, capfd):
    freecool.run(tiny_case, out=tmp_path, subcommand="theory", quiet=False)
    assert "tau" in capfd.readouterr().out
    assert os.path.isfile(tmp_path / "theory.h5")
