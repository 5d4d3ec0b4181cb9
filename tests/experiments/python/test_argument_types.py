"""An argument of another type is a TypeError naming the argument, what it takes and the type it
got, never pybind11's generic "incompatible function arguments"."""
import re
from pathlib import Path

import numpy as np
import pytest

import pdrbench


@pytest.fixture(scope="module")
def rec():
    return pdrbench.Recording(accel=np.tile([0.0, 0.0, 9.81], (300, 1)), gyro=np.zeros((300, 3)), rate_hz=100.0)


def type_error(call, *args, **kwargs):
    with pytest.raises(TypeError) as e:
        call(*args, **kwargs)
    message = str(e.value)
    assert "incompatible function arguments" not in message
    return message


@pytest.mark.parametrize(
    "kwargs,message",
    [
        (dict(format=123), "format takes a format name or a path to a format file (str or os.PathLike) or None, got int"),
        (dict(config=4.5), "config takes a range configuration name such as 'C33' (str) or None, got float"),
        (dict(config=33), "config takes a range configuration name such as 'C33' (str) or None, got int"),
        (dict(true_length_m="22 m"), "true_length_m takes a length in m (a number) or None, got str"),
        (dict(true_length_m=True), "true_length_m takes a length in m (a number) or None, got bool"),
        (dict(strict_time="yes"), "strict_time takes True or False (a bool), got str"),
        (dict(strict_time=1), "strict_time takes True or False (a bool), got int"),
    ],
)
def test_load(walk_c33, kwargs, message):
    assert type_error(pdrbench.load, walk_c33, **kwargs) == message


def test_load_takes_a_format_file_as_a_path(walk_c33):
    # a PathLike format reaches the format reader (which names the missing file), not a TypeError
    with pytest.raises(ValueError, match="no-such-format.yaml"):
        pdrbench.load(walk_c33, format=Path("no-such-format.yaml"))
    assert pdrbench.load(walk_c33, format="iez", strict_time=np.bool_(False)).format == "iez"


@pytest.mark.parametrize(
    "args,kwargs,message",
    [
        ((42,), {}, "algorithm takes a registered algorithm id (a str, see algorithms()), got int"),
        (("9IEZ",), dict(params=[("dt", 0.01)]), "params takes a dict of parameter names to values in field units "
                                                 "({'stance.threshold': 1e5}), got list"),
    ],
)
def test_run(rec, args, kwargs, message):
    assert type_error(pdrbench.run, *args, rec, **kwargs) == message


def test_run_needs_a_recording():
    message = "recording takes a Recording (from load(), simulate() or Recording(t, accel, gyro)), got {}"
    assert type_error(pdrbench.run, "9IEZ", "walk.csv") == message.format("str")
    assert type_error(pdrbench.run, "9IEZ", None) == message.format("NoneType")


def test_algorithm_object(rec):
    assert type_error(pdrbench.Algorithm, 42) == "algorithm must be a registered id (str), got int"
    assert type_error(pdrbench.Algorithm, "9IEZ", params_file=4.5) == (
        "params_file takes a path to a parameter file (str or os.PathLike) or None, got float")
    with pytest.raises(TypeError, match=re.escape("parameter madgwick.beta takes a number, a bool or a string, got list")):
        pdrbench.Algorithm("9IEZ", madgwick_beta=[0.1])
    assert type_error(pdrbench.Algorithm("9IEZ").run, "walk.csv").startswith("recording takes a Recording")
    a = pdrbench.Algorithm("9IEZ")
    assert type_error(a.set_params, params_file=4.5).startswith("params_file takes a path")
    assert a.params_file is None  # unchanged


@pytest.mark.parametrize(
    "kwargs,message",
    [
        (dict(rate_hz="100"), "rate_hz takes a sample rate in Hz (a number) or None, got str"),
        (dict(rate_hz=100.0, config=3.3), "config takes a range configuration name such as 'C33' (str) or None, got float"),
        (dict(rate_hz=100.0, true_length_m=[22.1]), "true_length_m takes a length in m (a number) or None, got list"),
        (dict(rate_hz=100.0, id=7), "id takes a name for the recording (a str), got int"),
    ],
)
def test_recording(kwargs, message):
    accel, gyro = np.tile([0.0, 0.0, 9.81], (10, 1)), np.zeros((10, 3))
    assert type_error(pdrbench.Recording, accel=accel, gyro=gyro, **kwargs) == message
