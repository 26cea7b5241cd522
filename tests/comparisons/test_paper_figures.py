"""comparisons/report/paper_figures.py on constructed series with known answers: interpolation
exact for power laws, threshold crossings interpolated in log x in both directions, the nearest
sample in log, the three frames of a snapshot row, and the summary file's provenance."""
import math
import os
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

SOURCE_DIR = Path(os.environ.get("FREECOOL_SOURCE_DIR", Path(__file__).resolve().parents[2]))
sys.path.insert(0, str(SOURCE_DIR / "comparisons" / "report"))
import paper_figures as figures  # noqa: E402

TAU = np.concatenate([[0.0], np.logspace(-2, 3, 26)])


def test_interpolation_is_exact_for_power_laws_and_nan_outside():
    q = np.concatenate([[1.0], TAU[1:] ** -0.7])  # the tau = 0 sample is not used
    assert figures.interpolate_log(TAU, q, 50.0) == pytest.approx(50.0 ** -0.7, rel=1e-12)
    assert math.isnan(figures.interpolate_log(TAU, q, 2e3))
    assert math.isnan(figures.interpolate_log(TAU, q, 1e-3))


def test_crossing_from_above_is_interpolated_in_log_x():
    # q = 1 - 0.1 log10(tau / 0.01): reaches 0.9 at tau = 0.1, 0.5 at tau = 1e3 (a sample)
    q = 1.0 - 0.1 * np.log10(np.where(TAU > 0, TAU, 1.0) / 0.01)
    assert figures.first_crossing(TAU, q, 0.9, above=False) == pytest.approx(0.1, rel=1e-12)
    # between samples: 0.65 at log10(tau / 0.01) = 3.5
    assert figures.first_crossing(TAU, q, 0.65, above=False) == pytest.approx(10 ** 1.5, rel=1e-12)
    assert math.isnan(figures.first_crossing(TAU, q, 0.1, above=False))


def test_crossing_from_below_takes_the_first_and_the_start_when_already_past():
    y = np.array([0.0, 3.0, 3.2, 5.0, 3.1, 6.0])
    x = np.array([0.0, 1.0, 10.0, 100.0, 1000.0, 1e4])
    # 4 is reached between x = 10 (3.2) and 100 (5.0), at fraction 0.8/1.8 of the log step
    assert figures.first_crossing(x, y, 4.0) == pytest.approx(10 ** (1 + 0.8 / 1.8), rel=1e-12)
    assert figures.first_crossing(x, y, 2.0) == 1.0
    assert math.isnan(figures.first_crossing(x, y, 7.0))


def test_nearest_in_log_skips_non_positive_values():
    values = [0.0, 1.0, 10.0, 100.0]
    assert figures.nearest_log(values, 0.5) == 1
    assert figures.nearest_log(values, 30.0) == 2  # log distance 0.48 against 0.52
    assert figures.nearest_log(values, 40.0) == 3


def test_frames_of_a_transient_run_are_before_peak_and_end():
    states = ["HC", "HC", "HC", "CL", "CL", "CL", "SS", "HC"]
    enhancement = [1.0, 1.1, 1.3, 8.0, 30.0, 12.0, 2.0, 1.0]
    tau = [0.0, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0]
    assert figures.transient_frames(tau, states, enhancement) == (2, 4, 7)


def test_frames_of_a_growing_structure_put_the_middle_halfway_in_log_tau():
    tau = [0.0, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0]
    states = ["HC", "HC", "CL", "CL", "CL", "CL", "CL", "CL", "CL"]
    enhancement = [1, 1, 5, 6, 7, 8, 9, 10, 11]
    # the last HC sample is tau = 1, the end 128: halfway in log is tau = sqrt(128) ~ 11.3 -> 8 or 16
    before, middle, last = figures.transient_frames(tau, states, enhancement)
    assert (before, last) == (1, 8) and tau[middle] in (8.0, 16.0)
    assert figures.transient_frames(tau[:3], ["HC"] * 3, [1, 1, 1]) == (0, 1, 2)


def test_kinetic_colours_are_energy_over_the_mean():
    velocity = np.array([[1.0, 0.0], [0.0, 2.0], [1.0, 1.0], [0.0, 0.0]])
    colours = figures.kinetic_colours(velocity)  # energies 1, 4, 2, 0 over the mean 7/4
    assert colours[:3] == pytest.approx([4 / 7, 16 / 7, 8 / 7])
    assert colours[3] == pytest.approx(1e-2)  # clipped to the colour scale


class FakeResult:
    attrs = {"git_commit": "0" * 40, "freecool_version": "0.1.0", "case": "[system]\n", "unrelated": 1.0}


def test_summary_carries_series_and_provenance(tmp_path):
    path = str(tmp_path / "figure.h5")
    summary = figures.Summary(path, "fig", "a claim")
    summary.series("a/b", {"state": np.str_("CL"), "tau": 2.0}, FakeResult(), tau=np.arange(100.0),
                   state=np.array(["HC", "CL"]))
    assert not os.path.exists(path)  # written under the partial name until closed
    summary.close()
    with h5py.File(path, "r") as f:
        group = f["a/b"]
        assert group.attrs["git_commit"] == "0" * 40 and group.attrs["state"] == "CL"
        assert "unrelated" not in group.attrs
        assert np.array_equal(group["tau"][()], np.arange(100.0))
        assert [s.decode() for s in group["state"][()]] == ["HC", "CL"]
        assert f.attrs["paper_claim"] == "a claim"


def test_ratio_to_a_reference_interpolates_it_in_log_and_drops_samples_outside():
    tau = np.array([0.5, 1.0, 3.0, 10.0, 40.0])
    reference_tau = np.array([1.0, 10.0, 30.0])
    reference = 2.0 * reference_tau ** -2.0  # a power law: exact under log-log interpolation
    at, ratio = figures.ratio_to(tau, 3.0 * tau ** -1.0, reference_tau, reference)
    assert np.array_equal(at, [1.0, 3.0, 10.0])
    assert ratio == pytest.approx(1.5 * at)


def test_kurtosis_at_an_inverse_gamma_follows_time_order_and_interpolates_in_log():
    # 1/Gamma falls as time runs: 100, 10, 1, 0.1; the kurtosis rises 3, 4, 6, 9
    x = np.array([100.0, 10.0, 1.0, 0.1])
    y = np.array([3.0, 4.0, 6.0, 9.0])
    assert figures.kurtosis_at(x, y, 10.0) == pytest.approx(4.0)
    assert figures.kurtosis_at(x, y, math.sqrt(10.0)) == pytest.approx(5.0)  # halfway in log
    assert figures.kurtosis_at(x, y, 100.0) == 3.0  # the first sample
    assert math.isnan(figures.kurtosis_at(x, y, 1000.0))  # the run starts below it
    assert math.isnan(figures.kurtosis_at(x, y, 0.01))  # and never gets there


def test_bad_folders_exit_two_naming_them(tmp_path, capsys):
    with pytest.raises(SystemExit) as stop:
        figures.main(["snapshots", str(tmp_path / "absent"), str(tmp_path / "out"), "--name", "x"])
    assert stop.value.code == 2 and "absent: no such run folder" in capsys.readouterr().err
    with pytest.raises(SystemExit) as stop:
        figures.main(["kurtosis-repulsive", str(tmp_path), str(tmp_path / "out")])
    assert stop.value.code == 2 and "holds no freecool result file" in capsys.readouterr().err
    with pytest.raises(SystemExit) as stop:
        figures.main(["cooling-repulsive", str(tmp_path), str(tmp_path / "out")])
    assert stop.value.code == 2 and "takes 3 folders" in capsys.readouterr().err


def test_cooling_exponent_of_haff_a_plateau_and_a_rise():
    tau = np.logspace(-1, 2, 49)  # 16 samples per decade: a quarter decade is 4 samples
    haff = 1e4 / (1.0 + tau) ** 2
    exponent, at = figures.smallest_cooling_exponent(tau, haff, floor=1.0)
    assert exponent == pytest.approx(2.0, rel=1e-9)
    flat = np.where(tau >= 1, 1e4 / 4.0, haff)  # constant from tau = 1 on
    exponent, at = figures.smallest_cooling_exponent(tau, flat, floor=1.0)
    assert exponent == pytest.approx(0.0, abs=1e-12) and at >= 10 ** 0.25
    rise = np.where(tau >= 1, 1e4 / 4.0 * tau, haff)
    assert figures.smallest_cooling_exponent(tau, rise, floor=1.0)[0] < 0.0
    # Below the floor nothing qualifies.
    assert all(math.isnan(x) for x in figures.smallest_cooling_exponent(tau, haff, floor=1e5))
