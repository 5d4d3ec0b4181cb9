"""Result.frame() and Result.aligned(): the run as a DataFrame, and in the truth's frame by the
metrics' own alignment (the figures they give back are the metrics the run printed)."""
import numpy as np
import pytest

import pdrbench
from conftest import dataset

pandas = pytest.importorskip("pandas")


def test_frame_is_the_run_indexed_by_time(walk_c33):
    rec = pdrbench.load(walk_c33)
    result = pdrbench.run("15IEZ+ZARU+RTS", rec)
    frame = result.frame()
    assert list(frame.columns) == ["pos_x_m", "pos_y_m", "pos_z_m", "vel_x_mps", "vel_y_mps", "vel_z_mps",
                                   "q_w", "q_x", "q_y", "q_z", "yaw_rad", "stance"]
    assert frame.index.name == "t_s" and np.array_equal(frame.index.to_numpy(), rec.t)
    assert np.array_equal(frame[["pos_x_m", "pos_y_m", "pos_z_m"]].to_numpy(), result.position)
    assert np.array_equal(frame[["vel_x_mps", "vel_y_mps", "vel_z_mps"]].to_numpy(), result.velocity)
    assert frame["stance"].dtype == bool and frame["stance"].sum() == result.metrics["stationary_samples"]


def rotation(q):
    """The rotation matrices of unit quaternions (N, 4), scalar first (Hamilton, body to navigation)."""
    w, x, y, z = q.T
    return np.stack([
        np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], axis=-1),
        np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], axis=-1),
        np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], axis=-1)], axis=1)


def test_attitude_per_sample_is_a_read_only_view_and_the_frames_quaternion(walk_c33):
    rec = pdrbench.load(walk_c33)
    result = pdrbench.run("15IEZ+ZARU+RTS", rec)
    C = result.C_nb
    assert C.shape == (len(rec), 3, 3) and C.dtype == np.float64
    assert not C.flags.writeable and not C.flags.owndata  # the engine's memory
    assert np.shares_memory(C, result.C_nb)
    assert np.array_equal(C[-1], result.C_nb_final)
    # a rotation per sample: C^T C = I to rounding (the engine's 1e-9 bound)
    assert np.abs(np.einsum("kji,kjl->kil", C, C) - np.eye(3)).max() < 1e-9
    frame = result.frame()
    q = frame[["q_w", "q_x", "q_y", "q_z"]].to_numpy()
    assert np.abs(np.linalg.norm(q, axis=1) - 1.0).max() < 1e-12 and (q[:, 0] >= 0).all()
    assert np.abs(rotation(q) - C).max() < 1e-12  # the same rotation, not its inverse
    assert np.allclose(frame["yaw_rad"].to_numpy(), np.arctan2(C[:, 1, 0], C[:, 0, 0]), rtol=0, atol=1e-15)


def wrap(a):
    return (a + np.pi) % (2 * np.pi) - np.pi


def test_aligned_turns_the_attitude_with_the_positions():
    rec = pdrbench.load(dataset("gaitmap/imu_sample.csv"))  # a right-handed motion-capture frame
    result = pdrbench.run("15IEZ+ZARU+RTS", rec)
    aligned, frame = result.aligned(), result.frame()
    # the yaw the fit turned the positions by, read back from them: R_z(psi) (p_k - p_0)
    d_est, d_al = result.position[-1] - result.position[0], result.aligned_position()[-1] - result.aligned_position()[0]
    psi = np.arctan2(d_al[1], d_al[0]) - np.arctan2(d_est[1], d_est[0])
    c, s = np.cos(psi), np.sin(psi)
    Rz = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    q = aligned[["q_w", "q_x", "q_y", "q_z"]].to_numpy()
    assert np.abs(rotation(q) - Rz @ result.C_nb).max() < 1e-9  # psi from two positions: rounding
    assert np.abs(wrap(aligned["yaw_rad"].to_numpy() - frame["yaw_rad"].to_numpy() - psi)).max() < 1e-9
    assert "vel_x_mps" not in aligned.columns


def horizontal(e):
    return np.sqrt((e[:, :2] ** 2).sum(axis=1))


def test_aligned_gaitmap_gives_back_its_ate():
    rec = pdrbench.load(dataset("gaitmap/imu_sample.csv"))  # 100 Hz motion capture beside 204.8 Hz IMU
    result = pdrbench.run("15IEZ+ZARU+RTS", rec)
    aligned = result.aligned()
    truth = np.column_stack([np.interp(rec.t, rec.truth.t, rec.truth.position[:, i]) for i in range(3)])
    e = aligned[["pos_x_m", "pos_y_m", "pos_z_m"]].to_numpy() - truth
    figures = result.metrics["ground_truth"]
    assert np.sqrt((horizontal(e) ** 2).mean()) == pytest.approx(figures["ate_2d_m"], rel=1e-9)  # float sums' order
    assert np.sqrt(((e ** 2).sum(axis=1)).mean()) == pytest.approx(figures["ate_3d_m"], rel=1e-9)
    assert np.array_equal(aligned.index.to_numpy(), rec.t)


def test_aligned_pyshoe_trial_in_its_mirrored_frame_gives_back_ate_and_armse():
    rec = pdrbench.load(dataset("pyshoe-vicon/2017-11-22-11-22-03.mat"))
    assert rec.truth.left_handed and rec.truth.per_imu_sample
    result = pdrbench.run("PYSHOE", rec)
    ate = result.aligned_position("ate") - rec.truth.position
    assert np.sqrt((horizontal(ate) ** 2).mean()) == pytest.approx(result.metrics["ground_truth"]["ate_2d_m"], rel=1e-9)
    pyshoe = result.aligned_position("pyshoe") - rec.truth.position
    # PyShoe's ARMSE 2D: the mean over samples of the RMS over x and y (docs/methods/pyshoe.md s7)
    assert np.sqrt((pyshoe[:, :2] ** 2).mean(axis=1)).mean() == pytest.approx(result.metrics["armse_2d_m"], rel=1e-9)
    assert np.array_equal(result.aligned("pyshoe")[["pos_x_m", "pos_y_m", "pos_z_m"]].to_numpy(),
                          result.aligned_position("pyshoe"))
    # through the mirror no rotation takes the body to the truth's frame: no attitude columns
    for method in ("ate", "pyshoe"):
        assert list(result.aligned(method).columns) == ["pos_x_m", "pos_y_m", "pos_z_m", "stance"]


def test_aligned_needs_a_trajectory_truth(walk_c33):
    result = pdrbench.run("9IEZ", pdrbench.load(walk_c33))
    with pytest.raises(ValueError, match="no trajectory truth to align the estimate with"):
        result.aligned()
    with pytest.raises(ValueError, match="method must be 'ate'"):
        result.aligned("best")
