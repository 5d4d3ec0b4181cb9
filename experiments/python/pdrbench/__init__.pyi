# Type hints of the pdrbench package (the bindings live in pdrbench/_core).
from os import PathLike
from typing import Any, TypedDict

import numpy as np
import numpy.typing as npt

from . import stats as stats

__version__: str

Float64Array = npt.NDArray[np.float64]

class ParameterInfo(TypedDict):
    unit: str  # field unit, as configs and --set write it
    default: float  # in that unit
    doc: str

class AlgorithmInfo(TypedDict):
    id: str
    description: str
    parameters: dict[str, ParameterInfo]

class TrajectoryTruth:
    """True positions with their own timestamps (motion capture, simulation)."""
    kind: str  # "trajectory"
    @property
    def t(self) -> Float64Array: ...  # (K,) s, on the IMU's clock
    @property
    def position(self) -> Float64Array: ...  # (K, 3) m, in `frame`
    per_imu_sample: bool  # position k belongs to IMU sample k
    z_up: bool
    frame: str

class FootstepTruth:
    """Measured floor positions of the instrumented foot's footfalls, per stride number."""
    kind: str  # "footsteps"
    stride: list[int]
    @property
    def position(self) -> Float64Array: ...  # (K, 3) m
    frame: str

class ClosedLoopTruth:
    """The foot ends where it started."""
    kind: str  # "closed_loop"

class LengthTruth:
    """Only the walk's length is known."""
    kind: str  # "length"
    length_m: float
    closed_loop: bool

Truth = TrajectoryTruth | FootstepTruth | ClosedLoopTruth | LengthTruth

class Recording:
    """One IMU's recording of one walk. t, accel, gyro are read-only views (no copy)."""
    def __init__(
        self,
        t: Float64Array,
        accel: Float64Array,
        gyro: Float64Array,
        *,
        config: str | None = None,
        true_length_m: float = 22.1,
        id: str = "arrays",
    ) -> None: ...
    @property
    def t(self) -> Float64Array: ...  # (N,) s
    @property
    def accel(self) -> Float64Array: ...  # (N, 3) m/s^2, body frame
    @property
    def gyro(self) -> Float64Array: ...  # (N, 3) rad/s, body frame
    @property
    def id(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def imu(self) -> int: ...
    @property
    def config(self) -> str | None: ...  # "C33"
    @property
    def format(self) -> str | None: ...  # "iez", "xio", "si", a description file; None for arrays
    true_length_m: float
    @property
    def clipped(self) -> dict[str, int]: ...
    @property
    def truth(self) -> Truth | None: ...
    @property
    def labels(self) -> dict[str, npt.NDArray[np.bool_]]: ...  # stored stance labels, True = at rest
    @property
    def scalars(self) -> dict[str, float]: ...
    def __len__(self) -> int: ...

class Result:
    """One algorithm's reconstruction of one recording. Arrays are read-only views (no copy)."""
    @property
    def position(self) -> Float64Array: ...  # (N, 3) m, navigation frame
    @property
    def stance(self) -> npt.NDArray[np.bool_]: ...  # (N,)
    @property
    def b_gyro(self) -> Float64Array: ...  # (N, 3) rad/s, or (0, 3)
    @property
    def b_accel(self) -> Float64Array: ...  # (N, 3) m/s^2, or (0, 3)
    @property
    def P_trace(self) -> Float64Array: ...  # (N,)
    @property
    def C_nb_final(self) -> Float64Array: ...  # (3, 3)
    @property
    def metrics(self) -> dict[str, Any]: ...  # exactly what `pdrbench walk` prints
    @property
    def parameters(self) -> dict[str, float | bool]: ...  # field units
    @property
    def algorithm(self) -> str: ...

def algorithms() -> list[AlgorithmInfo]: ...
def load(
    path: str | PathLike[str],
    format: str = "auto",
    imu: int = 1,
    *,
    config: str | None = None,
    true_length_m: float | None = None,
    strict_time: bool = False,
) -> Recording: ...
def run(
    algorithm: str,
    recording: Recording,
    *,
    params_file: str | PathLike[str] | None = None,
    params: dict[str, float | bool | str] | None = None,
    **kwargs: float | bool | str,
) -> Result: ...
def sweep(config_path: str | PathLike[str], out: str | PathLike[str] | None = None, threads: int = 0) -> dict[str, Any]: ...
def simulate(
    config: str = "C33",
    walks: int = 1,
    seed: int = 1,
    *,
    imu: int = 1,
    regime: str = "seed",
    length_m: float = 22.1,
) -> list[Recording]: ...
def walks_frame(results: dict[str, Any]) -> Any: ...  # pandas.DataFrame
