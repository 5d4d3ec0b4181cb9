"""pdrbench.stats: R's reference values, and the numbers `pdrbench stats` prints."""
import json

import pytest

import pdrbench
from conftest import SHARED, cli_json


@pytest.fixture(scope="module")
def reference():
    path = SHARED / "spec" / "stats_reference.json"
    if not path.exists():
        pytest.skip(f"{path} not found")
    return json.loads(path.read_text())


def test_shapiro_matches_r(reference):
    for case in reference["shapiro_wilk"]:
        r = pdrbench.stats.shapiro(case["x"])
        # stats_reference.json: W to 1e-9 absolute, p to 1e-9 absolute or 1e-7 relative
        assert r["n"] == len(case["x"])
        assert r["W"] == pytest.approx(case["W"], abs=1e-9), case["name"]
        assert r["p"] == pytest.approx(case["p"], abs=1e-9, rel=1e-7), case["name"]


def test_welch_matches_r(reference):
    for case in reference["welch"]:
        r = pdrbench.stats.welch(case["a"], case["b"])
        assert r["t"] == pytest.approx(case["t"], abs=1e-9), case["name"]
        assert r["df"] == pytest.approx(case["df"], rel=1e-9), case["name"]
        assert r["p"] == pytest.approx(case["p"], abs=1e-9, rel=1e-7), case["name"]


def write_column(path, values):
    path.write_text("".join(repr(v) + "\n" for v in values))
    return path


A = [0.021, 0.034, 0.018, 0.052, 0.027, 0.019, 0.044]
B = [0.031, 0.036, 0.029, 0.061, 0.025, 0.040, 0.047]


@pytest.mark.parametrize("test", ["shapiro", "welch", "paired", "mannwhitney"])
def test_equals_the_stats_command(tmp_path, test):
    a, b = write_column(tmp_path / "a.txt", A), write_column(tmp_path / "b.txt", B)
    expected = cli_json("stats", test, a) if test == "shapiro" else cli_json("stats", test, a, b)
    r = getattr(pdrbench.stats, test)(*([A] if test == "shapiro" else [A, B]))
    assert {k: r[k] for k in expected} == expected


def test_holm_matches_r():
    # R: p.adjust(c(0.01, 0.02, 0.03, 0.04, 0.05), "holm")
    assert pdrbench.stats.holm([0.01, 0.02, 0.03, 0.04, 0.05]) == pytest.approx([0.05, 0.08, 0.09, 0.09, 0.09], abs=1e-15)
    assert pdrbench.stats.holm([0.04, 0.01]) == pytest.approx([0.04, 0.02], abs=1e-15)


def test_bad_samples_raise_value_error():
    with pytest.raises(ValueError):
        pdrbench.stats.shapiro([1.0, 2.0])
    with pytest.raises(ValueError):
        pdrbench.stats.welch([1.0], [1.0, 2.0])
    with pytest.raises(ValueError, match="paired t-test needs as many values"):
        pdrbench.stats.paired([1.0, 2.0, 3.0], [1.0, 2.0])
