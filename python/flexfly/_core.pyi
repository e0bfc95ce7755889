"""Type stubs of flexfly's compiled core."""

from os import PathLike
from typing import Any, Optional, Union

import numpy as np
import numpy.typing as npt

class FlexflyError(ValueError):
    """Bad input (naming the file, the key and what was expected) or numerical trouble."""

class Scenario:
    """A checked scenario: a TOML file or text with `set` overrides applied."""

    @staticmethod
    def load(path: Union[str, PathLike[str]]) -> "Scenario": ...
    @staticmethod
    def from_toml(text: str, path: Optional[Union[str, PathLike[str]]] = None) -> "Scenario": ...
    def set(self, key: str, value: Union[bool, int, float, str]) -> "Scenario":
        """A copy with `key` set to `value`, checked as the CLI's `--set key=value`."""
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
    json: dict[str, Any]
    """The CLI's `modes --json`."""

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
def stability(scenario: Scenario, from_ratio: float = 0.02, to_ratio: float = 3.0, steps: Optional[int] = None) -> dict[str, Any]: ...
def simulate(scenario: Scenario, save: Optional[Union[str, PathLike[str]]] = None) -> Simulation: ...
def state_space(scenario: Scenario, speed: Optional[float] = None, speed_ratio: Optional[float] = None) -> tuple[npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
def channel_names(scenario: Scenario) -> list[str]: ...
def version() -> str: ...
