# Type hints of the pdrbench package (the bindings live in pdrbench/_core).
from os import PathLike
from typing import Any, Literal, NotRequired, TypedDict

import numpy as np
import numpy.typing as npt
import pandas

from . import stats as stats
from .algorithm import Algorithm as Algorithm

__version__: str

Float64Array = npt.NDArray[np.float64]
ParameterValue = str | bool | int | float  # choices and names are str, switches bool, counts int

class ParameterInfo(TypedDict):
    unit: str  # field unit, as configs and --set write it
    type: Literal["float", "int", "bool", "choice", "name"]
    default: ParameterValue  # in that unit and of that type
    doc: str
    choices: NotRequired[list[str]]  # type "choice" only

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
    left_handed: bool  # mirror image of a right-handed frame (PyShoe's VICON); Result.aligned applies it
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
        t: npt.ArrayLike | pandas.DataFrame | None = None,  # (N,) s, increasing; or one DataFrame t, ax, ..., gz
        accel: npt.ArrayLike | None = None,  # (N, 3) m/s^2; a DataFrame's ax, ay, az by name
        gyro: npt.ArrayLike | None = None,  # (N, 3) rad/s; a DataFrame's gx, gy, gz by name
        *,
        rate_hz: float | None = None,  # Hz: the step without t, the nominal step with it
        config: str | None = None,
        true_length_m: float | None = None,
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
    @property
    def rate_hz(self) -> float | None: ...  # nominal rate of the format or the arrays
    true_length_m: float | None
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
    def t(self) -> Float64Array: ...  # (N,) s, the recording's
    @property
    def position(self) -> Float64Array: ...  # (N, 3) m, navigation frame
    @property
    def velocity(self) -> Float64Array: ...  # (N, 3) m/s, navigation frame, or (0, 3)
    @property
    def recording(self) -> Recording: ...
    @property
    def stance(self) -> npt.NDArray[np.bool_]: ...  # (N,)
    @property
    def b_gyro(self) -> Float64Array: ...  # (N, 3) rad/s, or (0, 3)
    @property
    def b_accel(self) -> Float64Array: ...  # (N, 3) m/s^2, or (0, 3)
    @property
    def P_trace(self) -> Float64Array: ...  # (N,)
    @property
    def C_nb(self) -> Float64Array: ...  # (N, 3, 3) attitude per sample, body to navigation frame
    @property
    def C_nb_final(self) -> Float64Array: ...  # (3, 3), equals C_nb[-1]
    @property
    def metrics(self) -> dict[str, Any]: ...  # exactly what `pdrbench walk` prints
    @property
    def parameters(self) -> dict[str, ParameterValue]: ...  # field units
    @property
    def algorithm(self) -> str: ...
    # index t_s; pos_x_m .. pos_z_m, vel_x_mps .. vel_z_mps, q_w, q_x, q_y, q_z (body to navigation,
    # unit, q_w >= 0), yaw_rad (ZYX yaw of C_nb), stance
    def frame(self) -> pandas.DataFrame: ...
    # truth's frame: positions, the attitude turned by the same yaw (left out for a mirrored truth), stance
    def aligned(self, method: Literal["ate", "pyshoe"] = "ate") -> pandas.DataFrame: ...
    def aligned_position(self, method: Literal["ate", "pyshoe"] = "ate") -> Float64Array: ...  # (N, 3) m

def algorithms() -> list[AlgorithmInfo]: ...
def load(
    path: str | PathLike[str],
    format: str | PathLike[str] | None = None,  # a name or a format file; None: the format whose columns fit the header
    imu: int | Literal["left", "right"] = 1,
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
    params: dict[str, ParameterValue] | None = None,
    **kwargs: ParameterValue,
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
def walks_frame(results: dict[str, Any]) -> pandas.DataFrame: ...
