"""armcap: what a serial robot arm can really do (type stubs of the compiled module).

Every quantity is SI (m, rad, kg, s, N·m, A, W, °C) unless a keyword takes text with a unit
("250 g", "2 h") as the program's options do. Each analysis returns the dict its command's
--json prints.
"""

from os import PathLike
from typing import Any, Iterator, Literal, Sequence, Union

import numpy as np
import numpy.typing as npt

__version__: str

Path = Union[str, PathLike[str]]
#: A number in SI units, or text with its unit ("250 g", "15 kgf*cm").
Quantity = Union[float, str]
#: One value per joint: numbers (rad or m; degrees with deg=True), texts with units, or one
#: comma-separated text ("0,90 deg,0,0").
JointValues = Union[str, Sequence[Union[float, str]], npt.ArrayLike]
#: A payload for the kernels: None, a mass in kg at the last link frame's origin, or
#: (kg, [x, y, z] m in the last link frame).
KernelPayload = Union[None, float, tuple[float, Sequence[float]]]
Timing = Literal["task", "optimal"]
Objective = Literal["mass", "cost", "margin"]
Document = dict[str, Any]

class InputError(ValueError):
    """Bad input (the program's exit 2)."""

    file: str | None
    """The file at fault, or None where the value came from a keyword."""
    pointer: str | None
    """The value's JSON Pointer in the file, its XML element, or the keyword's name."""
    message: str
    """The message without the file and pointer."""

class NoAnswer(Exception):
    """A well-formed question without an answer (the program's exit 3)."""

class Robot:
    """A serial arm as load_robot read it, with its kinematics and dynamics kernels.

    Each kernel takes one state, shape (n,), or N states, shape (N, n), and returns NumPy
    arrays: one result, or N stacked along the first axis.
    """

    @property
    def name(self) -> str: ...
    @property
    def dof(self) -> int:
        """The number of joints, n."""
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def joint_types(self) -> list[Literal["revolute", "prismatic"]]: ...
    @property
    def limits(self) -> npt.NDArray[np.float64]:
        """Position limits, shape (n, 2): lower, upper (rad; m for a prismatic joint)."""
    @property
    def actuators(self) -> list[str | None]:
        """Each joint's servo by catalog name, None where it has none."""
    @property
    def file(self) -> str: ...
    @property
    def catalog(self) -> str | None: ...
    def fk(self, q: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """The tool point's pose in the base frame: (4, 4), or (N, 4, 4)."""
    def jacobian(self, q: npt.ArrayLike) -> npt.NDArray[np.float64]:
        """The geometric Jacobian in the base frame: (6, n) (m/s and rad/s), or (N, 6, n)."""
    def rnea(
        self,
        q: npt.ArrayLike,
        qd: npt.ArrayLike,
        qdd: npt.ArrayLike,
        payload: KernelPayload = None,
    ) -> npt.NDArray[np.float64]:
        """Inverse dynamics (recursive Newton-Euler): joint torques, N·m (N), (n,) or (N, n)."""
    def mass_matrix(
        self, q: npt.ArrayLike, payload: KernelPayload = None
    ) -> npt.NDArray[np.float64]:
        """The mass matrix M(q) with rotor inertias: (n, n) kg·m², or (N, n, n)."""
    def gravity(self, q: npt.ArrayLike, payload: KernelPayload = None) -> npt.NDArray[np.float64]:
        """The gravity torques g(q), N·m: (n,) or (N, n)."""
    def motor_torque(
        self,
        q: npt.ArrayLike,
        qd: npt.ArrayLike,
        qdd: npt.ArrayLike,
        payload: KernelPayload = None,
    ) -> npt.NDArray[np.float64]:
        """The servos' motor torques through their gearbox friction, N·m: (n,) or (N, n)."""

class Task:
    """A task as load_task read it."""

    @property
    def name(self) -> str: ...
    @property
    def file(self) -> str: ...
    @property
    def payload_kg(self) -> float: ...
    @property
    def robot_file(self) -> str | None: ...

class Sweep(Iterator[Document]):
    """The designs of a sweep's shard, one dict a design (armcap sweep's JSON lines)."""

    def __iter__(self) -> "Sweep": ...
    def __next__(self) -> Document: ...
    def __len__(self) -> int: ...
    @property
    def designs(self) -> int: ...

def load_robot(
    path: Path, tip: str | None = None, base: str | None = None, catalog: Path | None = None
) -> Robot:
    """A robot file, URDF, MJCF or overlay, as the program reads it."""

def load_task(path: Path, robot: Robot | Path | None = None) -> Task:
    """A task file, checked against `robot` (default: the robot the task names)."""

def validate(
    files: Path | Sequence[Path],
    *,
    catalog: Path | None = None,
    robot: Path | None = None,
    tip: str | None = None,
    base: str | None = None,
    strict: bool = False,
) -> Document:
    """armcap validate FILE... --json: each file's kind, errors and warnings."""

def fk(robot: Robot | Path, *, q: JointValues, frames: bool = False, deg: bool = False) -> Document:
    """armcap fk ROBOT --q Q --json: the tool pose (m, rad)."""

def jacobian(
    robot: Robot | Path,
    *,
    q: JointValues,
    frame: Literal["base", "tool"] = "base",
    qd: JointValues | None = None,
    twist: Sequence[Quantity] | str | None = None,
    deg: bool = False,
) -> Document:
    """armcap jacobian ROBOT --q Q --json: the Jacobian, its rank and singular values."""

def ik(
    robot: Robot | Path,
    *,
    xyz: Sequence[Quantity] | str,
    units: Literal["m", "cm", "mm"] = "m",
    pitch: Quantity | None = None,
    roll: Quantity | None = None,
    rpy: Sequence[Quantity] | str | None = None,
    q0: JointValues | None = None,
    deg: bool = False,
) -> Document:
    """armcap ik ROBOT --xyz X,Y,Z --json: every joint solution reaching the point."""

def accuracy(
    robot: Robot | Path,
    *,
    q: JointValues,
    resolution: JointValues | Quantity | None = None,
    payload: Quantity | None = None,
    deg: bool = False,
) -> Document:
    """armcap accuracy ROBOT --q Q [--resolution R] [--payload KG] --json: the tool's error (m)
    and the sag the servos' controllers leave."""

def simulate(
    robot: Robot | Path,
    *,
    torque: JointValues,
    q0: JointValues | None = None,
    qd0: JointValues | None = None,
    duration: Quantity = "1 s",
    dt: Quantity = "0.01 s",
    step: Quantity = "0.1 ms",
    integrator: Literal["dopri5", "rk4"] = "dopri5",
    rtol: float = 1e-10,
    atol: float = 1e-10,
    stop_at_limits: bool = False,
    out: Path | None = None,
    deg: bool = False,
) -> Document:
    """armcap simulate ROBOT --torque T --json: the motion under constant torques."""

def payload(
    robot: Robot | Path,
    task: Task | Path,
    *,
    method: Literal["exact", "increment", "paper", "optimize"] = "exact",
    reading: Literal["as-printed", "cumulative"] | None = None,
    time_scale: float = 1.0,
    timing: Timing = "task",
    grid: int | None = None,
    region: Literal["task", "limits"] = "task",
    scales: Sequence[float] | str | None = None,
    for_payload: Quantity | None = None,
    payload: Quantity | None = None,
) -> Document:
    """armcap payload ROBOT TASK --json: the largest payload along the task's motion (kg)."""

def size(
    robot: Robot | Path,
    task: Task | Path,
    *,
    objective: Objective = "mass",
    time_scale: float = 1.0,
    timing: Timing = "task",
    grid: int | None = None,
    payload: Quantity | None = None,
) -> Document:
    """armcap size ROBOT TASK --json: each joint's servo from the catalog."""

def power(
    robot: Robot | Path,
    task: Task | Path,
    *,
    time_scale: float = 1.0,
    timing: Timing = "task",
    grid: int | None = None,
    payload: Quantity | None = None,
) -> Document:
    """armcap power ROBOT TASK --json: currents (A), power (W), wiring and battery."""

def thermal(
    robot: Robot | Path,
    task: Task | Path,
    *,
    time_scale: float = 1.0,
    timing: Timing = "task",
    grid: int | None = None,
    cycles: int | None = None,
    duration: Quantity | None = None,
    payload: Quantity | None = None,
    out: Path | None = None,
    svg: Path | None = None,
) -> Document:
    """armcap thermal ROBOT TASK --json: winding temperatures (°C) over the repeated task."""

def thermal_fit(log: Path, actuator: str, catalog: Path | None = None) -> Document:
    """armcap thermal --fit LOG --actuator NAME --json: a servo's fitted thermal network."""

def replay(
    logs: Path | Sequence[Path],
    actuator: str,
    *,
    catalog: Path | None = None,
    model: Path | None = None,
    vin: Quantity | None = None,
    arm_mass: Quantity | None = None,
) -> Document:
    """armcap replay LOG... --actuator NAME --json: bench logs replayed as BAM's rollout."""

def timing(
    robot: Robot | Path,
    task: Task | Path,
    *,
    payload: Quantity | None = None,
    grid: int | None = None,
    kinematic: bool = False,
    out: Path | None = None,
) -> Document:
    """armcap timing ROBOT TASK --json: the path's fastest timing (s) within every limit."""

def spec(
    robot: Robot | Path,
    *,
    q: JointValues | None = None,
    task: Task | Path | None = None,
    markdown: Path | None = None,
    poses: int = 20000,
    deg: bool = False,
    payload_definition: str = "anywhere",
    sag_tolerance: Quantity | None = None,
) -> Document:
    """armcap spec ROBOT --json: the arm's datasheet."""

def dynamics(
    robot: Robot | Path,
    *,
    q: JointValues,
    qd: JointValues | None = None,
    qdd: JointValues | None = None,
    payload: Quantity = 0.0,
    payload_com: Sequence[Quantity] | str | None = None,
    deg: bool = False,
) -> Document:
    """armcap dynamics ROBOT --json: inverse dynamics at one state and its terms."""

def trajectory(
    task: Task | Path,
    robot: Robot | Path | None = None,
    *,
    time_scale: float = 1.0,
    out: Path | None = None,
) -> Document:
    """armcap trajectory TASK --json: the task's motion sampled and checked."""

def workspace(
    robot: Robot | Path,
    *,
    samples: int = 50,
    random: int | None = None,
    seed: int = 1,
    out: Path | Sequence[Path] | None = None,
) -> Document:
    """armcap workspace ROBOT --json: the tool point's reachable set (m)."""

def report(
    robot: Robot | Path,
    task: Task | Path,
    out_dir: Path,
    *,
    objective: Objective = "mass",
    timing: Timing = "task",
    grid: int | None = None,
    payload: Quantity | None = None,
) -> Document:
    """armcap report ROBOT TASK --out DIR: writes the report, returns report.json's dict."""

def sweep(spec: Path, *, shard: str = "1/1", threads: int = 0, budget: int = 0) -> Sweep:
    """armcap sweep SPEC: every design, yielded in order as its JSON line's dict."""

def pareto(
    files: Path | Sequence[Path],
    *,
    objectives: str = "payload,mass",
    where: str | None = None,
    group_by: str | None = None,
    all: bool = False,
    svg: Path | None = None,
) -> Document:
    """armcap pareto FILE... --json: the designs no other beats."""
