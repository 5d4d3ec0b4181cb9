"""pdrbench.load: the format that fits the header, feet by name, clear errors for wrong types."""
import numpy as np
import pytest

import pdrbench
from conftest import cli_error, dataset


@pytest.mark.parametrize("relative,name", [("gaitmap/imu_sample.csv", "gaitmap"), ("fgo/imuMeasLeft.csv", "fgo"),
                                           ("gdin/SensorConnectData_31.csv", "gdin (layout A)"),
                                           ("xio/short_walk.csv", "xio")])
def test_without_a_format_the_one_that_fits(relative, name):
    path = dataset(relative)
    found = pdrbench.load(path)
    named = pdrbench.load(path, format=name.split(" ")[0])
    assert found.format == named.format == name
    assert np.array_equal(found.accel, named.accel) and found.truth.kind == named.truth.kind


def header_only(tmp_path, header):
    path = tmp_path / "walk.csv"
    path.write_text(header + "\n" + ",".join("0" * len(header.split(","))) + "\n")
    return path


def test_a_header_that_fits_no_format_or_several_is_named_as_the_cli_names_it(tmp_path):
    none = header_only(tmp_path, "time,acc1,acc2,acc3")
    with pytest.raises(ValueError) as e:
        pdrbench.load(none)
    assert str(e.value) == cli_error("walk", none) and "the header fits none of the formats" in str(e.value)
    both = header_only(tmp_path, "t,ax,ay,az,gx,gy,gz,time_index,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z")
    with pytest.raises(ValueError) as e:
        pdrbench.load(both)
    assert str(e.value) == cli_error("walk", both)
    assert str(e.value).endswith("no --format: the header fits formats si, fgo; name one")


def test_feet_by_name():
    path = dataset("gaitmap/imu_sample.csv")
    right = pdrbench.load(path, imu="right")
    assert right.id == "imu_sample.csv#right" and np.array_equal(right.gyro, pdrbench.load(path, imu=2).gyro)
    assert pdrbench.load(path, imu="left").id == "imu_sample.csv#left"
    with pytest.raises(ValueError, match="an fgo file names its foot: this is imuMeasLeft.csv"):
        pdrbench.load(dataset("fgo/imuMeasLeft.csv"), imu="right")


def test_wrong_arguments(walk_c33):
    with pytest.raises(ValueError, match="this format does not know its feet"):
        pdrbench.load(walk_c33, imu="left")
    with pytest.raises(ValueError, match="imu must be 1, 2, 'left' or 'right', got 'up'"):
        pdrbench.load(walk_c33, imu="up")
    with pytest.raises(TypeError, match="imu must be 1, 2, 'left' or 'right', got float"):
        pdrbench.load(walk_c33, imu=1.0)
    with pytest.raises(TypeError, match="path must be a str or os.PathLike, got int"):
        pdrbench.load(3)
    with pytest.raises(TypeError, match="params_file must be a str or os.PathLike, got list"):
        pdrbench.run("9IEZ", pdrbench.load(walk_c33), params_file=["a.yaml"])
