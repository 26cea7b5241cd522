"""comparisons/report/validation_table.py on constructed comparison.h5 and sweep.h5 files with
known answers: growth rates of exponentials in the collision count, threshold crossings
interpolated in log tau, means and standard errors over seeds, paired onset differences, the
density-PDF distances, and the knob shifts against the seed-to-seed error."""
import math
import os
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

SOURCE_DIR = Path(os.environ.get("FREECOOL_SOURCE_DIR", Path(__file__).resolve().parents[2]))
sys.path.insert(0, str(SOURCE_DIR / "comparisons" / "report"))
import validation_table as table  # noqa: E402

TAU = np.concatenate([[0.0], np.logspace(-2, 2, 21)])
COLLISIONS = 2.0 * np.log1p(TAU)  # a Haff-like clock C(tau)


def test_mean_and_standard_error():
    mean, se, n = table.mean_se([1.0, 2.0, 3.0, float("nan")])
    assert (mean, n) == (2.0, 3) and se == pytest.approx(1.0 / math.sqrt(3.0))
    assert math.isnan(table.mean_se([4.0])[1]) and table.mean_se([])[2] == 0


def test_crossing_is_interpolated_in_log_tau():
    assert table.first_crossing([1.0, 10.0], [1.0, 10.0], 4.0) == pytest.approx(10 ** (1 / 3))
    assert table.first_crossing([0.0, 1.0], [5.0, 6.0], 4.0) == 0.0
    assert math.isnan(table.first_crossing([1.0, 2.0], [1.0, 2.0], 4.0))


def test_growth_rate_of_an_exponential_in_collisions_within_the_window():
    # S = 0.5 exp(0.3 C) up to tau = 5, then flat: the window ends at 5.
    series = np.where(TAU <= 5.0, 0.5 * np.exp(0.3 * COLLISIONS), 0.5 * np.exp(0.3 * 2 * np.log(6)))
    assert table.growth_rate(TAU, series, TAU, COLLISIONS, 5.0) == pytest.approx(0.3, rel=1e-10)
    assert table.growth_rate(TAU, series, TAU, COLLISIONS, float("nan")) < 0.3
    assert math.isnan(table.growth_rate(TAU, series, TAU, COLLISIONS, 0.011))


def test_interpolation_is_exact_for_power_laws():
    values = np.concatenate([[1.0], TAU[1:] ** -0.5])  # the tau = 0 sample is not used
    assert table.interpolate_log(TAU, values, 3.0) == pytest.approx(3.0 ** -0.5, rel=1e-12)
    assert math.isnan(table.interpolate_log(TAU, values, 200.0))


def write_comparison(path, onset_particles, onset_hydro, rates, ks, hydro_growth_tau):
    """A comparison.h5 with the groups validation_table reads. S_kmin grow as
    exp(rate C); q = T/T_Haff = tau^-0.01 (particles), tau^-0.02 (hydro), 1 (theory)."""
    with h5py.File(path, "w") as f:
        f.attrs["engines"] = "particles hydro"
        f.create_group("classification")["tau"] = TAU
        cooling = f.create_group("cooling")
        for name, power in (("particles", 0.01), ("hydro", 0.02), ("theory", 0.0)):
            cooling["%s_tau" % name] = TAU
            cooling["%s_q_haff" % name] = np.concatenate([[1.0], TAU[1:] ** -power])
        onset = f.create_group("onset")
        onset["kind"] = np.array([b"shear", b"clustering"])
        onset["particles_tau"] = np.array(onset_particles)
        onset["hydro_tau"] = np.array(onset_hydro)
        onset["predicted_tau"] = np.array([1.0, -1.0])
        spectra = f.create_group("structure_factor")
        linear = spectra.create_group("linear")
        linear["tau"] = TAU
        linear["collisions_per_particle"] = COLLISIONS
        for group, (density_rate, shear_rate) in rates.items():
            g = spectra.require_group(group)
            if "tau" not in g:
                g["tau"] = TAU
            g["density_kmin"] = 0.5 * np.exp(density_rate * COLLISIONS)
            g["transverse_kmin"] = 0.3 * np.exp(shear_rate * COLLISIONS)
        # The coarse-grained particles jump from 1 to 10 between the samples at tau = 10^0.8
        # and 10: fourfold at 10^(0.8 + 0.2/3) (linear in S, in log tau between the two);
        # the hydro at hydro_growth_tau (a sample).
        coarse = spectra["particles_coarse"]
        del coarse["density_kmin"]
        s = np.ones_like(TAU)
        s[TAU >= 10.0] = 10.0
        coarse["density_kmin"] = s
        hydro = spectra["hydro"]
        del hydro["density_kmin"]
        hydro["density_kmin"] = np.where(TAU >= hydro_growth_tau, 8.0, 2.0)
        pdf = f.create_group("density_pdf")
        pdf["target_tau"] = np.array([0.0, 10.0, 100.0])
        pdf["tau"] = np.array([0.0, 10.0, 100.0])
        pdf["kolmogorov_smirnov"] = np.array([0.0, ks[0], ks[1]])
        pdf["l1_distance"] = np.array([0.0, 2 * ks[0], 2 * ks[1]])
        pdf["particles_mean"] = pdf["hydro_mean"] = np.full(3, 0.05)
        pdf["particles_deviation"] = np.array([0.01, 0.02, 0.04])
        pdf["hydro_deviation"] = np.array([0.01, 0.01, 0.03])


def write_sweep(out, seeds):
    names = ["p%d" % s for s in seeds]
    with h5py.File(out / "sweep.h5", "w") as f:
        points = f.create_group("points")
        points["name"] = np.array([n.encode() for n in names])
        points["restitution"] = np.full(len(seeds), 0.8)
        points["phi"] = np.full(len(seeds), -1e-3)
        points["seed"] = np.array(seeds)
        points["finished"] = np.ones(len(seeds))
    return names


RATES = {"particles": (0.18, 0.20), "hydro": (0.17, 0.24), "particles_coarse": (0.18, 0.2),
         "linear": (0.18, 0.25)}


@pytest.fixture
def sweep(tmp_path):
    names = write_sweep(tmp_path, [1, 2])
    for name, p, h, ks in zip(names, ([1.0, 2.0], [1.5, 3.0]), ([0.8, 1.5], [1.0, 2.0]), ((0.1, 0.3), (0.2, 0.5))):
        (tmp_path / "points" / name).mkdir(parents=True)
        write_comparison(tmp_path / "points" / name / "comparison.h5", p, h, RATES, ks, 1.0)
    return tmp_path


def test_summary_of_a_constructed_sweep(sweep):
    grid = table.read_sweep(sweep)
    assert list(grid) == [(0.8, -1e-3)]
    s = table.summary(grid[(0.8, -1e-3)])
    assert s["seeds"] == 2
    # Paired clustering onset: particles 2, 3; hydro 1.5, 2 -> differences 0.5, 1.
    difference = s["onset"]["clustering"]["difference"]
    assert difference[0] == pytest.approx(0.75) and difference[1] == pytest.approx(0.25)
    assert s["onset"]["shear"]["particles"][0] == pytest.approx(1.25)
    assert math.isnan(s["onset"]["clustering"]["predicted"][0])  # -1: not within the run
    # q up to the particles' mean clustering onset (2.5): tau = 0.25 ... 2.
    assert [row[0] for row in s["q"]] == [0.25, 0.5, 1.0, 2.0]
    tau, particles, hydro, theory = s["q"][-1]
    assert particles[0] == pytest.approx(2 ** -0.01) and hydro[0] == pytest.approx(2 ** -0.02)
    assert theory[0] == pytest.approx(1.0) and particles[1] == pytest.approx(0.0)
    # Rates of the exponentials, within each seed's window.
    assert s["rate"]["density_kmin"]["particles"][0] == pytest.approx(0.18, rel=1e-9)
    assert s["rate"]["transverse_kmin"]["hydro"][0] == pytest.approx(0.24, rel=1e-9)
    assert s["rate"]["density_kmin"]["linear"][0] == pytest.approx(0.18, rel=1e-9)
    # Fourfold growth: the coarse particles at 10^(0.8 + 0.2/3), the hydro at tau = 1.
    assert s["growth_onset"]["coarse"][0] == pytest.approx(10 ** (0.8 + 0.2 / 3))
    assert s["growth_onset"]["hydro"][0] == pytest.approx(1.0)
    # PDF distances: KS at tau = 10 of 0.1 and 0.2.
    tau10, ks10, l110, spread_particles, spread_hydro = s["pdf"][10.0]
    assert ks10[0] == pytest.approx(0.15) and l110[0] == pytest.approx(0.3) and ks10[1] == pytest.approx(0.05)
    assert spread_particles[0] == pytest.approx(0.4) and spread_hydro[0] == pytest.approx(0.2)
    # At tau = 10: coarse S = 10 against the hydro's 8; S_T of both 0.3 exp(rate C).
    tau, density, transverse = s["equal_resolution"][10.0]
    assert tau[0] == pytest.approx(10.0) and density[0] == pytest.approx(10.0 / 8.0)
    assert transverse[0] == pytest.approx(math.exp((0.2 - 0.24) * 2 * math.log(11.0)))


def test_knob_shifts_against_the_seed_to_seed_error(sweep, tmp_path_factory):
    work = tmp_path_factory.mktemp("work")
    # A variant that delays the hydro's clustering onset by 0.1 in both seeds, and one by 2.
    for variant, delay in (("small", 0.1), ("large", 2.0)):
        for name, h in (("p1", [0.8, 1.5]), ("p2", [1.0, 2.0])):
            folder = work / variant / name
            folder.mkdir(parents=True)
            write_comparison(folder / "comparison.h5", [1.0, 2.0] if name == "p1" else [1.5, 3.0],
                             [h[0], h[1] + delay], RATES, (0.1, 0.3), 1.0)
    grid = table.read_sweep(sweep)
    variants = table.read_variants(work, grid, sweep)
    rows = {(v, m): (mean, se, base_se, within, particles_se)
            for v, m, mean, se, base_se, within, particles_se
            in table.knob_table(grid[(0.8, -1e-3)], variants[(0.8, -1e-3)])}
    mean, se, base_se, within, particles_se = rows[("small", "clustering onset")]
    assert mean == pytest.approx(0.1) and base_se == pytest.approx(0.25) and within
    assert particles_se == pytest.approx(0.5)  # particles' onsets 2 and 3
    assert not rows[("large", "clustering onset")][3]
    assert rows[("small", "rate of S(k_min)")][0] == pytest.approx(0.0, abs=1e-12)


def test_main_prints_the_tables(sweep, capsys):
    table.main([str(sweep)])
    text = capsys.readouterr().out
    assert "r = 0.8, phi = -0.001: 2 seeds" in text and "0.75 +- 0.25" in text
    table.main([str(sweep), "--markdown"])
    assert "| 0.8 | -0.001 |" in capsys.readouterr().out
