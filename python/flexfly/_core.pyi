"""Type stubs of flexfly's compiled core."""

from os import PathLike
from typing import Any, Mapping, Optional, Union, overload

import numpy as np
import numpy.typing as npt

class FlexflyError(ValueError):
    """Bad input (naming the file, the key and what was expected) or numerical trouble."""

class Model:
    """A checked model file (docs/model-files.md)."""

    @staticmethod
    def load(path: Union[str, PathLike[str]]) -> "Model": ...
    @staticmethod
    def from_toml(text: str) -> "Model": ...
    @staticmethod
    def from_arrays(
        mass: npt.ArrayLike,
        stiffness: npt.ArrayLike,
        damping: Optional[npt.ArrayLike] = None,
        A0: Optional[npt.ArrayLike] = None,
        A1: Optional[npt.ArrayLike] = None,
        A2: Optional[npt.ArrayLike] = None,
        lag_poles: Optional[list[float]] = None,
        lag: Optional[list[npt.ArrayLike]] = None,
        G0: Optional[npt.ArrayLike] = None,
        *,
        reference_length: float,
        reference_speed: Optional[float] = None,
        dofs: Optional[list[str]] = None,
        units: str = "si",
        name: str = "from_arrays",
    ) -> "Model":
        """A model in Roger form from NumPy arrays (n x n matrices, G0 of n; SI or US units)."""
    def to_toml(self) -> str: ...
    @property
    def dofs(self) -> list[str]: ...
    @property
    def reference_speed(self) -> Optional[float]: ...

class Scenario:
    """A checked scenario: a TOML file or text with `set` overrides applied."""

    @staticmethod
    def load(path: Union[str, PathLike[str]]) -> "Scenario": ...
    @staticmethod
    def from_toml(text: str, path: Optional[Union[str, PathLike[str]]] = None) -> "Scenario": ...
    @staticmethod
    def from_model(model: Model, density: float, speed: Optional[float] = None, speed_ratio: Optional[float] = None, extra: str = "") -> "Scenario":
        """`model` at a speed [m/s | ft/s] or speed ratio and density; `extra`: more scenario TOML."""
    @overload
    def set(self, key: str, value: Any) -> "Scenario": ...
    @overload
    def set(self, key: dict[str, Any]) -> "Scenario": ...
    def set(self, key: Any, value: Any = None) -> "Scenario":
        """A copy with `key` set to `value` (a bool, number, string, a list, tuple or NumPy
        array of values, or a dict as an inline table), checked as the CLI's `--set key=value`;
        or, given a dict {key: value} alone, every key set at once and checked together."""
    @property
    def name(self) -> str: ...
    @property
    def is_paper(self) -> bool: ...
    @property
    def units(self) -> str:
        """"us" or "si"."""
    @property
    def speed(self) -> float:
        """Flight speed [ft/s | m/s]."""
    @property
    def reference_speed(self) -> Optional[float]:
        """V_DC for the paper aircraft, the model's reference speed otherwise [ft/s | m/s]."""
    @property
    def dofs(self) -> list[str]: ...

class Modes:
    eigenvalues: npt.NDArray[np.complex128]
    """Roots [1/s]."""
    shapes: npt.NDArray[np.complex128]
    """DOFs x roots, each column's largest entry 1."""
    labels: list[str]
    kinds: list[str]
    speed: float
    """[ft/s | m/s]."""
    @property
    def json(self) -> dict[str, Any]:
        """The CLI's `modes --json` (made on first use)."""

class Simulation:
    time: npt.NDArray[np.float64]
    """[s]."""
    channels: dict[str, npt.NDArray[np.float64]]
    units: dict[str, str]
    columns: list[str]
    """CSV column names, in channel order."""
    report: dict[str, Any]
    """The CLI's `simulate --json`."""
    def to_pandas(self) -> Any: ...

def modes(scenario: Scenario, speed: Optional[float] = None, speed_ratio: Optional[float] = None) -> Modes: ...
def gust_loads(scenario: Scenario, from_gradient: Optional[float] = None, to_gradient: Optional[float] = None, steps: int = 33, fg: float = 1.0, start: float = 0.1, alleviation: bool = False) -> dict[str, Any]: ...
def design(scenario: Scenario, weights: Mapping[str, float], state_weight: float = 0.0, control_weight: float = 1.0, sensors: Optional[list[str]] = None) -> dict[str, Any]:
    """An LQR law for the scenario's control surfaces at its flight condition, as
    `flexfly design --json`, with `toml`: the tables that fly it."""
def margins(scenario: Scenario, from_ratio: float = 0.1, to_ratio: Optional[float] = None, steps: int = 21, limit_speed_ratio: Optional[float] = None) -> dict[str, Any]: ...
def stability(scenario: Scenario, from_ratio: float = 0.02, to_ratio: float = 3.0, steps: Optional[int] = None) -> dict[str, Any]: ...
def turbulence(
    scenario: Scenario,
    spectrum: Optional[str] = None,
    sigma: Optional[float] = None,
    scale: Optional[float] = None,
    fg: float = 1.0,
    u_sigma: Optional[float] = None,
    frequencies: int = 2000,
    monte_carlo: Optional[int] = None,
    seed: int = 0,
    duration: float = 60.0,
    settle: float = 10.0,
    alleviation: bool = False,
) -> dict[str, Any]:
    """Continuous turbulence ("dryden" | "von-karman", sigma [ft/s | m/s], L [ft | m]): PSD loads,
    A-bar, N0, design loads; `monte_carlo=N` also flies N seeds (`duration`, `settle` [s]).
    As `flexfly turbulence --json`; Ctrl-C interrupts."""
def identify(
    data: Union[npt.ArrayLike, Mapping[str, npt.ArrayLike]],
    dt: Optional[float] = None,
    time: Optional[npt.ArrayLike] = None,
    method: str = "era",
    max_order: int = 20,
    window: Optional[int] = None,
    decimate: Optional[int] = None,
    segments: int = 0,
    against: Optional[Scenario] = None,
    names: Optional[list[str]] = None,
) -> dict[str, Any]:
    """Modes from a time history (samples x channels, or name -> samples; `dt` or `time` [s]):
    ERA ("era") or NExT-ERA ("next-era"). As `flexfly identify --json` on the same data; Ctrl-C
    interrupts."""
def sweep(
    scenario: Scenario,
    param: str,
    from_value: float,
    to_value: float,
    steps: int = 21,
    param2: Optional[str] = None,
    from_value2: Optional[float] = None,
    to_value2: Optional[float] = None,
    steps2: int = 21,
    speed_from: float = 0.02,
    speed_to: float = 3.0,
    speed_steps: int = 601,
) -> dict[str, Any]:
    """Stability over one scenario key (or a 2-D map over two); speeds as ratios of V_ref.
    As `flexfly sweep --json`; Ctrl-C interrupts."""
def simulate(scenario: Scenario, save: Optional[Union[str, PathLike[str]]] = None) -> Simulation: ...
def state_space(scenario: Scenario, speed: Optional[float] = None, speed_ratio: Optional[float] = None) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def channel_names(scenario: Scenario) -> list[str]: ...
def _modes_compute_ns(scenario: Scenario, calls: int) -> float:
    """Benchmark hook: the median [ns] of `calls` runs of `modes`' Rust work, timed in Rust."""
def version() -> str: ...
