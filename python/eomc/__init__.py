"""eomc, the equations-of-motion compiler, from Python.

Each function mirrors a subcommand of the eomc command and calls the same analysis library
(never the command): derive, check, modes, simulate, statics, frf, psd, sweep, study, emit.
Paths may be str or os.PathLike; numbers in `set` may be ints, floats, NumPy scalars or decimal
strings; arrays come back as NumPy arrays, inside result objects (Equations, Modes, Run, ...)
whose fields are attributes and keys, with a readable repr and to_pandas() (pandas optional).
Errors are eomc.Error: ModelError, SimulationError, UsageError (a ValueError) and
FileNotFoundError (the built-in one too).
"""
from typing import Mapping, Optional, Sequence, Union

from . import _eomc
from ._eomc import Error, FileNotFoundError, ModelError, SimulationError, UsageError, __version__, ginac_version
from ._results import (Emitted, Equations, FrequencyResponse, Modes, Result, RoadSpectra, Run, Statics, StaticsRow, Study,
                       Sweep)

__all__ = ["derive", "check", "modes", "simulate", "statics", "frf", "psd", "sweep", "study", "emit", "view",
           "Error", "ModelError", "SimulationError", "UsageError", "FileNotFoundError",
           "Result", "Equations", "Modes", "Run", "Statics", "StaticsRow", "FrequencyResponse", "RoadSpectra", "Sweep", "Study",
           "Emitted", "__version__", "ginac_version"]


def _set(values):
    return {} if values is None else dict(values)


def _names(names):
    # One name or several: frf(..., inputs="zr") as well as inputs=["zr"].
    return [names] if isinstance(names, str) else list(names)


def derive(path, set: Optional[Mapping] = None, check: bool = True) -> Equations:
    """The equations of motion at the model's parameter values and the overrides in `set`
    ({name: number}), as `eomc print --format json` gives them; like `eomc print` it runs the
    two-route check first unless check=False (as --skip-check).

    Returns Equations: model, file, units, coordinates, road_inputs, load_inputs; M, C, K, B_y,
    B_ydot, B_F and G (q'' = G [q; q'; y; y'; F]) as arrays; rows and columns ({matrix: names});
    latex, the symbolic matrices (shown by Jupyter). A name in `set` that is not a parameter of
    the model raises KeyError, a value that is no number TypeError, one that is not finite
    ValueError.
    """
    return Equations(_eomc.derive(path, _set(set), check))


def check(path, set: Optional[Mapping] = None, points: int = 3):
    """The two-route check as `eomc check` runs it, G compared at `points` random rational
    parameter points. Returns (text, identical): the report as the command prints it, and True
    when the Lagrange and Newton-Euler routes (and the bonds) agree."""
    return _eomc.check(path, _set(set), points)


def modes(path, set: Optional[Mapping] = None, zero_tolerance: float = 1e-10) -> Modes:
    """The modal analysis of `eomc modes`: Modes with coordinates, frequencies_hz, omega_squared,
    shapes (mass-normalized, one column per mode), zero_mode, zero_modes, zero_mode_names,
    stiffness_free, damped_eigenvalues, natural_hz, damped_hz, damping_ratios, energy_bodies,
    energy_shares and residual. A mode is a zero mode when |w^2| <= zero_tolerance max |w^2|."""
    return Modes(_eomc.modes(path, _set(set), zero_tolerance))


def simulate(path, scenario, set: Optional[Mapping] = None, method: str = "", step: Optional[float] = None,
             skip_check: bool = False):
    """Every case of the scenario, as `eomc simulate` runs them, without the files: {case name:
    Run} with method, t, columns and values (one row per sample). `set` overrides parameters in
    every case; `method` ("rkg", "rk4", "dopri5", "exponential", "cvode") and `step` (s) override
    the scenario's when given. A bad step or method raises UsageError (a ValueError), a run that
    fails SimulationError with the time its message names."""
    runs = _eomc.simulate(path, scenario, _set(set), method, step, skip_check)
    return {name: Run({"name": name, **run}) for name, run in runs.items()}


def statics(path, set: Optional[Mapping] = None, skip_check: bool = False) -> Statics:
    """The static equilibrium under gravity with the force laws, as `eomc statics`: Statics with
    rows (kind, name, value, note) and by kind deflections (from the unstressed reference),
    forces, contacts (compression positive) and tensions. A model without gravity and force
    laws has the reference as its equilibrium: nonlinear is False and there are no rows."""
    return Statics(_eomc.statics(path, _set(set), skip_check))


def frf(path, inputs: Union[str, Sequence[str]], outputs: Union[str, Sequence[str]], from_hz: float, to_hz: float,
        points: int = 200, log: bool = False, scenario=None, set: Optional[Mapping] = None, skip_check: bool = False):
    """Frequency responses H(jw) from `inputs` (road inputs, with their rates; loads) to `outputs`
    ("x" displacement, "x'" velocity, "x''" acceleration, an interaction force, a road input) at
    `points` frequencies from from_hz to to_hz (log-spaced with log=True), as `eomc frf`.

    Returns a FrequencyResponse (H[k, output, input], frequencies_hz, singular, natural_hz), or
    with a scenario one per case: {case name: FrequencyResponse}. An unknown name or a bad grid
    raises UsageError (a ValueError)."""
    cases = _eomc.frf(path, _names(inputs), _names(outputs), from_hz, to_hz, points, log, scenario, _set(set), skip_check)
    if scenario is None:
        return FrequencyResponse(cases[0])
    return {c["case"]: FrequencyResponse(c) for c in cases}


def psd(path, road, speed: float, outputs: Union[str, Sequence[str]] = (), comfort: Union[str, Sequence[str]] = (),
        from_hz: float = 0.5, to_hz: float = 50.0, points: int = 1000, set: Optional[Mapping] = None,
        skip_check: bool = False) -> RoadSpectra:
    """Response PSDs and RMS values over the random road of a road file at `speed` (model length
    unit per second), on `points` log-spaced frequencies from from_hz to to_hz, as `eomc psd`;
    `comfort` entries "x3''=z" (axis z: Wk, x or y: Wd) add ISO 2631-1 weighted RMS values.
    Returns RoadSpectra: frequencies_hz, road_psd, psd (frequencies x outputs), rms {output:
    value}, comfort [{output, axis, weighting, k, weighted_rms}], vibration_total_value, ..."""
    return RoadSpectra(_eomc.psd(path, road, speed, _names(outputs), _names(comfort), from_hz, to_hz, points, _set(set),
                                 skip_check))


def sweep(path, axes: Mapping, modes: int = 8, min_hz: float = 0.0, set: Optional[Mapping] = None, zero_tolerance: float = 1e-10,
          skip_check: bool = False) -> Sweep:
    """The lowest `modes` elastic natural frequencies at or above min_hz over swept parameters,
    as `eomc modes --sweep`: `axes` maps each parameter to (from, to, points), all with the same
    number of points, advanced together. The model is derived once per topology. Returns Sweep:
    parameter_names, values (points x parameters), frequencies_hz (points x modes, NaN where a
    point has fewer), topologies."""
    return Sweep(_eomc.sweep(path, dict(axes), modes, min_hz, _set(set), zero_tolerance, skip_check))


def study(path, scenario, statistics: Union[str, Sequence[str]], draws: Optional[Mapping] = None, samples: int = 0, seed: int = 1,
          sweep: Optional[Mapping] = None, case: str = "", set: Optional[Mapping] = None, method: str = "",
          step: Optional[float] = None, threads: int = 0, skip_check: bool = False) -> Study:
    """One case of a scenario (`case`, default the first) over many parameter points, as `eomc
    simulate --draw/--sweep --stat`: Monte Carlo `draws` ({name: ("uniform", low, high),
    ("normal", mean, sd) or ("lognormal", mu, sigma)}) with `samples` and `seed`, or a grid
    `sweep` ({name: (from, to, points)}). `statistics`: "peak:OUTPUT", "rms:OUTPUT" (over every
    step) or "f1" (the lowest natural frequency). Runs on `threads` threads (0: every core); the
    result does not depend on their number. Returns Study: parameter_names, statistic_labels,
    parameters and statistics (points x ...), summary {label: {mean, std, min, p5, p50, p95, max}}."""
    return Study(_eomc.study(path, scenario, _names(statistics), _set(draws), samples, seed, _set(sweep), case, _set(set), method,
                             step, threads, skip_check))


def emit(path, output_dir=None, python: bool = False, skip_check: bool = False) -> Emitted:
    """The model's specialized C++ solver (header and source; with python=True also the pybind11
    module source <model>_python.cpp), as `eomc emit`: Emitted with files {name: text}. With
    output_dir the files are also written there, only those whose content changed (`changed`)."""
    return Emitted(_eomc.emit(path, output_dir, python, skip_check))


def view(path, scenario=None, modes: bool = False, set: Optional[Mapping] = None, skip_check: bool = False) -> str:
    """The model's interactive 3D view as one self-contained HTML page (a string), as `eomc view`:
    its modes, or with a scenario its runs (modes=True adds the modes). In a notebook:
    IPython.display.HTML(eomc.view(...))."""
    return _eomc.view(path, scenario, modes, _set(set), skip_check)
