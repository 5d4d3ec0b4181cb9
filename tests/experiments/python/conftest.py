"""Fixtures of the Python module's tests: the real walks and the built command line.

Run from the build tree: PYTHONPATH=build/python /usr/bin/python3 -m pytest tests/experiments/python
PDR_SHARED_DIR names the folder with datasets/ (default: ../shared beside the checkout),
PDRBENCH_EXE the command line to compare with (default: pdrbench beside build/python).
"""
import json
import os
import subprocess
from pathlib import Path

import pytest

import pdrbench

REPO = Path(__file__).resolve().parents[3]
SHARED = Path(os.environ.get("PDR_SHARED_DIR", REPO.parent / "shared"))
PDRBENCH = Path(os.environ.get("PDRBENCH_EXE", Path(pdrbench.__file__).resolve().parents[2] / "pdrbench"))


def dataset(relative):
    """A file of the shared datasets; skips the test when the folder is absent."""
    path = SHARED / "datasets" / relative
    if not path.exists():
        pytest.skip(f"{path} not found (set PDR_SHARED_DIR)")
    return str(path)


def cli(*args, check=True):
    """Runs the built pdrbench; returns the completed process."""
    if not PDRBENCH.exists():
        pytest.skip(f"{PDRBENCH} not built (set PDRBENCH_EXE)")
    p = subprocess.run([str(PDRBENCH), *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"pdrbench {' '.join(map(str, args))} exited {p.returncode}: {p.stderr}")
    return p


def cli_json(*args):
    return json.loads(cli(*args).stdout)


def cli_error(*args):
    """The message of a command that must fail with exit code 2, without the "pdrbench: error: " prefix."""
    p = cli(*args, check=False)
    assert p.returncode == 2, (p.returncode, p.stderr)
    last = p.stderr.strip().splitlines()[-1]
    for prefix in ("pdrbench: error: ", "pdrbench: "):
        if last.startswith(prefix):
            return last[len(prefix):]
    return last


@pytest.fixture
def walk_c33():
    return dataset("iez/conf-3333-coleta04-02-06-21-5ds_03.csv")
