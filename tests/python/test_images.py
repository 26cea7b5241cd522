"""Image counts of the particle snapshots: `snapshot.image` is particles.h5's dataset, GSD's
`particles/image` gives the same unwrapped positions as the HDF5 snapshot (its counts differ
from the stored ones only by the side centring takes off), and the unwrapped mean-square
displacement of a dilute gas over a time much shorter than the mean free time is the
ballistic <v^2> t^2 of the snapshot's velocities."""
import gsd.hoomd
import h5py
import numpy as np
import pytest

import freecool
from conftest import write_case

# 2D, N = 400 at nu = 0.002 (L ~ 400, mean free path ~ 140 diameters), nearly elastic (tau
# stays 0 in an elastic run, which has no snapshot clock): snapshots at tau = 0 and 3e-4,
# after about 0.07 collisions per particle, when a few particles have crossed a face of the box.
DILUTE_CASE = """\
[system]
dimension = 2
particles = 400
packing_fraction = 0.002
restitution = 0.99
[preparation]
equilibration_collisions = 5
[run]
stop_tau = 3e-4
[output]
snapshots_tau = [0, 3e-4]
"""


@pytest.fixture(scope="module")
def dilute_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("dilute")
    case = write_case(folder, "dilute.toml", DILUTE_CASE)
    return freecool.run(case, out=folder / "run", subcommand="particles", options=["--quiet"])


def test_snapshot_images_are_the_files_integer_datasets(dilute_run):
    with h5py.File(dilute_run.directory / "particles.h5", "r") as handle:
        for snapshot in dilute_run.particles.snapshots:
            stored = handle[snapshot.group]["image"]
            assert stored.dtype.kind == "i" and stored.shape == snapshot.position.shape
            units = stored.attrs["units"]
            assert "box sides" in (units.decode() if isinstance(units, bytes) else units)
            np.testing.assert_array_equal(snapshot.image, stored[()])
            side = np.asarray(snapshot.box.lengths)
            np.testing.assert_array_equal(snapshot.unwrapped, snapshot.position + stored[()] * side)
    first = dilute_run.particles.snapshots[0]
    assert np.all(first.image == 0)  # counted from the prepared state


def test_ballistic_mean_square_displacement_at_short_times(dilute_run):
    first, last = dilute_run.particles.snapshots
    time = last.time - first.time
    collisions = dilute_run.particles.timeseries["collisions_per_particle"][-1]
    assert collisions < 0.1  # t is a small fraction of the mean free time
    crossed = np.any(last.image != first.image, axis=1)
    assert crossed.sum() >= 5  # the premise: some particles went through a face of the box
    displacement = last.unwrapped - first.unwrapped
    squared_speed = float((first.velocity ** 2).sum(axis=1).mean())
    msd = float((displacement ** 2).sum(axis=1).mean())
    # Free flight gives <|v|^2> t^2 exactly; the few particles that collided (about one in
    # fifteen) were turned, which lowers it by a few per cent. A miscounted crossing would add
    # L^2 / N ~ 400 to a ballistic MSD of order 100.
    assert msd == pytest.approx(squared_speed * time ** 2, rel=0.05)
    # Particles that crossed a face in free flight moved by exactly v t.
    free = np.all(np.isclose(displacement, first.velocity * time, rtol=1e-9, atol=1e-9), axis=1)
    assert (free & crossed).sum() >= 10


def test_gsd_images_give_the_snapshots_unwrapped_positions(dilute_run, tmp_path):
    written = freecool.export_gsd(dilute_run.directory, tmp_path / "t.gsd")
    snapshots = dilute_run.particles.snapshots
    with gsd.hoomd.open(str(written), "rb") as trajectory:
        assert len(trajectory) == len(snapshots)
        for frame, snapshot in zip(trajectory, snapshots):
            side = snapshot.box.side
            image = frame.particles.image
            assert image.dtype == np.int32 and image.shape == (snapshot.particles, 3)
            assert np.all(image[:, 2] == 0)
            # GSD centres positions in [-L/2, L/2): coordinates stored at >= L/2 moved down by
            # one side, and their image count went up by one.
            moved = frame.particles.position[:, :2].astype(float) < snapshot.position - side / 4
            np.testing.assert_array_equal(image[:, :2], snapshot.image + moved)
            unwrapped = frame.particles.position[:, :2].astype(float) + image[:, :2] * side
            np.testing.assert_allclose(unwrapped, snapshot.unwrapped, rtol=0, atol=1e-6 * side)
    last = trajectory_images(written)[-1]
    assert np.any(last[:, :2] != 0)


def trajectory_images(path):
    with gsd.hoomd.open(str(path), "rb") as trajectory:
        return [frame.particles.image.copy() for frame in trajectory]


def test_a_snapshot_without_image_counts_has_no_unwrapped_positions(dilute_run, tmp_path):
    copy = tmp_path / "particles.h5"
    copy.write_bytes((dilute_run.directory / "particles.h5").read_bytes())
    with h5py.File(copy, "r+") as handle:
        del handle["snapshots/0001/image"]
    snapshot = freecool.read_result(copy).snapshots[1]
    assert snapshot.image is None
    with pytest.raises(ValueError, match="no image counts"):
        snapshot.unwrapped
    # GSD frames inherit frame 0's chunks: with one snapshot short of counts, none are written
    # and every frame reads GSD's default 0.
    for frame_images in trajectory_images(freecool.export_gsd(tmp_path)):
        assert np.all(frame_images == 0)
