"""The report scripts' readings of the figure observables (comparisons/report/): the
compressibility p/(n T_g) divides the window-averaged pressure by the window's mean T_g,
exact on Haff's law; the well width omega_p at which the kinetic-energy bump appears is
interpolated between the last width without and the first with a bump; the bump figure is
drawn from a sweep's points."""
import sys

import numpy as np

from conftest import SOURCE_DIR

sys.path.insert(0, str(SOURCE_DIR / "comparisons" / "report"))
import phase_diagram  # noqa: E402
import report_common  # noqa: E402
from freecool.tables import Table  # noqa: E402


def test_compressibility_is_exact_on_haffs_law():
    tau = np.concatenate(([0.0], np.logspace(-2, 3, 51)))
    temperature = (1 + tau) ** -2
    density, z = 0.07, 1.12
    # The time average of (1 + tau)^-2 over [a, b] is 1/((1 + a)(1 + b)).
    window = np.concatenate(([1.0], 1 / ((1 + tau[:-1]) * (1 + tau[1:]))))
    energy = Table("/energy", {"tau": tau, "granular_temperature": temperature, "pressure": density * z * window},
                   {"number_density": density})
    z_tau, measured = report_common.compressibility(energy)
    assert np.array_equal(z_tau, tau[1:])
    assert np.allclose(measured, z, rtol=1e-12, atol=0)


def test_onset_width_interpolates_the_threshold_crossing():
    rows = [(1.1, 1.0, 0.0), (2.0, 1.02, 0.0), (2.5, 1.12, 1.0), (3.0, 1.3, 1.0)]
    assert abs(phase_diagram.onset_width(rows, 0.05) - 2.15) < 1e-12
    assert phase_diagram.onset_width([(1.1, 1.0, 0.0), (2.0, 1.01, 0.0)], 0.05) is None
    assert phase_diagram.onset_width([(1.1, 1.2, 1.0), (2.0, 1.3, 1.0)], 0.05) is None


def points_table(widths, heights, seeds=1):
    count = len(widths)
    arrays = {"restitution": np.full(count, 0.85), "phi": np.full(count, -0.1), "particles": np.full(count, 2000.0),
              "packing_fraction": np.full(count, 0.157), "dimension": np.full(count, 3.0), "width": np.asarray(widths),
              "bump_height": np.asarray(heights), "bump_found": (np.asarray(heights) > 1.05).astype(int)}
    return Table("/points", arrays, {"bump_minimum_rise": 0.05})


def test_bump_against_width_reads_omega_p(tmp_path):
    # Two seeds at 2.0 (mean height 1.02), one unfinished point (-1) left out.
    sweep = {"points": points_table([1.1, 2.0, 2.0, 2.5, 3.0, 3.0], [1.0, 1.01, 1.03, 1.12, 1.3, -1.0])}
    families = phase_diagram.bump_families(sweep)
    (key, rows), = families.items()
    assert [w for w, _, _ in rows] == [1.1, 2.0, 2.5, 3.0]
    assert abs(rows[1][1] - 1.02) < 1e-12
    image, notes = phase_diagram.bump_against_width(sweep, str(tmp_path))
    assert image.startswith("<img")
    assert (tmp_path / "sweep_energy_bump.png").is_file()
    assert "= 2.15" in notes


def test_no_bump_figure_when_the_width_does_not_vary(tmp_path):
    sweep = {"points": points_table([1.5, 1.5], [1.0, 1.2])}
    assert phase_diagram.bump_against_width(sweep, str(tmp_path)) == ("", "")
