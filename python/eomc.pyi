# Type stub of the eomc extension module (python/module.cpp and the binding files beside it).
import os
from builtins import FileNotFoundError as builtins_FileNotFoundError
from typing import Any, Mapping, Optional, Tuple, Union

import numpy as np

__version__: str
ginac_version: str

PathLike = Union[str, os.PathLike]
Number = Union[int, float, str, np.integer, np.floating]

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

def derive(path: PathLike, set: Mapping[str, Number] = ..., check: bool = True) -> dict[str, Any]:
    """M, C, K, B_y, B_ydot, B_F and G (q'' = G [q; q'; y; y'; F]) as arrays with 'rows' and 'columns'."""

def check(path: PathLike, set: Mapping[str, Number] = ..., points: int = 3) -> Tuple[str, bool]:
    """The two-route report as `eomc check` prints it, and whether the routes are identical."""

def modes(path: PathLike, set: Mapping[str, Number] = ..., zero_tolerance: float = 1e-10) -> dict[str, Any]:
    """Natural frequencies, mass-normalized shapes, zero modes, damped eigenvalues and damping ratios."""

def simulate(path: PathLike, scenario: PathLike, set: Mapping[str, Number] = ..., method: str = "",
             step: Optional[float] = None, skip_check: bool = False) -> dict[str, dict[str, Any]]:
    """Every case of the scenario: {case: {'t', 'columns', 'values', 'method'}}."""
