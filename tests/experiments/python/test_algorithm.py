"""pdrbench.Algorithm: an algorithm with its settings that runs as run() does, clones and pickles."""
import multiprocessing
import pickle

import numpy as np
import pytest

import pdrbench


def test_runs_as_the_free_function(walk_c33):
    rec = pdrbench.load(walk_c33)
    alg = pdrbench.Algorithm("15IEZ+ZARU+MAD", madgwick_beta=0.05, **{"stance.window": 7})
    expected = pdrbench.run("15IEZ+ZARU+MAD", rec, **{"madgwick.beta": 0.05, "stance.window": 7})
    result = alg.run(rec)
    assert np.array_equal(result.position, expected.position) and result.metrics == expected.metrics
    assert (result.parameters["madgwick.beta"], result.parameters["stance.window"]) == (0.05, 7)
    assert alg.parameters["madgwick.beta"] == 0.05


def test_get_and_set_params_keep_what_was_given():
    alg = pdrbench.Algorithm("9IEZ", stance_gyro_threshold=0.5)
    assert alg.get_params() == {"algorithm": "9IEZ", "params_file": None, "stance_gyro_threshold": 0.5}
    assert alg.set_params(stance_gyro_threshold=0.7, **{"madgwick.beta": 0.04}) is alg
    assert alg.parameters["stance.gyro_threshold"] == 0.7 and alg.parameters["madgwick.beta"] == 0.04
    assert repr(alg) == "pdrbench.Algorithm('9IEZ', stance_gyro_threshold=0.7, **{'madgwick.beta': 0.04})"


def test_bad_settings_raise_when_set_and_change_nothing():
    with pytest.raises(ValueError, match="9IEZ has no parameter 'stance_nope'"):
        pdrbench.Algorithm("9IEZ", stance_nope=1.0)
    with pytest.raises(ValueError, match="unknown algorithm"):
        pdrbench.Algorithm("NOPE")
    alg = pdrbench.Algorithm("9IEZ", madgwick_beta=0.05)
    with pytest.raises(ValueError, match="madgwick.beta"):
        alg.set_params(madgwick_beta=-1.0)
    with pytest.raises(TypeError, match="parameter madgwick.beta takes a number"):
        alg.set_params(madgwick_beta=[0.1])
    assert alg.get_params()["madgwick_beta"] == 0.05


def test_sklearn_clone_gives_an_equal_independent_object():
    base = pytest.importorskip("sklearn.base")
    alg = pdrbench.Algorithm("15IEZ+ZARU+RTS", stance_threshold=2e5, **{"ekf.sigma_zupt": 0.02})
    copy = base.clone(alg)  # sklearn checks that the constructor keeps every argument as given
    assert copy is not alg and copy == alg and copy.get_params() == alg.get_params()
    copy.set_params(stance_threshold=3e5)
    assert alg.get_params()["stance_threshold"] == 2e5


def run_in_worker(job):
    alg, path = job
    return alg.run(pdrbench.load(path)).metrics["EP"]


def test_pickles_into_a_process_pool(walk_c33):
    algs = [pdrbench.Algorithm("15IEZ+ZARU", stance_gyro_threshold=g) for g in (0.5, 0.6)]
    assert pickle.loads(pickle.dumps(algs[0])) == algs[0]
    with multiprocessing.get_context("spawn").Pool(2) as pool:
        in_pool = pool.map(run_in_worker, [(a, walk_c33) for a in algs])
    rec = pdrbench.load(walk_c33)
    assert in_pool == [a.run(rec).metrics["EP"] for a in algs]
    assert in_pool[0] != in_pool[1]  # the settings travelled with the objects
