"""Parameters keep their types in and out: str choices and names, bools, ints for counts, floats."""
import pytest

import pdrbench
from conftest import cli, dataset


def test_a_shoe_run_says_it_ran_shoe():
    rec = pdrbench.load(dataset("pyshoe-vicon/2017-11-22-11-22-03.mat"))
    counts = {}
    for detector in ("shoe", "paper", "ared"):
        result = pdrbench.run("PYSHOE", rec, **{"stance.detector": detector})
        assert result.parameters["stance.detector"] == detector
        counts[detector] = int(result.stance.sum())
    assert len(set(counts.values())) == 3  # three detectors, three stance counts
    labels = pdrbench.run("PYSHOE", rec, **{"stance.detector": "labels", "stance.labels": "zv_shoe_opt"})
    assert labels.parameters["stance.labels"] == "zv_shoe_opt"


def test_types_of_each_kind(walk_c33):
    p = pdrbench.run("15IEZ+ZARU+MAD", pdrbench.load(walk_c33), **{"time.use_timestamps": True}).parameters
    assert p["time.use_timestamps"] is True and p["stance.detector"] == "paper"
    assert type(p["stance.window"]) is int and type(p["madgwick.beta"]) is float


def cli_defaults():
    """(algorithm, key) -> the default text `pdrbench algorithms -p` prints ("key = value unit ...")."""
    out, algorithm = {}, None
    for line in cli("algorithms", "-p").stdout.splitlines():
        if not line.startswith(" "):
            algorithm = line.split("\t")[0]
            continue
        key, rest = line.strip().split("\t")[0].split(" = ", 1)
        out[(algorithm, key)] = rest.split()[0]
    return out


def test_algorithms_lists_typed_defaults_as_the_cli_does():
    pyshoe = next(a for a in pdrbench.algorithms() if a["id"] == "PYSHOE")["parameters"]
    detector = pyshoe["stance.detector"]
    assert (detector["type"], detector["default"]) == ("choice", "shoe")
    assert "shoe" in detector["choices"] and "labels" in detector["choices"]
    printed = cli_defaults()
    compared = 0
    for a in pdrbench.algorithms():
        for key, info in a["parameters"].items():
            expected = {"bool": bool, "int": int, "float": float, "choice": str, "name": str}[info["type"]]
            assert type(info["default"]) is expected, (a["id"], key)
            text = printed[(a["id"], key)]
            if info["type"] in ("choice", "name"):  # an empty name prints as (none)
                assert (info["default"] or "(none)") == text, (a["id"], key)
            elif info["type"] == "bool":  # the command line prints a switch as 1 / 0 with unit bool
                assert info["default"] == (text == "1"), (a["id"], key)
            else:
                assert float(text) == pytest.approx(info["default"], rel=1e-6), (a["id"], key)  # printed with %g's 6 digits
            compared += 1
    assert compared == len(printed)


def test_a_value_naming_a_number_of_the_recording_takes_that_number():
    rec = pdrbench.load(dataset("pyshoe-vicon/2017-11-22-11-22-03.mat"))
    result = pdrbench.run("PYSHOE", rec, **{"stance.threshold": "G_shoe_opt"})
    assert result.parameters["stance.threshold"] == rec.scalars["G_shoe_opt"]  # as --set stance.threshold=G_shoe_opt
    assert pdrbench.Algorithm("PYSHOE", stance_threshold="G_shoe_opt").run(rec).metrics == result.metrics
