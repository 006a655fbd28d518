# Type stub of the package eomc (python/eomc/__init__.py, _results.py and the extension _eomc).
import os
from builtins import FileNotFoundError as builtins_FileNotFoundError
from collections.abc import Mapping
from typing import Any, Iterator, KeysView, NamedTuple, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
ginac_version: str

PathLike = Union[str, os.PathLike]
Number = Union[int, float, str, np.integer, np.floating]
Names = Union[str, Sequence[str]]
Array = npt.NDArray[np.float64]
ComplexArray = npt.NDArray[np.complex128]

class Error(Exception):
    file: str
    line: int
    column: int
    message: str
    exit_code: int

class ModelError(Error): ...

class SimulationError(Error):
    time: Optional[float]

class UsageError(Error, ValueError): ...

class FileNotFoundError(Error, builtins_FileNotFoundError): ...  # also the built-in FileNotFoundError

class Result:
    def __getitem__(self, key: str) -> Any: ...
    def __iter__(self) -> Iterator[str]: ...
    def __len__(self) -> int: ...
    def __contains__(self, key: object) -> bool: ...
    def keys(self) -> KeysView[str]: ...
    def to_dict(self) -> dict[str, Any]: ...

class Equations(Result):
    model: str
    file: str
    units: str
    coordinates: list[str]
    road_inputs: list[str]
    load_inputs: list[str]
    M: Array
    C: Array
    K: Array
    B_y: Array
    B_ydot: Array
    B_F: Array
    G: Array
    rows: dict[str, list[str]]
    columns: dict[str, list[str]]
    latex: str
    def _repr_latex_(self) -> str: ...
    def to_pandas(self, matrix: str = "G") -> Any: ...

class Modes(Result):
    coordinates: list[str]
    frequencies_hz: Array
    omega_squared: Array
    shapes: Array
    zero_mode: list[bool]
    zero_modes: int
    zero_mode_names: list[str]
    stiffness_free: list[str]
    damped_eigenvalues: ComplexArray
    natural_hz: Array
    damped_hz: Array
    damping_ratios: Array
    energy_bodies: list[str]
    energy_shares: list[list[float]]
    residual: float
    def to_pandas(self, table: str = "modes") -> Any: ...

class Run(Result):
    name: str
    method: str
    t: Array
    columns: list[str]
    values: Array
    def output(self, name: str) -> Array: ...
    def to_pandas(self) -> Any: ...

class StaticsRow(NamedTuple):
    kind: str
    name: str
    value: float
    note: str

class Statics(Result):
    model: str
    gravity: bool
    nonlinear: bool
    rows: list[StaticsRow]
    deflections: dict[str, float]
    forces: dict[str, float]
    contacts: dict[str, float]
    tensions: dict[str, float]
    def to_pandas(self) -> Any: ...

class FrequencyResponse(Result):
    model: str
    case: str
    coordinates: int
    inputs: list[str]
    outputs: list[str]
    frequencies_hz: Array
    singular: npt.NDArray[np.bool_]
    H: ComplexArray
    natural_hz: Array
    def response(self, output: str, input: str) -> ComplexArray: ...
    def magnitude(self, output: str, input: str) -> Array: ...
    def phase_deg(self, output: str, input: str) -> Array: ...
    def to_pandas(self) -> Any: ...

class RoadSpectra(Result):
    model: str
    road: str
    road_class: str
    speed: float
    band_hz: Tuple[float, float]
    outputs: list[str]
    frequencies_hz: Array
    road_psd: Array
    psd: Array
    weighted_psd: Array
    rms: dict[str, float]
    comfort: list[dict[str, Any]]
    vibration_total_value: float
    natural_hz: Array
    singular_hz: Array
    length_unit: str
    meters_per_unit: float
    def to_pandas(self) -> Any: ...

class Sweep(Result):
    model: str
    parameter_names: list[str]
    values: Array
    frequencies_hz: Array
    topologies: int
    seconds: float
    def to_pandas(self) -> Any: ...

class Study(Result):
    case: str
    parameter_names: list[str]
    statistic_labels: list[str]
    parameters: Array
    statistics: Array
    summary: dict[str, dict[str, float]]
    topologies: int
    def to_pandas(self, table: str = "samples") -> Any: ...

class Emitted(Result):
    files: dict[str, str]
    directory: Optional[str]
    changed: Optional[int]

def derive(path: PathLike, set: Optional[Mapping[str, Number]] = None, check: bool = True) -> Equations:
    """M, C, K, B_y, B_ydot, B_F and G (q'' = G [q; q'; y; y'; F]) as arrays with rows and columns."""

def check(path: PathLike, set: Optional[Mapping[str, Number]] = None, points: int = 3) -> Tuple[str, bool]:
    """The two-route report as `eomc check` prints it, and whether the routes are identical."""

def modes(path: PathLike, set: Optional[Mapping[str, Number]] = None, zero_tolerance: float = 1e-10) -> Modes:
    """Natural frequencies, mass-normalized shapes, zero modes, damped eigenvalues and damping ratios."""

def simulate(path: PathLike, scenario: PathLike, set: Optional[Mapping[str, Number]] = None, method: str = "",
             step: Optional[float] = None, skip_check: bool = False) -> dict[str, Run]:
    """Every case of the scenario: {case: Run}."""

def statics(path: PathLike, set: Optional[Mapping[str, Number]] = None, skip_check: bool = False) -> Statics:
    """The static equilibrium under gravity: deflections, forces, contact loads, tensions."""

def frf(path: PathLike, inputs: Names, outputs: Names, from_hz: float, to_hz: float, points: int = 200, log: bool = False,
        scenario: Optional[PathLike] = None, set: Optional[Mapping[str, Number]] = None,
        skip_check: bool = False) -> Union[FrequencyResponse, dict[str, FrequencyResponse]]:
    """H(jw) from inputs to outputs; with a scenario {case: FrequencyResponse}."""

def psd(path: PathLike, road: PathLike, speed: float, outputs: Names = (), comfort: Names = (), from_hz: float = 0.5,
        to_hz: float = 50.0, points: int = 1000, set: Optional[Mapping[str, Number]] = None,
        skip_check: bool = False) -> RoadSpectra:
    """Response PSDs and RMS over a random road, ISO 2631-1 weighted comfort."""

def sweep(path: PathLike, axes: Mapping[str, Tuple[Number, Number, int]], modes: int = 8, min_hz: float = 0.0,
          set: Optional[Mapping[str, Number]] = None, zero_tolerance: float = 1e-10, skip_check: bool = False) -> Sweep:
    """The lowest elastic natural frequencies over swept parameters."""

def study(path: PathLike, scenario: PathLike, statistics: Names, draws: Optional[Mapping[str, Tuple[str, Number, Number]]] = None,
          samples: int = 0, seed: int = 1, sweep: Optional[Mapping[str, Tuple[Number, Number, int]]] = None, case: str = "",
          set: Optional[Mapping[str, Number]] = None, method: str = "", step: Optional[float] = None, threads: int = 0,
          skip_check: bool = False) -> Study:
    """One scenario case over Monte Carlo draws or a grid: per-point statistics and their summary."""

def emit(path: PathLike, output_dir: Optional[PathLike] = None, python: bool = False, skip_check: bool = False) -> Emitted:
    """The model's emitted solver files {name: text}, written into output_dir when given."""
def view(path: PathLike, scenario: Optional[PathLike] = None, modes: bool = False, set: Optional[Mapping[str, Number]] = None,
         skip_check: bool = False) -> str:
    """The model's interactive 3D view as one self-contained HTML page."""
    ...
