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


def write_format(path, rate_hz, dt, use_timestamps):
    """A format description (datasets/catalog/format_file.hpp) of write_si_csv's layout with a step."""
    path.write_text("header: true\ntime: {column: t, unit: s}\n"
                    "accel: {columns: [ax, ay, az], unit: m/s^2}\ngyro: {columns: [gx, gy, gz], unit: rad/s}\n"
                    f"nominal_rate: {rate_hz!r}\nalgorithm:\n  dt: {dt!r}\n"
                    f"  time.use_timestamps: {'true' if use_timestamps else 'false'}\n")
    return path


def median_step(t):
    """The nominal step a recording takes from its t: the middle positive step (upper middle)."""
    steps = np.sort(np.diff(t)[np.diff(t) > 0])
    return steps[steps.size // 2]


def test_arrays_with_t_integrate_as_a_csv_with_that_time_column(tmp_path, walk_c33):
    real = pdrbench.load(walk_c33)  # the prototype's own clock: steps of 10 ms with jitter
    t, accel, gyro = real.t.copy(), real.accel.copy(), real.gyro.copy()
    step = median_step(t)
    assert step == pytest.approx(0.01, abs=1e-9)  # the ms clock of a 100 Hz logger
    write_si_csv(tmp_path / "walk.csv", t, accel, gyro)
    fmt = write_format(tmp_path / "timed.yaml", 1.0 / step, step, True)
    from_file = pdrbench.load(tmp_path / "walk.csv", format=str(fmt))  # a pathlib.Path works as a str does
    from_arrays = pdrbench.Recording(t, accel, gyro)
    assert from_arrays.format is None and from_arrays.rate_hz == 1.0 / step
    for name in ("t", "accel", "gyro"):
        assert np.array_equal(getattr(from_file, name), getattr(from_arrays, name))
    for algorithm in ("9IEZ", "15IEZ+ZARU+MAD", "PYSHOE"):
        a, b = pdrbench.run(algorithm, from_file), pdrbench.run(algorithm, from_arrays)
        assert np.array_equal(a.position, b.position)
        notes_a, notes_b = a.metrics.pop("settings_not_applied"), b.metrics.pop("settings_not_applied")
        assert without_source(a.metrics) == without_source(b.metrics)
        assert b.metrics["file"] == "arrays" and b.metrics["format"] is None
        # a setting PyShoe's INS has no parameter for is named, for the file's format and the arrays alike
        expected = [] if algorithm != "PYSHOE" else ["time.use_timestamps = true not applied: PYSHOE has no such parameter"]
        assert notes_a == ["format timed: " + n for n in expected] and notes_b == ["the recording's settings: " + n for n in expected]
        assert b.metrics["time_steps"]["nominal_dt_s"] == b.parameters["dt"] == step
        # PyShoe's INS always takes its fixed step (it has no timestamp policy); the IEZ filters integrate over t
        assert b.metrics["time_steps"]["use_timestamps"] == (algorithm != "PYSHOE")
    # the recorded steps matter: the same samples at a fixed step end elsewhere
    fixed = pdrbench.Recording(accel=accel, gyro=gyro, rate_hz=1.0 / step)
    assert not np.array_equal(pdrbench.run("9IEZ", fixed).position, pdrbench.run("9IEZ", from_arrays).position)


def test_arrays_without_t_take_a_fixed_step_from_rate_hz(walk_c33):
    real = pdrbench.load(walk_c33)  # the prototype's format integrates at a fixed 0.01 s
    fixed = pdrbench.Recording(accel=real.accel, gyro=real.gyro, rate_hz=100.0)
    assert np.array_equal(fixed.t, np.arange(len(real)) / 100.0) and fixed.rate_hz == 100.0
    for algorithm in ("9IEZ", "15IEZ+ZARU+MAD"):
        a, b = pdrbench.run(algorithm, real), pdrbench.run(algorithm, fixed)
        assert np.array_equal(a.position, b.position)
        assert (b.parameters["dt"], b.parameters["time.use_timestamps"]) == (0.01, False)


def test_gaitmap_arrays_run_at_their_own_204_8_hz():
    from conftest import dataset
    walk = pdrbench.load(dataset("gaitmap/imu_sample.csv"), format="gaitmap")
    arrays = pdrbench.Recording(walk.t, walk.accel, walk.gyro)
    # t = sample / 204.8 Hz, so every step is 1 / 204.8 s = 5 / 1024 s, exact in binary
    assert arrays.rate_hz == 204.8
    # with the format's own alignment span and window (datasets/formats/catalog_formats.cpp), the same walk
    spans = {"alignment.seconds": 0.6, "stance.window_s": 0.1}
    a, b = pdrbench.run("15IEZ+ZARU+RTS", walk), pdrbench.run("15IEZ+ZARU+RTS", arrays, **spans)
    assert b.parameters["dt"] == 1 / 204.8
    assert np.array_equal(a.position, b.position)
    assert a.metrics["distance_m"] == pytest.approx(40.6, abs=0.05)  # not the 209 m of a 10 ms step


def test_float32_input_equals_float64_converted_by_the_user(walk_c33):
    real = pdrbench.load(walk_c33)
    t32, f32, w32 = real.t.astype(np.float32), real.accel.astype(np.float32), real.gyro.astype(np.float32)
    as32 = pdrbench.Recording(t32, f32, w32)
    as64 = pdrbench.Recording(t32.astype(np.float64), f32.astype(np.float64), w32.astype(np.float64))
    assert np.array_equal(as32.accel, as64.accel) and np.array_equal(as32.t, as64.t)
    assert np.array_equal(pdrbench.run("15IEZ+ZARU", as32).position, pdrbench.run("15IEZ+ZARU", as64).position)


def test_anything_asarray_reads_is_taken(walk_c33):
    pandas = pytest.importorskip("pandas")
    real = pdrbench.load(walk_c33, imu=2)
    n = 400
    t_ms = np.round(real.t[:n] * 1000).astype(np.int64)  # int64 t, in whole ms, converted by np.asarray
    reference = pdrbench.Recording(t_ms.astype(float), real.accel[:n], real.gyro[:n])
    as_lists = pdrbench.Recording(t_ms.tolist(), real.accel[:n].tolist(), real.gyro[:n].tolist())
    columns = {"t": t_ms.astype(float), **{f"a{c}": real.accel[:n, i] for i, c in enumerate("xyz")},
               **{f"g{c}": real.gyro[:n, i] for i, c in enumerate("xyz")}}
    frame = pandas.DataFrame(columns)[["gz", "t", "ax", "gy", "az", "gx", "ay"]]  # any column order
    one_frame = pdrbench.Recording(frame)
    by_columns = pdrbench.Recording(frame["t"], frame, frame)  # accel and gyro picked by name
    for rec in (as_lists, one_frame, by_columns):
        for name in ("t", "accel", "gyro"):
            assert np.array_equal(getattr(rec, name), getattr(reference, name)), name
    without_t = pdrbench.Recording(frame.drop(columns="t"), rate_hz=100.0)
    assert np.array_equal(without_t.t, np.arange(n) / 100.0)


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
        (dict(accel=[["a", "b", "c"]] * 4), TypeError, "accel must be numbers that np.asarray"),
        (dict(gyro=None), TypeError, r"Recording needs accel \(N, 3\) \[m/s\^2\] and gyro"),
        (dict(accel=np.zeros((4, 3)).T), ValueError, r"accel must have shape \(N, 3\), got \(3, 4\)"),
        (dict(t=np.zeros((4, 1))), ValueError, r"t must have shape \(N,\), got \(4, 1\)"),
        (dict(gyro=np.zeros((5, 3))), ValueError, "gyro has 5 rows, t has 4"),
        (dict(t=np.zeros(0), accel=np.zeros((0, 3)), gyro=np.zeros((0, 3))), ValueError, "t is empty"),
        (dict(gyro=np.where(np.arange(12).reshape(4, 3) == 7, np.nan, 0.0)), ValueError, r"gyro\[2, 1\] is not finite: nan"),
        (dict(t=np.array([0.0, 0.01, np.inf, 0.03])), ValueError, r"t\[2\] is not finite: inf"),
        (dict(t=np.array([0.03, 0.02, 0.01, 0.0])), ValueError, r"t must increase: t\[1\] = 0.02 after t\[0\] = 0.03"),
        (dict(t=np.array([0.0, 0.01, 0.01, 0.02])), ValueError, r"t must increase: t\[2\] = 0.01 after t\[1\] = 0.01"),
        (dict(t=None), ValueError, "give t .* or rate_hz"),
        (dict(rate_hz=-100.0), ValueError, "rate_hz must be a positive rate in Hz, got -100.0"),
        (dict(t=None, accel=np.zeros((4, 3)), rate_hz=0.0), ValueError, "rate_hz must be a positive rate"),
        (dict(t=np.zeros(1), accel=np.zeros((1, 3)), gyro=np.zeros((1, 3))), ValueError, "one sample has no time step"),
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
