"""pdrbench.sweep and pdrbench.simulate give what `pdrbench run` and `pdrbench simulate` give."""
import json
from pathlib import Path

import numpy as np
import pytest

import pdrbench
from conftest import cli

SWEEP = """name: small
datasets:
  - kind: simulated
    walks: 3          # per configuration
    seed: 7
    imus: [1, 2]
algorithms:
  - {label: 9IEZ, id: 9IEZ}
  - {label: ZARU-tight, id: 15IEZ+ZARU, parameters: {stance.gyro_threshold: 0.5}}   # rad/s
configurations: [C03, C33]
statistics:
  outliers: {rule: mean_sd, k: 3}
outputs:
  figures: false
"""


def without_provenance(results):
    return {k: v for k, v in results.items() if k != "provenance"}


def test_sweep_equals_the_run_command(tmp_path):
    config = tmp_path / "small.yaml"
    config.write_text(SWEEP)
    cli("run", config, "--out", tmp_path / "cli", "--threads", 2)
    expected = json.loads((tmp_path / "cli" / "results.json").read_text())
    results = pdrbench.sweep(str(config), out=str(tmp_path / "py"), threads=1)
    assert without_provenance(results) == without_provenance(expected)
    assert len(results["walks"]) == 3 * 2 * 2 * 2
    written = json.loads((tmp_path / "py" / "results.json").read_text())
    assert without_provenance(written) == without_provenance(expected)
    assert (tmp_path / "py" / "tables.md").exists()
    assert pdrbench.sweep(str(config))["walks"] == results["walks"]  # without out: nothing written, same walks


def test_walks_frame(tmp_path):
    pandas = pytest.importorskip("pandas")
    config = tmp_path / "small.yaml"
    config.write_text(SWEEP)
    results = pdrbench.sweep(str(config))
    frame = pdrbench.walks_frame(results)
    assert isinstance(frame, pandas.DataFrame) and len(frame) == len(results["walks"])
    assert list(frame["EP"]) == [w["EP"] for w in results["walks"]]
    means = frame.groupby(["algorithm", "config"])["EP"].mean()
    assert means.loc[("9IEZ", "C33")] == pytest.approx(np.mean([w["EP"] for w in results["walks"]
                                                               if (w["algorithm"], w["config"]) == ("9IEZ", "C33")]))


def test_simulate_equals_the_simulate_command(tmp_path):
    cli("simulate", "--config", "C03", "--walks", 2, "--seed", 3, "--out", tmp_path)
    recordings = pdrbench.simulate("C03", walks=2, seed=3, imu=2)
    assert len(recordings) == 2
    for index, rec in enumerate(recordings, start=1):
        path = tmp_path / f"conf-0303-sim3-{index:02d}.csv"
        written = pdrbench.load(str(path), imu=2)
        assert rec.id == written.id and rec.config == written.config == "C03"
        for name in ("t", "accel", "gyro"):
            assert np.array_equal(getattr(rec, name), getattr(written, name))
        truth = json.loads(Path(str(path) + ".truth.json").read_text())
        assert rec.true_length_m == truth["true_length_m"] == 22.1
        assert rec.scalars["strides"] == truth["strides"]
        assert rec.scalars["speed_mps"] == pytest.approx(truth["speed_mps"], rel=5e-10)  # written with 10 digits
        assert isinstance(rec.truth, pdrbench.TrajectoryTruth) and rec.truth.kind == "trajectory"
        assert rec.truth.per_imu_sample and rec.truth.z_up
        rows = np.array(truth["trajectory"]["rows"])
        assert rec.truth.position.shape == (len(rec), 3)
        assert np.array_equal(rec.truth.t, rec.t)  # on the IMU's clock, sample by sample
        # the truth file writes 6 significant digits (sim_writer.cpp): half a unit of the 6th digit
        np.testing.assert_allclose(rec.truth.t - rec.t[0], rows[:, 0], rtol=5e-6, atol=1e-12)
        np.testing.assert_allclose(rec.truth.position, rows[:, 1:], rtol=5e-6, atol=1e-9)
    truth = recordings[0].truth
    del recordings, rec
    assert truth.position.shape[1] == 3  # the truth keeps its recording alive


def test_simulated_walks_run_as_in_the_sweep(tmp_path):
    config = tmp_path / "small.yaml"
    config.write_text(SWEEP)
    results = pdrbench.sweep(str(config))
    for rec in pdrbench.simulate("C33", walks=3, seed=7, imu=1):
        walk = next(w for w in results["walks"] if w["walk"] == rec.id and w["algorithm"] == "ZARU-tight")
        metrics = pdrbench.run("15IEZ+ZARU", rec, **{"stance.gyro_threshold": 0.5}).metrics
        assert (metrics["EP"], metrics["ED"]) == (walk["EP"], walk["ED"])


def test_bad_simulate_arguments():
    with pytest.raises(ValueError, match="unknown configuration 'C4'"):
        pdrbench.simulate("C4")
    with pytest.raises(ValueError, match="walks must be 1 .. 99"):
        pdrbench.simulate("C33", walks=0)
