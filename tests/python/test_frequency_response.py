# eomc.frf (python/analysis/expose_frequency_response.cpp) against a hand-derived quarter car and
# against the CSV that `eomc frf` writes for the same request.
import csv

import numpy as np
import pytest

import eomc

MS, MU, KS, KT, CS = 250.0, 40.0, 16000.0, 160000.0, 1000.0  # tests/data/models/quarter_car.toml


def hand_zs_per_zr(f_hz):
    # Independent derivation: (K - w^2 M + j w C) q = [0, kt] zr, the tyre undamped (B_ydot = 0).
    out = []
    for f in np.atleast_1d(f_hz):
        w = 2 * np.pi * f
        Z = np.array([[KS - w * w * MS + 1j * w * CS, -KS - 1j * w * CS],
                      [-KS - 1j * w * CS, KS + KT - w * w * MU + 1j * w * CS]])
        out.append(np.linalg.solve(Z, [0.0, KT])[0])
    return np.array(out)


def test_quarter_car_equals_the_hand_derivation(paths):
    r = eomc.frf(paths["quarter_car"], "zr", ["zs", "zs''"], 0.5, 30, points=60, log=True)
    assert r.inputs == ["zr"] and r.outputs == ["zs", "zs''"] and r.case == ""
    assert r.H.shape == (60, 2, 1) and r.H.dtype == np.complex128 and not r.singular.any()
    f = r.frequencies_hz
    np.testing.assert_allclose(f, np.geomspace(0.5, 30, 60), rtol=1e-12)
    h = hand_zs_per_zr(f)
    np.testing.assert_allclose(r.response("zs", "zr"), h, rtol=1e-10)  # two LU solves of the same 2x2 system
    np.testing.assert_allclose(r.response("zs''", "zr"), -(2 * np.pi * f) ** 2 * h, rtol=1e-10)
    # Static limit: the body follows the road (|H| -> 1 as f -> 0); natural frequencies as modes gives them.
    assert abs(r.magnitude("zs", "zr")[0] - 1) < 0.25
    np.testing.assert_allclose(r.natural_hz, eomc.modes(paths["quarter_car"]).frequencies_hz, rtol=1e-12)


def test_equals_the_commands_csv(paths, command, tmp_path):
    command("frf", paths["quarter_car"], "--input", "zr", "--output", "zs", "--output", "zs''", "--from", 0.5, "--to", 30,
            "--points", 40, "--log", "-o", tmp_path)
    with open(tmp_path / "frf.csv") as fh:
        rows = list(csv.DictReader(fh))
    df = eomc.frf(paths["quarter_car"], ["zr"], ["zs", "zs''"], 0.5, 30, points=40, log=True).to_pandas()
    assert ["frequency_hz"] + df.columns.tolist() == list(rows[0])  # the CSV's header, column for column
    assert len(df) == len(rows) == 40
    for column in df.columns:
        theirs = np.array([float(r[column]) for r in rows])
        # The command prints 10 significant digits; phases near 0 deg compared absolutely.
        np.testing.assert_allclose(df[column].to_numpy(), theirs, rtol=1e-9, atol=1e-9 * np.abs(theirs).max())
    np.testing.assert_allclose(df.index.to_numpy(), [float(r["frequency_hz"]) for r in rows], rtol=1e-9)


def test_a_scenario_gives_one_response_per_case(paths):
    cases = eomc.frf(paths["quarter_car"], "zr", "zs", 1, 10, points=5, scenario=paths["quarter_car_step"])
    assert list(cases) == ["nominal"] and isinstance(cases["nominal"], eomc.FrequencyResponse)
    assert cases["nominal"].case == "nominal"


def test_set_and_numpy_scalars(paths):
    # ks = 32000 by set (a NumPy scalar), the grid ends as NumPy scalars too: the hand result moves with it.
    r = eomc.frf(paths["quarter_car"], "zr", "zs", np.float32(2.0), np.int64(4), points=np.int64(3), set={"cs": np.int64(0)})
    w = 2 * np.pi * r.frequencies_hz
    zs = [np.linalg.solve(np.array([[KS - x * x * MS, -KS], [-KS, KS + KT - x * x * MU]]), [0.0, KT])[0] for x in w]
    np.testing.assert_allclose(r.response("zs", "zr").real, zs, rtol=1e-10)


def test_errors(paths, tmp_path):
    with pytest.raises(FileNotFoundError):
        eomc.frf(tmp_path / "missing.toml", "zr", "zs", 1, 10)
    with pytest.raises(ValueError) as e:  # the grid's checks (0 < from < to): a UsageError
        eomc.frf(paths["quarter_car"], "zr", "zs", -1, 10)
    assert isinstance(e.value, eomc.UsageError) and e.value.exit_code == 1
    with pytest.raises(eomc.UsageError, match="nope"):
        eomc.frf(paths["quarter_car"], "zr", "nope", 1, 10)
    with pytest.raises(KeyError):
        eomc.frf(paths["quarter_car"], "zr", "zs", 1, 10).response("zu", "zr")


def test_library_warnings_are_python_warnings(paths):
    # The command prints "warning: --skip-check ..." on stderr; Python gets a UserWarning.
    with pytest.warns(UserWarning, match="skip-check"):
        eomc.frf(paths["quarter_car"], "zr", "zs", 1, 10, points=3, skip_check=True)
