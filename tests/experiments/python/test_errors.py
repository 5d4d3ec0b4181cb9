"""What exits 2 on the command line raises ValueError with the same message."""
import pytest

import pdrbench
from conftest import cli_error


def raised(call, *args, **kwargs):
    with pytest.raises(ValueError) as e:
        call(*args, **kwargs)
    return str(e.value)


def test_malformed_file(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("t,ax,ay,az,gx,gy,gz\n0,0,0,9.8,0,0,0\n0.01,0,zero,9.8,0,0,0\n")
    message = raised(pdrbench.load, str(bad))
    assert message == cli_error("walk", bad)
    assert message.startswith(f"{bad}:3: ")  # file:line


def test_missing_file(tmp_path):
    assert raised(pdrbench.load, str(tmp_path / "none.csv")) == cli_error("walk", tmp_path / "none.csv")


def test_bad_load_options(walk_c33):
    assert raised(pdrbench.load, walk_c33, config="C9") == cli_error("walk", walk_c33, "--config", "C9")
    assert raised(pdrbench.load, walk_c33, format="nonsense") == cli_error("walk", walk_c33, "--format", "nonsense")


@pytest.mark.parametrize(
    "algorithm,params,sets",
    [
        ("NOPE", {}, []),
        ("9IEZ", {"madgwick.bta": 0.1}, ["--set", "madgwick.bta=0.1"]),
        ("9IEZ", {"madgwick.beta": "abc"}, ["--set", "madgwick.beta=abc"]),
        ("9IEZ", {"madgwick.beta": -1.0}, ["--set", "madgwick.beta=-1.0"]),
        ("9IEZ", {"stance.window": 2.5}, ["--set", "stance.window=2.5"]),
        ("9IEZ", {"madgwick.feedback": 2}, ["--set", "madgwick.feedback=2"]),
    ],
)
def test_bad_algorithm_or_parameter(walk_c33, algorithm, params, sets):
    rec = pdrbench.load(walk_c33)
    assert raised(pdrbench.run, algorithm, rec, params=params) == cli_error("walk", walk_c33, "-a", algorithm, *sets)


def test_bad_parameter_file(tmp_path, walk_c33):
    params = tmp_path / "params.yaml"
    params.write_text("9IEZ:\n  stance.gyro_threshold: 0.5\n  stance.nope: 1\n")
    message = raised(pdrbench.run, "9IEZ", pdrbench.load(walk_c33), params_file=str(params))
    assert message == cli_error("walk", walk_c33, "--params", params)
    assert message.startswith(f"{params}:3: ")


def test_a_parameter_of_another_type_is_a_type_error(walk_c33):
    with pytest.raises(TypeError, match="parameter madgwick.beta takes a number"):
        pdrbench.run("9IEZ", pdrbench.load(walk_c33), **{"madgwick.beta": [0.1]})


def test_a_failed_run(tmp_path):
    short = tmp_path / "short.csv"
    short.write_text("t,ax,ay,az,gx,gy,gz\n" + "".join(f"{k * 0.01},0,0,9.81,0,0,0\n" for k in range(5)))
    message = raised(pdrbench.run, "15IEZ+ZARU", pdrbench.load(str(short)))
    assert message == cli_error("walk", short, "-a", "15IEZ+ZARU")
    assert message.startswith(f"{short}: 15IEZ+ZARU failed: ")


def test_bad_sweep_config(tmp_path):
    config = tmp_path / "bad.yaml"
    config.write_text("name: bad\ndatasets:\n  - kind: simulated\n    walkz: 2\nalgorithms: [{label: a, id: 9IEZ}]\n"
                      "configurations: [C33]\n")
    message = raised(pdrbench.sweep, str(config))
    assert message == cli_error("run", config, "--out", tmp_path / "out")
    assert message.startswith(f"{config}:4: ")
