"""pdrbench for Python: the foot-mounted inertial PDR engine, readers, sweeps and statistics.

Arrays are numpy, SI units (m/s^2, rad/s, s, m); parameters are in the field units of
`pdrbench algorithms -p` and `--set key=value`. Bad input raises ValueError with the message the
command line prints before exiting with status 2.
"""
from . import stats
from ._core import (ClosedLoopTruth, FootstepTruth, LengthTruth, Recording, Result, TrajectoryTruth, __version__,
                    algorithms, load, run, simulate, sweep)
from .algorithm import Algorithm

__all__ = ["Algorithm", "ClosedLoopTruth", "FootstepTruth", "LengthTruth", "Recording", "Result", "TrajectoryTruth",
           "algorithms", "load", "run", "simulate", "stats", "sweep", "walks_frame"]


def walks_frame(results):
    """The walks of sweep() results, one row per walk run, as a pandas DataFrame."""
    try:
        import pandas
    except ImportError as e:  # pandas is optional: the rest of the module works without it
        raise ImportError("walks_frame needs pandas (Debian: python3-pandas)") from e
    return pandas.DataFrame(results["walks"])
