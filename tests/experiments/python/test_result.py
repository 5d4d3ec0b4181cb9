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
    assert list(frame.columns) == ["pos_x_m", "pos_y_m", "pos_z_m", "vel_x_mps", "vel_y_mps", "vel_z_mps", "stance"]
    assert frame.index.name == "t_s" and np.array_equal(frame.index.to_numpy(), rec.t)
    assert np.array_equal(frame[["pos_x_m", "pos_y_m", "pos_z_m"]].to_numpy(), result.position)
    assert np.array_equal(frame[["vel_x_mps", "vel_y_mps", "vel_z_mps"]].to_numpy(), result.velocity)
    assert frame["stance"].dtype == bool and frame["stance"].sum() == result.metrics["stationary_samples"]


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


def test_aligned_needs_a_trajectory_truth(walk_c33):
    result = pdrbench.run("9IEZ", pdrbench.load(walk_c33))
    with pytest.raises(ValueError, match="no trajectory truth to align the estimate with"):
        result.aligned()
    with pytest.raises(ValueError, match="method must be 'ate'"):
        result.aligned("best")
