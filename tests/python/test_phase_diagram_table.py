"""comparisons/report/phase_diagram_table.py: Gamma = |phi|/T_g between samples of a power-law
cooling (where log-log interpolation is exact), and the table of a constructed sweep.h5."""
import sys

import h5py
import numpy as np
import pytest

from conftest import SOURCE_DIR

sys.path.insert(0, str(SOURCE_DIR / "comparisons" / "report"))
import phase_diagram_table as table  # noqa: E402


def test_gamma_between_samples_of_a_power_law_is_exact():
    tau = np.array([0.0, 1.0, 10.0, 100.0])
    temperature = np.array([1.0, 1.0, 1e-2, 1e-4])  # T = tau^-2 from tau = 1 on
    for when in (1.0, 3.0, 31.6, 100.0):
        assert table.gamma_at(tau, temperature, -1e-3, when) == pytest.approx(1e-3 * when**2, rel=1e-12)
    assert table.gamma_at(tau, temperature, 0.0, 50.0) == 0.0
    assert table.gamma_at(tau, temperature, 1e-3, 0.0) == pytest.approx(1e-3)


def test_table_of_a_constructed_sweep(tmp_path):
    path = tmp_path / "sweep.h5"
    with h5py.File(path, "w") as f:
        points = f.create_group("points")
        points["name"] = np.array([b"a", b"b"])
        points["phi"] = np.array([1e-3, -1e-4])
        points["restitution"] = np.array([0.9, 0.6])
        points["seed"] = np.array([1, 2])
        points["final_state"] = np.array([b"HC", b"CL"])
        for name, states, starts in (("a", [b"HC", b"SS", b"HC"], [0.0, 1.0, 100.0]), ("b", [b"HC", b"CL"], [0.0, 10.0])):
            point = points.create_group(name)
            point["tau"] = np.array([0.0, 1.0, 10.0, 100.0, 1000.0])
            point["granular_temperature"] = np.array([1.0, 1.0, 1e-2, 1e-4, 1e-6])
            point["sequence/state"] = np.array(states)
            point["sequence/start_tau"] = np.array(starts)
    rows = sorted(table.rows(path))
    assert [(r, phi, seed, final) for r, phi, seed, final, *_ in rows] == [(0.6, -1e-4, 2, "CL"), (0.9, 1e-3, 1, "HC")]
    shoulder = rows[1]
    assert shoulder[4] == "HC (tau 0, Gamma 0.001) > SS (tau 1, Gamma 0.001) > HC (tau 100, Gamma 10)"
    assert shoulder[5] == 1000.0 and shoulder[6] == pytest.approx(1e3)
