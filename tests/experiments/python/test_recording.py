"""pdrbench.Recording: arrays in equal files in, views without copies, inputs checked first."""
import gc

import numpy as np
import pytest

import pdrbench


def write_si_csv(path, t, accel, gyro):
    """The SI format's layout; repr() gives each double's shortest exact text."""
    with open(path, "w") as f:
        f.write("t,ax,ay,az,gx,gy,gz\n")
        for k in range(len(t)):
            f.write(",".join(repr(float(v)) for v in (t[k], *accel[k], *gyro[k])) + "\n")


def without_source(metrics):
    return {k: v for k, v in metrics.items() if k not in ("file", "format")}


def test_arrays_in_equal_a_si_file_in(tmp_path, walk_c33):
    real = pdrbench.load(walk_c33)
    t, accel, gyro = real.t.copy(), real.accel.copy(), real.gyro.copy()
    write_si_csv(tmp_path / "walk.csv", t, accel, gyro)
    from_file = pdrbench.load(tmp_path / "walk.csv")  # a pathlib.Path works as a str does
    from_arrays = pdrbench.Recording(t, accel, gyro)
    assert from_file.format == "si" and from_arrays.format is None
    for name in ("t", "accel", "gyro"):
        assert np.array_equal(getattr(from_file, name), getattr(from_arrays, name))
    for algorithm in ("9IEZ", "15IEZ+ZARU+MAD"):
        a, b = pdrbench.run(algorithm, from_file), pdrbench.run(algorithm, from_arrays)
        assert np.array_equal(a.position, b.position)
        assert without_source(a.metrics) == without_source(b.metrics)
        assert b.metrics["file"] == "arrays" and b.metrics["format"] is None
    # and the prototype file's own counts give the same walk as its SI values
    assert np.array_equal(pdrbench.run("9IEZ", real).position, pdrbench.run("9IEZ", from_arrays).position)


def test_any_memory_layout_reads_the_same_values(walk_c33):
    real = pdrbench.load(walk_c33)
    n = len(real)
    wide = np.zeros((n, 7))  # one interleaved block, read through strided column views
    wide[:, 0], wide[:, 1:4], wide[:, 4:7] = real.t, real.accel, real.gyro
    strided = pdrbench.Recording(wide[:, 0], wide[:, 1:4], wide[:, 4:7])
    fortran = pdrbench.Recording(real.t.copy(), np.asfortranarray(real.accel), np.asfortranarray(real.gyro))
    for rec in (strided, fortran):
        assert np.array_equal(rec.accel, real.accel) and np.array_equal(rec.gyro, real.gyro)
        assert np.array_equal(rec.t, real.t)


def test_views_share_the_recordings_memory_and_keep_it_alive(walk_c33):
    rec = pdrbench.load(walk_c33)
    accel = rec.accel
    assert np.shares_memory(accel, rec.accel)  # each access is a view of the same memory, no copy
    # t, accel, gyro interleaved in the engine's samples: rows of 7 doubles, accel 1 double after t
    row = 7 * 8
    assert rec.t.strides == (row,) and accel.strides == (row, 8) and rec.gyro.strides == (row, 8)
    address = lambda a: a.__array_interface__["data"][0]
    assert address(accel) - address(rec.t) == 8 and address(rec.gyro) - address(accel) == 24
    assert not accel.flags.writeable
    with pytest.raises(ValueError):
        accel[0, 0] = 1.0
    expected = accel.copy()
    result = pdrbench.run("9IEZ", rec)
    position, expected_position = result.position, result.position.copy()
    del rec, result
    gc.collect()
    assert np.array_equal(accel, expected) and np.array_equal(position, expected_position)


def test_recording_fields():
    t = np.arange(5) * 0.01
    rec = pdrbench.Recording(t, np.zeros((5, 3)), np.zeros((5, 3)), config="C03", true_length_m=30.0, id="mine")
    assert (len(rec), rec.config, rec.true_length_m, rec.id, rec.imu, rec.truth) == (5, "C03", 30.0, "mine", 1, None)
    assert rec.clipped == {"accel": 0, "gyro": 0}
    rec.true_length_m = 22.1
    assert rec.true_length_m == 22.1


def test_the_prototype_csv_knows_its_course(walk_c33):
    # the paper's walks: a closed 22.1 m course (datasets::LengthTruth), no labels, no values
    rec = pdrbench.load(walk_c33)
    assert (rec.truth.kind, rec.truth.length_m, rec.truth.closed_loop) == ("length", 22.1, True)
    assert (rec.labels, rec.scalars) == ({}, {})


GOOD = dict(t=np.arange(4) * 0.01, accel=np.zeros((4, 3)), gyro=np.zeros((4, 3)))


@pytest.mark.parametrize(
    "change,error,message",
    [
        (dict(accel=np.zeros((4, 3), dtype=np.float32)), TypeError, "accel must have dtype float64, got float32"),
        (dict(t=np.arange(4)), TypeError, "t must have dtype float64, got int64"),
        (dict(gyro=[[0.0] * 3] * 4), TypeError, "gyro must be a numpy array, got list"),
        (dict(accel=np.zeros((4, 3)).T), ValueError, r"accel must have shape \(N, 3\), got \(3, 4\)"),
        (dict(t=np.zeros((4, 1))), ValueError, r"t must have shape \(N,\), got \(4, 1\)"),
        (dict(gyro=np.zeros((5, 3))), ValueError, "gyro has 5 rows, t has 4"),
        (dict(t=np.zeros(0), accel=np.zeros((0, 3)), gyro=np.zeros((0, 3))), ValueError, "t is empty"),
        (dict(gyro=np.where(np.arange(12).reshape(4, 3) == 7, np.nan, 0.0)), ValueError, r"gyro\[2, 1\] is not finite: nan"),
        (dict(t=np.array([0.0, 0.01, np.inf, 0.03])), ValueError, r"t\[2\] is not finite: inf"),
    ],
)
def test_bad_arrays_raise_before_anything_runs(change, error, message):
    with pytest.raises(error, match=message):
        pdrbench.Recording(**{**GOOD, **change})


def test_bad_recording_options_raise():
    with pytest.raises(ValueError, match="unknown configuration 'C44'"):
        pdrbench.Recording(**GOOD, config="C44")
    with pytest.raises(ValueError, match="true_length_m must be a positive length"):
        pdrbench.Recording(**GOOD, true_length_m=0.0)
