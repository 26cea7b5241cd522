"""freecool.load on a `freecool compare` folder: every result file is found, each array equals
the file's dataset as h5py reads it, and the numbers obey what the physics fixes independently
(the prepared temperature is T0 = 1 and equals the snapshot's sum v^2 / (D N); the box side
follows from N and nu; the hydro fields keep the mean packing fraction; Haff's law defines
q_haff)."""
import math

import h5py
import numpy as np
import pytest

import freecool

STATES = {"HC", "CL", "SS", "SB"}


def test_load_finds_every_result_of_a_compare_folder(compare_run):
    assert set(compare_run.results) == {"theory", "particles", "hydro", "stability", "comparison", "hydro_initial"}
    assert compare_run.sweep is None
    for result in compare_run.results.values():
        assert result.version and result.created
        assert result.case["system"]["particles"] == 400


def test_particle_time_series_are_the_files_datasets(compare_run):
    series = compare_run.particles.timeseries
    with h5py.File(compare_run.directory / "particles.h5", "r") as handle:
        names = set(handle["timeseries"].keys())
        assert set(series) == names
        for name in names:
            np.testing.assert_array_equal(series[name], handle["timeseries"][name][()])
        assert series.attrs["clock"] == handle["timeseries"].attrs["clock"]
    assert len({len(series[name]) for name in series}) == 1
    assert series.granular_temperature is series["granular_temperature"]


def test_prepared_temperature_is_the_unit_and_the_first_snapshots(compare_run):
    particles = compare_run.particles
    first = particles.snapshots[0]
    velocity = first.velocity
    dimension, count = velocity.shape[1], velocity.shape[0]
    temperature = float((velocity ** 2).sum() / (dimension * count))
    assert first.tau == 0.0
    assert particles.timeseries["tau"][0] == 0.0
    assert particles.timeseries["granular_temperature"][0] == pytest.approx(temperature, rel=1e-12)
    assert temperature == pytest.approx(1.0, rel=1e-9)  # units: the initial temperature T0 = 1
    assert first.granular_temperature == pytest.approx(temperature, rel=1e-12)


def test_snapshots_carry_the_box_of_the_case_and_their_times(compare_run):
    particles = compare_run.particles
    case = particles.case
    side = math.sqrt(400 * math.pi / 4.0 / 0.05)  # nu = N pi / (4 L^2)
    assert particles.box.lengths == pytest.approx((side, side), rel=1e-12)
    with h5py.File(particles.path, "r") as handle:
        names = sorted(handle["snapshots"].keys())
        assert len(particles.snapshots) == len(names)
        for snapshot, name in zip(particles.snapshots, names):
            group = handle["snapshots"][name]
            assert snapshot.time == group.attrs["time"] and snapshot.tau == group.attrs["tau"]
            np.testing.assert_array_equal(snapshot.position, group["position"][()])
            assert snapshot.box.lengths == pytest.approx((side, side), rel=1e-12)
            assert snapshot.box.Lz == 0.0 and snapshot.dimension == 2
            assert snapshot.position.shape == (400, 2)
            assert np.all(snapshot.position >= 0.0) and np.all(snapshot.position < side)
    taus = [s.tau for s in particles.snapshots]
    assert taus == pytest.approx(case["output"]["snapshots_tau"], rel=1e-8)


def test_a_box_stored_with_a_snapshot_is_the_snapshots_box(compare_run, tmp_path):
    copy = tmp_path / "particles.h5"
    copy.write_bytes((compare_run.directory / "particles.h5").read_bytes())
    with h5py.File(copy, "r+") as handle:
        handle["snapshots/0000"].attrs["box"] = np.array([30.0, 40.0])
        handle["snapshots/0001"].attrs["box"] = 50.0
    snapshots = freecool.read_result(copy).snapshots
    assert snapshots[0].box.lengths == (30.0, 40.0)
    assert snapshots[1].box.lengths == (50.0, 50.0)
    assert snapshots[2].box == freecool.read_result(copy).box


def test_hydro_fields_are_grids_that_keep_the_packing_fraction(compare_run):
    hydro = compare_run.hydro
    assert hydro.fields, "compare writes hydro fields"
    with h5py.File(hydro.path, "r") as handle:
        for field in hydro.fields:
            stored = handle["fields/%04d" % field.index]
            assert field.packing_fraction.shape == (8, 8)
            assert field.velocity.shape == (8, 8, 2)
            # x fastest: grid[y, x] is the stored value at index y nx + x
            flat = stored["packing_fraction"][()]
            assert field.packing_fraction[3, 5] == flat[3 * 8 + 5]
            np.testing.assert_array_equal(field.velocity.reshape(-1, 2), stored["velocity"][()])
            assert field.tau == stored.attrs["tau"]
            # periodic finite volumes conserve mass: the mean packing fraction stays nu
            assert field.packing_fraction.mean() == pytest.approx(0.05, rel=1e-10)
            assert np.all(field.granular_temperature > 0)
    assert set(hydro.timeseries) >= {"time", "tau", "granular_temperature", "density_variance"}
    assert hydro.solver["mpi_ranks"] == 1
    assert hydro.box.side == pytest.approx(math.sqrt(400 * math.pi / 4.0 / 0.05), rel=1e-12)


def test_theory_cooling_gives_q_haff_of_haffs_law(compare_run):
    cooling = compare_run.theory.cooling
    tau, temperature = cooling["tau"], cooling["granular_temperature"]
    # q_Haff = T_g / T_Haff with T_Haff = (1 + tau)^-2 (physics.md section 3)
    np.testing.assert_allclose(cooling["q_haff"], temperature * (1.0 + tau) ** 2, rtol=1e-12)
    assert "inverse_gamma" in cooling  # phi != 0
    np.testing.assert_allclose(cooling["inverse_gamma"], temperature / 1e-3, rtol=1e-12)
    assert compare_run.theory.cooling.attrs["steps"] > 0


def test_stability_gives_critical_values_and_lines(compare_run):
    stability = compare_run.stability
    with h5py.File(stability.path, "r") as handle:
        assert stability.critical["r_c_shear"] == handle["critical"].attrs["r_c_shear"]
        assert set(stability.critical) == set(handle["critical"].attrs.keys())
    temperatures = stability.lines["temperatures"]
    np.testing.assert_allclose(temperatures, [1e-3, 1e-4, 1e-5])  # the case's default
    line = stability.lines["paper/theory/well"]
    assert line["phi_c"].shape == (3, 20)  # temperatures x stability.restitution_points
    # phi_c = Gamma*_c(r) T_g, one row per temperature; a well has Gamma* <= 0
    np.testing.assert_allclose(line["phi_c"], line["gamma_star"][None, :] * temperatures[:, None], rtol=1e-12)
    assert np.all(line["gamma_star"] <= 0)
    assert np.all(line["restitution"] > 0) and np.all(line["restitution"] < 1)
    assert set(stability.growth.groups) == {"shear_1", "shear_2", "longitudinal_1", "longitudinal_2"}
    assert stability.dispersion["wave_number"].ndim == 1


def test_comparison_gives_the_reports_classification(compare_run):
    comparison = compare_run.comparison
    classification = comparison.classification
    assert set(classification["state"]) <= STATES
    assert comparison.final_state in STATES | {"none"}
    assert set(classification["persistent_state"]) <= STATES | {"none"}
    with h5py.File(comparison.path, "r") as handle:
        assert comparison.final_state == handle.attrs["final_state"]
        assert comparison.state_sequence == handle.attrs["state_sequence"]
        stored = [s.decode() if isinstance(s, bytes) else s for s in handle["classification/state"][()]]
    assert list(classification["state"]) == stored
    assert comparison.state_sequence.split(">")[-1] == comparison.final_state
    lines = classification["temperature_lines"]
    assert len(lines["state"]) == len(lines["granular_temperature"]) == len(lines["crossing_tau"])
    assert list(classification["sequence/state"])[-1:] == ([comparison.final_state] if comparison.final_state != "none" else [])
    # one classification per analysed particle snapshot
    np.testing.assert_allclose(classification["tau"], [s.tau for s in compare_run.particles.snapshots])
    assert comparison.box == compare_run.particles.box
    for name in ("structure_factor", "clusters", "kurtosis", "cooling", "onset", "hydro_classification"):
        assert getattr(comparison, name) is not None, name
    assert comparison.structure_factor["particles/density"].shape[0] == len(classification["tau"])
    assert list(comparison.clusters.groups)[0] == "0000"


def test_run_case_and_report(compare_run):
    assert compare_run.case["system"]["restitution"] == 0.8
    assert compare_run.case["output"]["snapshots_tau"][0] == 0.0
    assert compare_run.report == compare_run.directory / "report" / "index.html"
    page = compare_run.report.read_text()
    assert "final state <b>%s</b>" % compare_run.comparison.final_state in page
    assert compare_run.hydro_initial["packing_fraction"].mean() == pytest.approx(0.05, rel=1e-10)


def test_load_names_what_is_missing(tmp_path):
    with pytest.raises(FileNotFoundError, match="does not exist"):
        freecool.load(tmp_path / "nowhere")
    with pytest.raises(FileNotFoundError, match="particles.h5"):
        freecool.load(tmp_path)
    with pytest.raises(ValueError, match="not a freecool result file name"):
        freecool.read_result(tmp_path / "other.h5")


def test_partial_files_are_not_results(compare_run, tmp_path):
    (tmp_path / "theory.h5.partial").write_bytes((compare_run.directory / "theory.h5").read_bytes())
    with pytest.raises(FileNotFoundError):
        freecool.load(tmp_path)


def test_tables_name_what_they_hold(compare_run):
    series = compare_run.particles.timeseries
    with pytest.raises(KeyError, match="granular_temperature"):
        series["no_such_series"]
    with pytest.raises(AttributeError):
        series.no_such_series
    assert "tau" in series and "no_such_series" not in series
    lines = compare_run.stability.lines
    assert "paper/theory/well/phi_c" in lines
    assert lines["paper"]["theory"]["well"] is lines["paper/theory/well"]


def test_a_full_comparison_names_both_engines(compare_run):
    comparison = compare_run.comparison
    assert comparison.engines == ("particles", "hydro")
    assert comparison.final_state in STATES | {"none"} and comparison.hydro_final_state in STATES | {"none"}
    assert comparison.energy is not None and "kinetic_energy" in comparison.energy
