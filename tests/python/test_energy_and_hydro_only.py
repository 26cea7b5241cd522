"""`r.particles.energy` is the time series' energies with their sum, and obeys what the physics
fixes independently (kinetic energy D N T_g / 2; kinetic + potential + dissipated stays the
prepared total; the potential energy is phi times a whole number of pairs); a comparison.h5 of
the hydro alone (`compare --no-particles`) gives no particle state (None) and the hydro's state
in `hydro_final_state`."""
import h5py
import numpy as np
import pytest

import freecool

STATES = {"HC", "CL", "SS", "SB", "none"}


def test_energy_table_is_the_time_series_energies(particles_run):
    particles = particles_run.particles
    energy = particles.energy
    assert set(energy) == {"time", "tau", "kinetic_energy", "potential_energy", "total_energy", "energy_dissipated"}
    with h5py.File(particles.path, "r") as handle:
        series = handle["timeseries"]
        for name in ("time", "tau", "kinetic_energy", "potential_energy", "energy_dissipated"):
            np.testing.assert_array_equal(energy[name], series[name][()])
    np.testing.assert_array_equal(energy.total_energy, energy.kinetic_energy + energy.potential_energy)
    assert energy.dataset_attrs["total_energy"]["units"] == energy.dataset_attrs["kinetic_energy"]["units"] == "T0"


def test_energies_obey_the_bookkeeping_of_a_cooling_gas(particles_run):
    particles = particles_run.particles
    energy, series = particles.energy, particles.timeseries
    count, dimension = particles.case["system"]["particles"], particles.case["system"]["dimension"]
    # E_kin = D N T_g / 2 (unit mass, whole system).
    np.testing.assert_allclose(energy.kinetic_energy, 0.5 * dimension * count * series.granular_temperature, rtol=1e-12)
    # Energy lost in collisions is all that leaves: total + dissipated is the prepared total.
    prepared = energy.total_energy[0]
    np.testing.assert_allclose(energy.total_energy + energy.energy_dissipated, prepared, rtol=1e-10)
    assert energy.energy_dissipated[0] == 0.0 and np.all(np.diff(energy.energy_dissipated) >= 0.0)
    assert energy.kinetic_energy[-1] < 0.5 * energy.kinetic_energy[0]  # it cooled (r = 0.8)
    # A square well of depth phi: U = phi x (pairs inside the well), a whole number of pairs.
    phi = particles.case["potential"]["phi"]
    pairs = energy.potential_energy / phi
    np.testing.assert_allclose(pairs, np.round(pairs), atol=1e-6)
    assert np.all(pairs >= 0)


@pytest.fixture(scope="module")
def hydro_only(tiny_case, tmp_path_factory):
    return freecool.run(tiny_case, out=tmp_path_factory.mktemp("hydro_only") / "run", subcommand="compare",
                        options=["--no-particles"])


def test_a_hydro_only_comparison_gives_the_hydros_state_and_no_particle_state(hydro_only):
    comparison = hydro_only.comparison
    assert hydro_only.particles is None and hydro_only.hydro is not None
    with h5py.File(comparison.path, "r") as handle:
        assert "final_state" not in handle.attrs and "classification" not in handle
        stored = handle.attrs["hydro_final_state"]
        stored = stored.decode() if isinstance(stored, bytes) else stored
        sequence = handle.attrs["hydro_state_sequence"]
        sequence = sequence.decode() if isinstance(sequence, bytes) else sequence
    assert comparison.engines == ("hydro",)
    assert comparison.final_state is None and comparison.state_sequence is None
    assert comparison.hydro_final_state == stored and comparison.hydro_final_state in STATES
    assert comparison.hydro_state_sequence == sequence
    assert sequence.split(">")[-1] == stored
    # The hydro's per-sample states end in the final persistent one (or none persisted).
    states = list(comparison.hydro_classification["persistent_state"])
    assert states[-1] == stored
    assert comparison.energy is None
