"""comparisons/report/shoulder_window_table.py: the density peak of a constructed series, and
the per-tau measures of a constructed comparison against values known by construction."""
import math
import sys

import numpy as np

from conftest import SOURCE_DIR

sys.path.insert(0, str(SOURCE_DIR / "comparisons" / "report"))
import shoulder_window_table as table  # noqa: E402


def test_the_peak_after_the_transient():
    tau = np.array([0.0, 0.05, 0.2, 1.0, 5.0, 20.0])
    density = np.array([1.0, 9.0, 1.5, 3.0, 2.0, 0.5])  # the 9 at tau = 0.05 is before the window
    gamma = np.array([0.1, 0.11, 0.2, 0.6, 1.9, 4.0])
    assert table.density_peak(tau, density, gamma) == (0.6, 3.0)
    assert all(math.isnan(x) for x in table.density_peak(tau[:2], density[:2], gamma[:2]))


def test_measures_follow_the_series_and_gamma_is_phi_over_t():
    tau = np.array([0.0, 0.1, 1.0, 10.0])
    temperature = 1.0 / (1.0 + tau) ** 2
    comparison = {
        "classification": {"tau": tau, "granular_temperature": temperature,
                           "density_enhancement": np.array([1.0, 1.0, 4.0, 16.0]),
                           "shear_enhancement": np.array([1.0, 2.0, 2.0, 2.0])},
        "structure_factor": {"linear": {"tau": tau, "density_enhancement": np.array([1.0, 1.0, 0.5, 0.25]),
                                        "shear_enhancement": np.array([1.0, 1.0, 1.0, 1.0])}},
    }
    m = table.point_measures(comparison, 0.2, [1.0, math.sqrt(10.0)])
    assert math.isclose(m["at"][1.0]["gamma"], 0.2 * 4.0)
    assert math.isclose(m["at"][1.0]["density"], 4.0) and math.isclose(m["at"][1.0]["density_linear"], 0.5)
    # Between samples the series are interpolated in (ln tau, ln value): the geometric mean.
    assert math.isclose(m["at"][math.sqrt(10.0)]["density"], 8.0)
    assert math.isclose(m["at"][math.sqrt(10.0)]["shear"], 2.0)
    assert math.isclose(m["peak"][0], 0.2 * 121.0) and m["peak"][1] == 16.0
    hard = table.point_measures(comparison, 0.0, [1.0])
    assert hard["at"][1.0]["gamma"] == 0.0
