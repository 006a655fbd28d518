# The package layer (python/eomc/__init__.py, _results.py, __init__.pyi): result objects with
# names, reprs, _repr_latex_ and to_pandas(); signatures and docstrings; the stub matching the code.
import ast
import copy
import inspect
import pathlib
import pickle
import sys

import numpy as np
import pytest

import eomc

FUNCTIONS = ["derive", "check", "modes", "simulate", "statics", "frf", "psd", "sweep", "study", "emit"]


def test_every_function_has_a_signature_and_a_docstring():
    for name in FUNCTIONS:
        f = getattr(eomc, name)
        sig = inspect.signature(f)  # a builtin without __text_signature__ would raise ValueError
        assert list(sig.parameters)[0] == "path", name
        assert f.__doc__ and len(f.__doc__) > 80, name
    assert list(inspect.signature(eomc.frf).parameters) == ["path", "inputs", "outputs", "from_hz", "to_hz", "points", "log",
                                                             "scenario", "set", "skip_check"]
    assert inspect.signature(eomc.simulate).parameters["step"].default is None


def test_the_stub_declares_every_function_with_the_same_parameters(paths):
    # python/eomc/__init__.pyi is what type checkers and IDEs read: it must not drift from the code.
    stub = ast.parse((paths["source"] / "python" / "eomc" / "__init__.pyi").read_text())
    declared = {n.name: [a.arg for a in n.args.args] for n in stub.body if isinstance(n, ast.FunctionDef)}
    classes = {n.name for n in stub.body if isinstance(n, ast.ClassDef)}
    for name in FUNCTIONS:
        assert declared.get(name) == list(inspect.signature(getattr(eomc, name)).parameters), name
    for name in eomc.__all__:
        if isinstance(getattr(eomc, name), type):
            assert name in classes, name


def test_equations_keep_dict_access_and_add_attributes(paths):
    d = eomc.derive(paths["quarter_car"])
    assert isinstance(d, eomc.Equations) and isinstance(d, eomc.Result)
    assert d["K"] is d.K and "G" in d and set(eomc.Equations.MATRICES) <= set(d.keys())
    assert dict(d)["coordinates"] == ["zs", "zu"] and d.to_dict()["model"] == "quarter_car"
    with pytest.raises(AttributeError, match="no field 'nope'"):
        d.nope
    with pytest.raises(AttributeError):
        d.K = np.zeros((2, 2))
    r = repr(d)
    assert r.startswith("<eomc.Equations of quarter_car") and "2 coordinates (zs, zu)" in r and "G 2x6" in r


def test_repr_latex_shows_the_symbolic_matrices(paths):
    # Hand result: K = [[ks, -ks], [-ks, ks + kt]], M = diag(ms, mu), B_y = [0; kt] (symbols print
    # as \mathit{..}, print --format latex's names).
    latex = eomc.derive(paths["quarter_car"])._repr_latex_()
    assert latex.startswith("$$") and latex.endswith("$$")
    assert r"K &= \begin{bmatrix} \mathit{ks} & - \mathit{ks} \\ - \mathit{ks} & \mathit{ks} + \mathit{kt} \end{bmatrix}" in latex
    assert r"M &= \begin{bmatrix} \mathit{ms} & 0 \\ 0 & \mathit{mu} \end{bmatrix}" in latex
    assert r"B_{y} &= \begin{bmatrix} 0 \\ \mathit{kt} \end{bmatrix}" in latex
    assert "B_{F} &=" not in latex  # no loads: no empty matrix
    assert r"q = (\mathrm{zs},\, \mathrm{zu})" in latex


def test_a_large_model_lists_its_nonzero_entries(paths):
    # 29 coordinates: beyond the dense limit, each nonzero entry on its own row, as print --format latex.
    latex = eomc.derive(paths["tractor"], check=False)._repr_latex_()
    assert r"\begin{bmatrix}" not in latex and r"M(\mathrm{x1},\,\mathrm{x1}) &= " in latex


def test_to_pandas_tables(paths):
    pd = pytest.importorskip("pandas")  # python3-pandas: scripts/setup.sh installs it
    d = eomc.derive(paths["quarter_car"])
    g = d.to_pandas()
    assert g.index.tolist() == ["zs_ddot", "zu_ddot"] and g.columns.tolist() == ["zs", "zu", "zs_dot", "zu_dot", "zr", "zr_dot"]
    assert g.loc["zs_ddot", "zu"] == 64.0  # ks / ms = 16000 / 250
    assert d.to_pandas("K").loc["zu", "zu"] == 176000.0
    with pytest.raises(ValueError):
        d.to_pandas("Q")
    m = eomc.modes(paths["quarter_car"])
    t = m.to_pandas()
    assert t.columns.tolist() == ["frequency_hz", "omega_squared", "zero_mode", "energy:body", "energy:wheel"]
    np.testing.assert_allclose(t[["energy:body", "energy:wheel"]].sum(axis=1), 1.0, rtol=1e-12)  # shares of one mode's energy
    assert m.to_pandas("damped").columns.tolist() == ["eigenvalue", "natural_hz", "damped_hz", "damping_ratio"]
    assert m.to_pandas("shapes").index.tolist() == ["zs", "zu"]
    run = eomc.simulate(paths["quarter_car"], paths["quarter_car_step"])["nominal"]
    df = run.to_pandas()
    assert isinstance(df, pd.DataFrame) and df.index.name == "t" and df.columns.tolist() == run.columns
    np.testing.assert_array_equal(df["zs"].to_numpy(), run.output("zs"))


def test_reprs_name_what_they_hold(paths):
    m = eomc.modes(paths["quarter_car"])
    assert repr(m).startswith("<eomc.Modes: 2 modes of zs, zu; f = [1.213, 10.56] Hz")
    run = eomc.simulate(paths["quarter_car"], paths["quarter_car_step"])["nominal"]
    assert repr(run).startswith("<eomc.Run 'nominal': rkg at h = 0.001 s, 201 samples, t = 0 to 2 s; outputs zs, zu, tyre, suspension")
    s = eomc.statics(paths["quarter_car_liftoff"])
    assert "under gravity" in repr(s) and "coordinate" in repr(s)
    f = eomc.frf(paths["quarter_car"], "zr", "zs", 1, 10, points=3)
    assert "zs/zr at 3 frequencies from 1 to 10 Hz" in repr(f)


def test_results_pickle_and_copy(paths):
    s = eomc.statics(paths["quarter_car_liftoff"])
    t = pickle.loads(pickle.dumps(s))
    assert type(t) is eomc.Statics and t.rows == s.rows and t.deflections == s.deflections
    d = copy.deepcopy(eomc.derive(paths["quarter_car"]))
    assert d.K[1, 1] == 176000.0


def test_to_pandas_without_pandas_says_what_to_install(paths, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas now raises ImportError
    with pytest.raises(ImportError, match="python3-pandas"):
        eomc.derive(paths["quarter_car"]).to_pandas()


def test_package_layout():
    # The extension inside the package, the package's files beside it (as they install).
    here = pathlib.Path(eomc.__file__).parent
    assert pathlib.Path(eomc._eomc.__file__).parent == here
    assert (here / "__init__.pyi").exists() and (here / "py.typed").exists()
    assert eomc.Error.__module__ == "eomc" and eomc.__version__ == eomc._eomc.__version__
