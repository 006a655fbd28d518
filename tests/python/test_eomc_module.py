# The eomc module: derive/check/modes against the command and closed forms, its errors.
import json
import subprocess

import numpy as np
import pytest

import eomc


def test_tractor_G_equals_the_commands_json(paths):
    # Independent route: the C++ command's JSON (the same exact rationals rounded once to double).
    out = subprocess.run([paths["eomc"], "print", paths["tractor"], "--format", "json", "--skip-check"],
                         check=True, capture_output=True, text=True, cwd=paths["source"]).stdout
    j = json.loads(out)
    d = eomc.derive(paths["tractor"])
    for ours, theirs in [("M", "M"), ("C", "C"), ("K", "K"), ("B_y", "B_road"), ("B_ydot", "B_road_rate"),
                         ("B_F", "B_load"), ("G", "G")]:
        expected = np.array(j[theirs]["values"], dtype=float)
        assert d[ours].shape == expected.shape, ours
        assert np.array_equal(d[ours], expected), ours  # exact: both print the same doubles
        assert d["rows"][ours] == j[theirs]["rows"], ours
        assert d["columns"][ours] == j[theirs]["columns"], ours
    assert d["G"].shape == (29, 2 * 29 + 2 * 18 + 3)
    assert d["coordinates"] == j["coordinates"]
    assert d["road_inputs"] == j["road_inputs"] and d["load_inputs"] == j["load_inputs"]


def test_set_overrides_a_parameter_exactly(paths):
    # Quarter car: K = [[ks, -ks], [-ks, ks + kt]] (hand result), ks = 32000 by `set`.
    d = eomc.derive(paths["quarter_car"], set={"ks": 32000.0})
    assert d["coordinates"] == ["zs", "zu"]
    np.testing.assert_array_equal(d["K"], [[32000.0, -32000.0], [-32000.0, 192000.0]])
    np.testing.assert_array_equal(d["M"], [[250.0, 0.0], [0.0, 40.0]])
    np.testing.assert_array_equal(d["B_y"], [[0.0], [160000.0]])


def test_unknown_parameter_raises_key_error(paths):
    with pytest.raises(KeyError, match="nope"):
        eomc.derive(paths["quarter_car"], set={"nope": 1.0})


def test_check_reports_identical_routes(paths):
    text, identical = eomc.check(paths["quarter_car"])
    assert identical is True
    assert text.startswith("eomc check ")
    assert "identical" in text.lower()


def test_modes_of_the_quarter_car_equal_the_closed_form(paths):
    # Undamped 2-DOF: w^2 are the roots of ms mu w^4 - (ms (ks + kt) + mu ks) w^2 + ks kt = 0.
    ms, mu, ks, kt = 250.0, 40.0, 16000.0, 160000.0
    b, c = (ms * (ks + kt) + mu * ks) / (ms * mu), ks * kt / (ms * mu)
    w2 = np.array([(b - np.sqrt(b * b - 4 * c)) / 2, (b + np.sqrt(b * b - 4 * c)) / 2])
    m = eomc.modes(paths["quarter_car"])
    np.testing.assert_allclose(m["frequencies_hz"], np.sqrt(w2) / (2 * np.pi), rtol=1e-12)
    assert m["zero_modes"] == 0 and m["zero_mode"] == [False, False]
    V = m["shapes"]
    np.testing.assert_allclose(V.T @ np.diag([ms, mu]) @ V, np.eye(2), atol=1e-12)  # mass-normalized
    assert len(m["damping_ratios"]) == 2 and all(0 < z < 1 for z in m["damping_ratios"])


def test_model_error_carries_file_line_column(paths, tmp_path):
    text = open(paths["quarter_car"]).read().replace('stiffness = "ks"', 'stiffness = "kss"')
    bad = tmp_path / "bad.toml"
    bad.write_text(text)
    line = next(i for i, l in enumerate(text.splitlines(), 1) if 'stiffness = "kss"' in l)
    with pytest.raises(eomc.ModelError) as e:
        eomc.derive(str(bad))
    assert isinstance(e.value, Exception)
    assert e.value.file == str(bad)
    assert e.value.line == line
    assert e.value.column > 0
    assert "kss" in e.value.message
    assert str(e.value).startswith(f"{bad}:{line}:{e.value.column}: error: ")
    assert e.value.exit_code == 2


def test_missing_file_raises_file_not_found_not_abort(tmp_path):
    with pytest.raises(FileNotFoundError) as e:
        eomc.derive(tmp_path / "missing.toml")  # a pathlib.Path, as os.PathLike
    assert isinstance(e.value, eomc.Error) and isinstance(e.value, eomc.FileNotFoundError)
    assert e.value.filename == str(tmp_path / "missing.toml")
    assert e.value.exit_code == 5


def test_exception_hierarchy_and_bad_arguments(paths, tmp_path):
    assert issubclass(eomc.ModelError, eomc.Error) and issubclass(eomc.SimulationError, eomc.Error)
    assert issubclass(eomc.UsageError, ValueError) and issubclass(eomc.UsageError, eomc.Error)
    scenario = tmp_path / "s.toml"
    scenario.write_text('[scenario]\nduration = 0.5\nstep = 0.001\noutputs = ["zs"]\n')
    with pytest.raises(ValueError) as e:  # a step that cannot be honoured is refused, never ignored
        eomc.simulate(paths["quarter_car"], scenario, step=-1)
    assert isinstance(e.value, eomc.UsageError) and e.value.exit_code == 1
    assert "--step" in str(e.value) and "got -1" in str(e.value)
    # An explicit method beyond its stability limit: rk4 at 0.1 s on the wheel-hop mode of
    # sqrt((ks + kt) / mu) = 66 rad/s (limit 2.83 / 66 = 0.043 s), from a displaced wheel.
    unstable = tmp_path / "unstable.toml"
    unstable.write_text('[scenario]\nduration = 20\nstep = 0.001\noutputs = ["zs"]\n\n[initial]\nzu = 0.01\n')
    with pytest.raises(eomc.SimulationError) as s:
        eomc.simulate(paths["quarter_car"], unstable, method="rk4", step=0.1)
    assert s.value.exit_code == 6 and s.value.file == str(unstable)
    assert s.value.time is not None and 0 < s.value.time <= 20


def test_numpy_scalars_and_paths_in_set(paths):
    import numpy as np
    a = eomc.derive(paths["quarter_car"], set={"ks": np.float32(20000.0), "mu": np.int64(50)})
    b = eomc.derive(str(paths["quarter_car"]), set={"ks": 20000, "mu": 50})
    np.testing.assert_array_equal(a["K"], b["K"])
    np.testing.assert_array_equal(a["M"], b["M"])
    with pytest.raises(TypeError):
        eomc.derive(paths["quarter_car"], set={"ks": np.bool_(True)})


def test_a_large_motion_model_is_refused_not_linearized_silently(paths):
    # Its linear matrices would be the linearization about the equilibrium, not M(q) q'' = f.
    pendulum = paths["source"] / "tests" / "data" / "models" / "large" / "pendulum.toml"
    with pytest.raises(eomc.ModelError, match="large-motion model"):
        eomc.derive(pendulum)
