"""The notebook-style examples run as a user runs them and show what they say."""
import os
import subprocess
import sys

import numpy as np
import pytest

import pdrbench
from conftest import REPO, dataset

EXAMPLES = REPO / "experiments" / "python" / "examples"

# trial, the bound on each algorithm's horizontal ATE after the alignment the plot draws; the
# runs measure 0.236 m (15IEZ+ZARU+RTS) and 0.148 m (PYSHOE) on gaitmap's 40.6 m walk, 0.068 m
# and 0.066 m on the PyShoe trial (docs/usage/python.md)
TRIALS = [("gaitmap/imu_sample.csv", 0.30), ("pyshoe-vicon/2017-11-22-11-22-03.mat", 0.10)]


@pytest.mark.parametrize("relative,bound_m", TRIALS, ids=[t[0].split("/")[0] for t in TRIALS])
def test_estimate_vs_truth_saves_the_plot_and_the_figures(tmp_path, relative, bound_m):
    pandas = pytest.importorskip("pandas")
    pytest.importorskip("matplotlib")
    trial, png = dataset(relative), tmp_path / "plot.png"
    env = {**os.environ, "PYTHONPATH": str(os.path.dirname(os.path.dirname(pdrbench.__file__))), "MPLBACKEND": ""}
    p = subprocess.run([sys.executable, str(EXAMPLES / "estimate_vs_truth.py"), trial, str(png)], capture_output=True,
                       text=True, env=env, timeout=300)
    assert p.returncode == 0, p.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    table = pandas.read_csv(png.with_suffix(".csv"), index_col="algorithm", float_precision="round_trip")
    rec = pdrbench.load(trial)
    for name in ("15IEZ+ZARU+RTS", "PYSHOE"):
        result = pdrbench.run(name, rec)
        assert table.loc[name, "ate_2d_m"] == result.metrics["ground_truth"]["ate_2d_m"]  # the run's own figure
        e = result.aligned_position() - np.column_stack(
            [np.interp(rec.t, rec.truth.t, rec.truth.position[:, i]) for i in range(3)])
        assert np.sqrt((e[:, :2] ** 2).sum(axis=1).mean()) < bound_m, name
