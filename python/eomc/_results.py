# The result classes of the eomc package: each wraps the dict the extension returns, with its
# fields as attributes and still as keys (d["G"] as well as d.G: results were plain dicts before),
# a repr that says what it holds, and to_pandas() when pandas is installed.
from typing import Any, NamedTuple

import numpy as np

__all__ = ["Result", "Equations", "Modes", "Run", "Statics", "StaticsRow", "FrequencyResponse", "RoadSpectra", "Sweep", "Study",
           "Emitted"]


def _pandas():
    # pandas is optional (Debian: python3-pandas): imported only when a DataFrame is asked for.
    try:
        import pandas
    except ImportError as e:
        raise ImportError("to_pandas() needs pandas, which is not installed (Debian: apt install python3-pandas; "
                          "or pip install pandas)") from e
    return pandas


def _names(names, limit=6):
    """'zs, zu' or 'x1, x2, x3, ... (29)'."""
    names = list(names)
    if len(names) <= limit:
        return ", ".join(names)
    return ", ".join(names[:limit - 1]) + f", ... ({len(names)})"


def _numbers(values, limit=6, fmt="{:.4g}"):
    values = list(values)
    text = ", ".join(fmt.format(v) for v in values[:limit])
    return f"[{text}{', ...' if len(values) > limit else ''}]"


class Result:
    """A result: its fields as attributes (r.name) and as keys (r["name"], "name" in r, r.keys(),
    dict(r)). Not a full Mapping: a field may be called `values` (Run, Sweep), so there is no
    values() or items() method to hide it."""

    __slots__ = ("_data",)

    def __init__(self, data):
        object.__setattr__(self, "_data", dict(data))

    def __getitem__(self, key):
        return self._data[key]

    def __iter__(self):
        return iter(self._data)

    def __len__(self):
        return len(self._data)

    def __contains__(self, key):
        return key in self._data

    def keys(self):
        return self._data.keys()

    def __getattr__(self, name):
        if name == "_data":  # not set yet (copy, unpickling): no recursion
            raise AttributeError(name)
        try:
            return self._data[name]
        except KeyError:
            raise AttributeError(f"{type(self).__name__} has no field {name!r} (fields: {', '.join(self._data)})") from None

    def __setattr__(self, name, value):
        raise AttributeError(f"{type(self).__name__} is read-only")

    def __dir__(self):
        return sorted(set(super().__dir__()) | set(self._data))

    def __reduce__(self):  # pickle and copy through the constructor (the instance is read-only)
        return type(self), (self._data,)

    def to_dict(self):
        """The fields as a plain dict."""
        return dict(self._data)


class Equations(Result):
    """The equations of motion M q'' + C q' + K q = B_y y + B_ydot y' + B_F F at the parameter values
    (eomc.derive): M, C, K, B_y, B_ydot, B_F and G (q'' = G [q; q'; y; y'; F]) as arrays, named by
    `rows` and `columns`; in a notebook the symbolic matrices show as LaTeX."""

    MATRICES = ("M", "C", "K", "B_y", "B_ydot", "B_F", "G")

    def __repr__(self):
        return (f"<eomc.Equations of {self.model} ({self.file}): {len(self.coordinates)} coordinates ({_names(self.coordinates)}), "
                f"{len(self.road_inputs)} road inputs, {len(self.load_inputs)} loads; G {self.G.shape[0]}x{self.G.shape[1]}>")

    def _repr_latex_(self):
        return self.latex

    def to_pandas(self, matrix="G"):
        """One matrix (M, C, K, B_y, B_ydot, B_F or G) as a DataFrame with its rows and columns named."""
        if matrix not in self.MATRICES:
            raise ValueError(f"matrix must be one of {', '.join(self.MATRICES)}, got {matrix!r}")
        pd = _pandas()
        return pd.DataFrame(self[matrix], index=self.rows[matrix], columns=self.columns[matrix])


class Modes(Result):
    """The modal analysis (eomc.modes): undamped frequencies and mass-normalized shapes, zero modes,
    damped eigenvalues and damping ratios, body energy shares."""

    def __repr__(self):
        return (f"<eomc.Modes: {len(self.frequencies_hz)} modes of {_names(self.coordinates)}; f = {_numbers(self.frequencies_hz)} Hz, "
                f"zeta = {_numbers(self.damping_ratios, fmt='{:.3g}')}, {self.zero_modes} zero modes>")

    def to_pandas(self, table="modes"):
        """"modes": one row per undamped mode (frequency_hz, omega_squared, zero_mode, then the kinetic
        energy share of each body, "energy:<body>"); "damped": one row per damped eigenvalue
        (eigenvalue, natural_hz, damped_hz, damping_ratio); "shapes": coordinates by modes."""
        pd = _pandas()
        modes = pd.RangeIndex(1, len(self.frequencies_hz) + 1, name="mode")
        if table == "modes":
            df = pd.DataFrame({"frequency_hz": self.frequencies_hz, "omega_squared": self.omega_squared, "zero_mode": self.zero_mode},
                              index=modes)
            shares = np.asarray(self.energy_shares, dtype=float).reshape(len(modes), len(self.energy_bodies))
            for b, body in enumerate(self.energy_bodies):
                df[f"energy:{body}"] = shares[:, b]
            return df
        if table == "damped":
            return pd.DataFrame({"eigenvalue": self.damped_eigenvalues, "natural_hz": self.natural_hz, "damped_hz": self.damped_hz,
                                 "damping_ratio": self.damping_ratios},
                                index=pd.RangeIndex(1, len(self.natural_hz) + 1, name="pair"))
        if table == "shapes":
            return pd.DataFrame(self.shapes, index=pd.Index(self.coordinates, name="coordinate"), columns=modes)
        raise ValueError(f"table must be 'modes', 'damped' or 'shapes', got {table!r}")


class Run(Result):
    """One case of a scenario (eomc.simulate): the method, the sample times t and the outputs,
    one row of `values` per sample and one column per name in `columns`."""

    def __repr__(self):
        t = self.t
        span = f"t = {t[0]:g} to {t[-1]:g} s" if len(t) else "no samples"
        return f"<eomc.Run {self.name!r}: {self.method}, {len(t)} samples, {span}; outputs {_names(self.columns)}>"

    def output(self, name):
        """The samples of one output, by name."""
        try:
            return self.values[:, self.columns.index(name)]
        except ValueError:
            raise KeyError(f"{name!r} is not an output of this run (outputs: {', '.join(self.columns)})") from None

    def to_pandas(self):
        """The samples as a DataFrame: index t (s), one column per output."""
        pd = _pandas()
        return pd.DataFrame(self.values, index=pd.Index(self.t, name="t"), columns=self.columns)


class StaticsRow(NamedTuple):
    """One line of the equilibrium: kind "coordinate" (static deflection), "force" (an interaction
    force or moment), "contact" (a contact's load, compression positive) or "tension"."""
    kind: str
    name: str
    value: float
    note: str


class Statics(Result):
    """The static equilibrium under gravity (eomc.statics): `rows` as `eomc statics` lists them, and
    by kind: `deflections` (coordinate -> static deflection from the unstressed reference),
    `forces`, `contacts` (compression positive), `tensions`."""

    def __init__(self, data):
        rows = [StaticsRow(*r) for r in data["rows"]]
        by_kind = {kind: {r.name: r.value for r in rows if r.kind == kind} for kind in ("coordinate", "force", "contact", "tension")}
        super().__init__({**data, "rows": rows, "deflections": by_kind["coordinate"], "forces": by_kind["force"],
                          "contacts": by_kind["contact"], "tensions": by_kind["tension"]})

    def __repr__(self):
        if not self.nonlinear:
            return f"<eomc.Statics of {self.model}: no gravity and no force laws, the equilibrium is the reference>"
        lines = [f"<eomc.Statics of {self.model} ({'under gravity' if self.gravity else 'no gravity'}): "
                 f"{len(self.deflections)} deflections, {len(self.forces)} forces, {len(self.contacts)} contacts"]
        lines += [f"  {r.kind:<10} {r.name:<32} {r.value:16.9g}" for r in self.rows[:12]]
        if len(self.rows) > 12:
            lines.append(f"  ... ({len(self.rows)} rows)")
        return "\n".join(lines) + ">"

    def to_pandas(self):
        """The rows as a DataFrame: kind, name, value, note."""
        pd = _pandas()
        return pd.DataFrame(self.rows, columns=list(StaticsRow._fields))


class FrequencyResponse(Result):
    """Frequency responses of one case (eomc.frf): H[k, o, i] is output o per unit input i at
    frequencies_hz[k] (complex); NaN where the dynamic stiffness is singular (`singular`)."""

    def _pair(self, output, input):
        try:
            return self.outputs.index(output), self.inputs.index(input)
        except ValueError:
            raise KeyError(f"no response {output}/{input} (outputs: {', '.join(self.outputs)}; inputs: {', '.join(self.inputs)})") from None

    def response(self, output, input):
        """H of one output/input pair over the frequencies (complex array)."""
        o, i = self._pair(output, input)
        return self.H[:, o, i]

    def magnitude(self, output, input):
        return np.abs(self.response(output, input))

    def phase_deg(self, output, input):
        return np.degrees(np.angle(self.response(output, input)))

    def __repr__(self):
        f = self.frequencies_hz
        case = f" [{self.case}]" if self.case else ""
        pairs = [f"{o}/{i}" for o in self.outputs for i in self.inputs]
        return (f"<eomc.FrequencyResponse of {self.model}{case}: {_names(pairs)} at {len(f)} frequencies from {f[0]:g} to {f[-1]:g} Hz; "
                f"natural frequencies {_numbers(self.natural_hz)} Hz>")

    def to_pandas(self):
        """A DataFrame indexed by frequency_hz with the columns of `eomc frf`'s CSV: per pair
        "OUT/IN:mag", ":phase_deg", ":re", ":im" (singular frequencies kept, as NaN)."""
        pd = _pandas()
        columns = {}
        for o, out in enumerate(self.outputs):
            for i, inp in enumerate(self.inputs):
                h = self.H[:, o, i]
                p = f"{out}/{inp}"
                columns[f"{p}:mag"] = np.abs(h)
                columns[f"{p}:phase_deg"] = np.degrees(np.angle(h))
                columns[f"{p}:re"] = h.real
                columns[f"{p}:im"] = h.imag
        return pd.DataFrame(columns, index=pd.Index(self.frequencies_hz, name="frequency_hz"))


class RoadSpectra(Result):
    """Response spectra over a random road (eomc.psd): `psd` (frequencies x outputs), `rms` per
    output over the band, ISO 2631-1 `comfort` axes with their weighted RMS, `vibration_total_value`."""

    def __repr__(self):
        rms = ", ".join(f"{k} {v:.4g}" for k, v in list(self.rms.items())[:6])
        comfort = "".join(f"; {c['output']} ({c['axis']}, {c['weighting']}) a_w = {c['weighted_rms']:.4g}" for c in self.comfort[:3])
        return f"<eomc.RoadSpectra of {self.model} at {self.speed:g} length units/s over {self.road}: RMS {rms}{comfort}>"

    def to_pandas(self):
        """A DataFrame indexed by frequency_hz with the columns of `eomc psd`'s CSV: road_psd, each
        output's PSD, each comfort axis's weighted PSD "OUT:Wk" (singular frequencies kept, as NaN)."""
        pd = _pandas()
        columns = {"road_psd": self.road_psd}
        for o, out in enumerate(self.outputs):
            columns[out] = self.psd[:, o]
        for c, axis in enumerate(self.comfort):
            columns[f"{axis['output']}:{axis['weighting']}"] = self.weighted_psd[:, c]
        return pd.DataFrame(columns, index=pd.Index(self.frequencies_hz, name="frequency_hz"))


class Sweep(Result):
    """Natural frequencies over swept parameters (eomc.sweep): values[k, a] of each parameter and
    frequencies_hz[k, j], the (j+1)-th lowest elastic frequency at point k (NaN when fewer)."""

    def __repr__(self):
        return (f"<eomc.Sweep of {self.model}: {len(self.values)} points over {_names(self.parameter_names)}, "
                f"{self.frequencies_hz.shape[1]} frequencies each, {self.topologies} topologies derived>")

    def to_pandas(self):
        """The columns of `eomc modes --sweep`'s sweep.csv: the parameters, then f1, f2, ... (index: point, from 1)."""
        pd = _pandas()
        df = pd.DataFrame(self.values, columns=self.parameter_names, index=pd.RangeIndex(1, len(self.values) + 1, name="point"))
        for j in range(self.frequencies_hz.shape[1]):
            df[f"f{j + 1}"] = self.frequencies_hz[:, j]
        return df


class Study(Result):
    """A study of one scenario case (eomc.study): per point its parameters and statistics, and per
    statistic a summary (mean, std, min, p5, p50, p95, max)."""

    def __repr__(self):
        stats = "; ".join(f"{k}: mean {s['mean']:.4g}, std {s['std']:.3g}" for k, s in list(self.summary.items())[:4])
        return (f"<eomc.Study of case {self.case!r}: {len(self.parameters)} points over {_names(self.parameter_names)}; {stats}>")

    def to_pandas(self, table="samples"):
        """"samples": the columns of samples.csv (the parameters, then the statistics; index point,
        from 1); "summary": summary.csv (one row per statistic)."""
        pd = _pandas()
        if table == "samples":
            n = len(self.parameters)
            df = pd.DataFrame(self.parameters, columns=self.parameter_names, index=pd.RangeIndex(1, n + 1, name="point"))
            for s, label in enumerate(self.statistic_labels):
                df[label] = self.statistics[:, s]
            return df
        if table == "summary":
            return pd.DataFrame.from_dict(self.summary, orient="index").rename_axis("statistic")
        raise ValueError(f"table must be 'samples' or 'summary', got {table!r}")


class Emitted(Result):
    """A model's emitted solver (eomc.emit): `files` maps each file name to its text; `directory`
    and `changed` (how many files were rewritten) when it was written."""

    def __repr__(self):
        files = ", ".join(f"{name} ({len(text)} bytes)" for name, text in self.files.items())
        where = f" -> {self.directory} ({self.changed} changed)" if self.directory is not None else " (not written)"
        return f"<eomc.Emitted {files}{where}>"
