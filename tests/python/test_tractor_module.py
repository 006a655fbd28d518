# The tractor's generated solver module (eomc_add_model(... PYTHON)) with SciPy against the
# runtime's exact (matrix exponential) method, and its argument checks.
import numpy as np
import pytest
from scipy.integrate import solve_ivp

import eomc
import tractor

T_BUMP = 0.6815  # the half-sine bump of eq 155 ends here: a kink of the input


def bump(t):
    u = np.zeros(tractor.System.n_inputs)
    if 0 <= t <= T_BUMP:
        i33, i73 = tractor.System.input_names.index("y33"), tractor.System.input_names.index("y73")
        j33, j73 = tractor.System.input_names.index("y33_dot"), tractor.System.input_names.index("y73_dot")
        u[i33] = u[i73] = -0.416 * np.sin(4.61 * t)
        u[j33] = u[j73] = -0.416 * 4.61 * np.cos(4.61 * t)
    return u


def test_solve_ivp_reproduces_the_exact_method_bump_run(paths):
    # Reference: `eomc simulate` (the derivation in process, exact method at 1 ms, samples every
    # 20 ms), case "stiff" (EI, JG x10). Tolerance 1e-8 ft on x10, x12, x3 (peak about 0.4 ft; measured
    # differences 3e-11 to 1e-10 ft):
    # DOP853 at rtol 1e-10, atol 1e-12 and the exact method (within 1e-9 of a fine reference,
    # tests/analysis/test_simulate.cpp) are both far below it.
    ref = eomc.simulate(paths["tractor"], paths["bump"], skip_check=True)["stiff"]
    assert ref["method"].startswith("exponential")
    s = tractor.System()
    s["EI"] = 1.33e7
    s["JG"] = 1.06e7
    t_eval = ref["t"]
    x0 = np.zeros(tractor.System.n_states)
    pieces = []
    for t0, t1 in [(0.0, T_BUMP), (T_BUMP, t_eval[-1])]:  # restart at the kink
        te = t_eval[(t_eval >= t0) & (t_eval < t1)] if t1 < t_eval[-1] else t_eval[t_eval >= t0]
        sol = solve_ivp(lambda t, x: s.rhs(t, x, bump(t)), (t0, t1), x0, method="DOP853", rtol=1e-10, atol=1e-12,
                        t_eval=te, dense_output=True)
        assert sol.success
        pieces.append(sol.y)
        x0 = sol.sol(t1)
    y = np.hstack(pieces)
    assert y.shape[1] == len(t_eval)
    for name in ["x10", "x12", "x3"]:
        got = y[tractor.System.state_names.index(name)]
        want = ref["values"][:, ref["columns"].index(name)]
        assert np.max(np.abs(got - want)) < 1e-8, name
    assert np.max(np.abs(ref["values"][:, ref["columns"].index("x10")])) > 0.1  # the bump moved the wheel


def test_rhs_is_A_x_plus_B_u():
    s = tractor.System()
    rng = np.random.default_rng(1)
    x, u = rng.standard_normal(s.n_states), rng.standard_normal(s.n_inputs)
    np.testing.assert_allclose(s.rhs(0.0, x, u), s.A @ x + s.B @ u, rtol=1e-12, atol=1e-9)


def test_parameters_by_name():
    s = tractor.System()
    assert s["EI"] == 1330000.0  # models/tractor.toml, Table V
    a_soft = s.A.copy()
    s["EI"] = 1.33e7
    assert s["EI"] == 1.33e7 and s.parameters["EI"] == 1.33e7
    assert not np.array_equal(a_soft, s.A)
    assert "JG" in tractor.System.parameter_names
    with pytest.raises(KeyError):
        s["nope"] = 1.0
    with pytest.raises(KeyError):
        s["nope"]


def test_names():
    assert tractor.System.coordinate_names[:2] == ["x1", "x2"] and len(tractor.System.coordinate_names) == 29
    assert tractor.System.state_names[29] == "x1_dot" and len(tractor.System.state_names) == 58
    assert tractor.System.input_names[-3:] == ["FDB1", "FDB2", "FDB3"]
    assert len(tractor.System.output_names) == tractor.System.n_outputs == 81


def test_wrong_lengths_raise_value_error():
    s = tractor.System()
    with pytest.raises(ValueError, match="x must be a 1-D array of length 58"):
        s.rhs(0.0, np.zeros(57), np.zeros(39))
    with pytest.raises(ValueError, match="u must be a 1-D array of length 39"):
        s.rhs(0.0, np.zeros(58), np.zeros(40))
    with pytest.raises(ValueError):
        s.outputs(np.zeros((58, 1)), np.zeros(39))
    assert s.outputs(np.zeros(58), np.zeros(39)).shape == (81,)
