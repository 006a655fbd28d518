# A session as a notebook runs it, cell after cell on one model (issue 21's "done when"): derive
# and show the equations as LaTeX, a DataFrame, frf and statics, then each exception type.
import pathlib

import numpy as np
import pytest

import eomc


def test_a_notebook_session(paths, tmp_path):
    pd = pytest.importorskip("pandas")
    qc = pathlib.Path(paths["quarter_car"])  # os.PathLike throughout

    # In [1]: the equations; Jupyter calls _repr_latex_ to show them.
    d = eomc.derive(qc)
    assert r"\mathit{ks} + \mathit{kt}" in d._repr_latex_()  # K(zu, zu), hand result
    # In [2]: G as a table with named rows and columns.
    g = d.to_pandas()
    assert isinstance(g, pd.DataFrame) and g.loc["zu_ddot", "zr"] == 4000.0  # kt / mu = 160000 / 40
    # In [3]: the response of the body to the road at the body bounce (1.2132 Hz, eomc.modes): above 1.
    r = eomc.frf(qc, "zr", "zs", 1.2132, 1.2133, points=2)
    assert r.magnitude("zs", "zr")[0] > 1
    # In [4]: statics of the same car under gravity: the tyre carries both weights, (ms + mu) g.
    s = eomc.statics(qc.with_name("quarter_car_liftoff.toml"))
    assert sum(s.contacts.values()) == pytest.approx((250 + 40) * 9.81, rel=1e-12)

    # In [5]: each error, by its class.
    bad = tmp_path / "bad.toml"
    bad.write_text(qc.read_text().replace('mass = "ms"', 'mass = "mss"'))
    with pytest.raises(eomc.ModelError) as e:
        eomc.derive(bad)
    assert e.value.exit_code == 2 and "mss" in str(e.value)
    with pytest.raises(FileNotFoundError) as f:
        eomc.modes(tmp_path / "missing.toml")
    assert isinstance(f.value, eomc.FileNotFoundError)
    with pytest.raises(ValueError) as u:
        eomc.frf(qc, "zr", "zs", 10, 1)  # to below from
    assert isinstance(u.value, eomc.UsageError)
    unstable = tmp_path / "unstable.toml"
    unstable.write_text('[scenario]\nduration = 5\nstep = 0.001\noutputs = ["zs"]\n\n[initial]\nzu = 0.01\n')
    with pytest.raises(eomc.SimulationError) as r:  # rk4 at 0.1 s, beyond its limit 2.83 / 66 rad/s
        eomc.simulate(qc, unstable, method="rk4", step=0.1)
    assert r.value.time is not None and 0 < r.value.time <= 5
    for error in (e, f, u, r):
        assert isinstance(error.value, eomc.Error)
    with pytest.raises(KeyError):
        eomc.derive(qc, set={"nope": 1})
    with pytest.raises(TypeError):
        eomc.derive(qc, set={"ks": np.bool_(True)})
