"""pdrbench.load + pdrbench.run give what `pdrbench walk` gives on the same inputs, bit for bit."""
import csv
import json
import warnings

import numpy as np
import pytest

import pdrbench
from conftest import REPO, cli, cli_json, dataset

CASES = [  # file, imu, algorithm, parameters (field units, as --set takes them)
    ("iez/conf-3333-coleta04-02-06-21-5ds_03.csv", 1, "15IEZ+ZARU", {}),
    ("iez/conf-0303-coleta07-22-06-21-10ds_06.csv", 2, "9IEZ+MAD", {"madgwick.beta": 0.05, "stance.window": 7}),
    ("iez/conf-0000-coleta01-02-06-21-5ds_01.csv", 1, "15IEZ+ZARU+MAD", {"time.use_timestamps": True}),
    ("xio/short_walk.csv", 1, "15IEZ+ZARU", {"ekf.sigma_zupt": 0.02}),  # the x-io format's 400 Hz defaults apply
]


def read_trajectory(path):
    """t, N x 3 positions and N x 4 attitude quaternions of walk --trajectory (17 significant
    digits: exact doubles)."""
    with open(path) as f:
        lines = list(csv.reader(f))
    assert lines[0] == ["t", "x", "y", "z", "q_w", "q_x", "q_y", "q_z"]
    a = np.array([[float(v) for v in r] for r in lines[1:]])
    return a[:, 0], a[:, 1:4], a[:, 4:]


@pytest.mark.parametrize("relative,imu,algorithm,params", CASES, ids=[c[2] + "@" + c[0] for c in CASES])
def test_run_equals_walk_command(tmp_path, relative, imu, algorithm, params):
    path = dataset(relative)
    sets = [a for k, v in params.items() for a in ("--set", f"{k}={str(v).lower() if isinstance(v, bool) else v}")]
    p = cli("walk", path, "--imu", imu, "-a", algorithm, *sets, "--trajectory", tmp_path / "traj.csv")
    expected = json.loads(p.stdout)
    t, position, q = read_trajectory(tmp_path / "traj.csv")
    prefix = "pdrbench: warning: "
    expected_warnings = [line[len(prefix):] for line in p.stderr.splitlines() if line.startswith(prefix)]

    rec = pdrbench.load(path, imu=imu)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        result = pdrbench.run(algorithm, rec, **params)
    assert result.metrics == expected  # every key and every number, exactly
    assert [str(w.message) for w in caught] == expected_warnings  # the x-io walk's time-step gaps
    assert result.position.shape == (len(rec), 3)
    assert np.array_equal(rec.t, t)
    assert np.array_equal(result.position, position)
    assert np.array_equal(result.frame()[["q_w", "q_x", "q_y", "q_z"]].to_numpy(), q)  # the same attitude
    assert np.array_equal(result.position[-1], expected["final_position"])
    assert result.stance.sum() == expected["stationary_samples"]
    for key, value in params.items():
        assert result.parameters[key] == value


def test_params_dict_and_file_equal_the_command_line(walk_c33):
    params_file = str(REPO / "configs" / "algorithms.yaml")
    expected = cli_json("walk", walk_c33, "-a", "15IEZ+ZARU+MAD", "--params", params_file, "--set", "madgwick.beta=0.041")
    rec = pdrbench.load(walk_c33)
    result = pdrbench.run("15IEZ+ZARU+MAD", rec, params_file=params_file, params={"madgwick.beta": 0.041})
    assert result.metrics == expected
    # --set comes after the file, as on the command line
    assert result.parameters["madgwick.beta"] == 0.041


def test_load_options_equal_the_command_line(walk_c33):
    expected = cli_json("walk", walk_c33, "--config", "C30", "--true-length", 25, "--format", "iez")
    rec = pdrbench.load(walk_c33, format="iez", config="C30", true_length_m=25.0)
    assert (rec.config, rec.format, rec.true_length_m) == ("C30", "iez", 25.0)
    assert pdrbench.run("9IEZ", rec).metrics == expected


def test_algorithms_lists_the_registry_with_field_units():
    listed = [line.split("\t") for line in __import__("conftest").cli("algorithms").stdout.splitlines()]
    algorithms = pdrbench.algorithms()
    assert [(a["id"], a["description"]) for a in algorithms] == [tuple(x) for x in listed]
    beta = next(a for a in algorithms if a["id"] == "9IEZ+MAD")["parameters"]["madgwick.beta"]
    assert (beta["unit"], beta["default"]) == ("rad/s", 0.033)
