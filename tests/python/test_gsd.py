"""`freecool export --gsd DIR`: the GSD trajectory read back with gsd.hoomd.open has one frame
per snapshot of particles.h5 (read here with h5py), with the box (Lz = 0 in 2D), N, and
positions that are the HDF5 positions' periodic images in [-L/2, L/2); MDAnalysis opens it."""
import math
import os
import subprocess
import sys

import gsd.hoomd
import h5py
import numpy as np
import pytest

import freecool
from conftest import SOURCE_DIR
from freecool.gsd_export import centred_float32


def stored_snapshots(path):
    """[(time, tau, position, velocity)] of particles.h5 as h5py reads it."""
    with h5py.File(path, "r") as handle:
        return [(g.attrs["time"], g.attrs["tau"], g["position"][()], g["velocity"][()])
                for g in (handle["snapshots"][name] for name in sorted(handle["snapshots"].keys()))]


def check_trajectory(gsd_file, particles_h5, dimension, side):
    snapshots = stored_snapshots(particles_h5)
    with gsd.hoomd.open(str(gsd_file), "rb") as trajectory:
        assert len(trajectory) == len(snapshots)
        for frame, (time, tau, position, velocity) in zip(trajectory, snapshots):
            count = position.shape[0]
            assert frame.particles.N == count
            assert frame.configuration.dimensions == dimension
            lz = side if dimension == 3 else 0.0
            np.testing.assert_allclose(frame.configuration.box, [side, side, lz, 0, 0, 0], rtol=1e-7)
            exported = frame.particles.position.astype(float)
            assert np.all(exported >= -side / 2) and np.all(exported < side / 2)
            if dimension == 2:
                assert np.all(exported[:, 2] == 0.0)
            # the same point of the periodic box: the difference is a whole number of sides
            difference = exported[:, :dimension] - position
            np.testing.assert_allclose(difference / side, np.round(difference / side), atol=1e-6)
            # below L/2 the coordinate is the stored one (in float32)
            lower = position < side / 2
            np.testing.assert_array_equal(exported[:, :dimension][lower], position.astype(np.float32)[lower])
            np.testing.assert_array_equal(frame.particles.velocity[:, :dimension], velocity.astype(np.float32))
            np.testing.assert_array_equal(frame.particles.diameter, np.ones(count, dtype=np.float32))
            assert frame.log["freecool/time"][0] == time and frame.log["freecool/tau"][0] == tau


def test_export_of_a_2d_run_reads_back(particles_run, tmp_path):
    written = freecool.export_gsd(particles_run.directory, tmp_path / "t.gsd")
    assert written == tmp_path / "t.gsd" and not (tmp_path / "t.gsd.partial").exists()
    side = math.sqrt(400 * math.pi / 4.0 / 0.05)
    check_trajectory(written, particles_run.directory / "particles.h5", 2, side)


def test_export_of_a_3d_run_reads_back(tiny_3d_case, tmp_path):
    run = freecool.run(tiny_3d_case, out=tmp_path / "run", subcommand="particles", options=["--quiet"])
    written = freecool.export_gsd(run.directory)
    assert written == run.directory / "particles.gsd"
    side = (108 * math.pi / 6.0 / 0.05) ** (1.0 / 3.0)  # nu = N pi / (6 L^3)
    check_trajectory(written, run.directory / "particles.h5", 3, side)


def test_export_of_the_demo_reads_back(tmp_path):
    demo = SOURCE_DIR / "cases" / "demo.toml"
    run = freecool.run(demo, out=tmp_path / "demo", subcommand="particles", options=["--quiet"])
    done = subprocess.run([freecool.find_binary(), "export", "--gsd", str(run.directory)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    side = math.sqrt(1600 * math.pi / 4.0 / 0.0578)  # the demo: N = 1600, nu = 0.0578
    check_trajectory(run.directory / "particles.gsd", run.directory / "particles.h5", 2, side)
    assert len(run.particles.snapshots) == 3  # output.snapshots_tau = [0, 1, 10]


def test_the_freecool_command_exports_through_python(particles_run, tmp_path):
    binary = freecool.find_binary()
    output = tmp_path / "by_binary.gsd"
    done = subprocess.run([binary, "export", "--gsd", str(particles_run.directory), "--output", str(output)],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "wrote %s" % output in done.stdout
    check_trajectory(output, particles_run.directory / "particles.h5", 2, particles_run.particles.box.side)
    module = subprocess.run([sys.executable, "-m", "freecool", "export", "--gsd", str(particles_run.directory),
                             "--output", str(tmp_path / "by_module.gsd")], capture_output=True, text=True)
    assert module.returncode == 0, module.stderr
    assert (tmp_path / "by_module.gsd").read_bytes() == output.read_bytes()


def test_export_names_bad_input_with_status_2(tmp_path):
    binary = freecool.find_binary()
    empty = subprocess.run([binary, "export", "--gsd", str(tmp_path)], capture_output=True, text=True)
    assert empty.returncode == 2 and "no particles.h5" in empty.stderr and str(tmp_path) in empty.stderr
    no_format = subprocess.run([binary, "export", str(tmp_path)], capture_output=True, text=True)
    assert no_format.returncode == 2 and "--gsd" in no_format.stderr
    missing = subprocess.run([binary, "export", "--gsd", str(tmp_path / "nowhere")], capture_output=True, text=True)
    assert missing.returncode == 2 and "nowhere" in missing.stderr


def test_a_run_without_snapshots_is_bad_input(tiny_case, tmp_path):
    run = freecool.run(tiny_case, set={"output.snapshots_tau": [], "run.stop_tau": 0.1}, out=tmp_path,
                       subcommand="particles", options=["--quiet"])
    assert run.particles.snapshots == []
    done = subprocess.run([sys.executable, "-m", "freecool", "export", "--gsd", str(tmp_path)],
                          capture_output=True, text=True, env=os.environ)
    assert done.returncode == 2 and "no snapshots" in done.stderr and "output.snapshots_tau" in done.stderr


def test_a_stored_snapshot_box_is_exported(particles_run, tmp_path):
    (tmp_path / "particles.h5").write_bytes((particles_run.directory / "particles.h5").read_bytes())
    with h5py.File(tmp_path / "particles.h5", "r+") as handle:
        for name in handle["snapshots"]:
            handle["snapshots"][name].attrs["box"] = np.array([200.0, 200.0])
    with gsd.hoomd.open(str(freecool.export_gsd(tmp_path)), "rb") as trajectory:
        np.testing.assert_allclose(trajectory[0].configuration.box, [200, 200, 0, 0, 0, 0])


def test_centring_keeps_rounded_coordinates_inside_the_box():
    box = freecool.Box.cube(2, 10.0)
    half_below = np.nextafter(5.0, 0.0)  # rounds to 5.0 in float32
    near_side = np.nextafter(10.0, 0.0)  # rounds to 10.0 in float32
    positions = np.array([[0.0, half_below], [near_side, 5.0], [2.5, 7.5]])
    centred = centred_float32(box, positions)
    assert centred.dtype == np.float32
    assert np.all(centred >= -5.0) and np.all(centred < 5.0)
    np.testing.assert_array_equal(centred[2], [2.5, -2.5])
    assert centred[0, 1] == -5.0 and centred[1, 1] == -5.0


def test_mdanalysis_opens_the_trajectory(particles_run, tmp_path):
    mda = pytest.importorskip("MDAnalysis", reason="Debian python3-mdanalysis (scripts/setup.sh installs it)")
    written = freecool.export_gsd(particles_run.directory, tmp_path / "t.gsd")
    universe = mda.Universe(str(written))
    assert len(universe.atoms) == 400 and len(universe.trajectory) == len(particles_run.particles.snapshots)
    side = particles_run.particles.box.side
    np.testing.assert_allclose(universe.dimensions[:3], [side, side, 0.0], rtol=1e-6)
    universe.trajectory[-1]
    last = particles_run.particles.snapshots[-1].position
    np.testing.assert_allclose(np.mod(universe.atoms.positions[:, :2], side), last, atol=2e-5 * side)
