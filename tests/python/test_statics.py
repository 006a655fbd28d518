# eomc.statics (python/analysis/expose_statics.cpp) against the closed form and `eomc statics`.
import csv
import io

import numpy as np
import pytest

import eomc

# tests/data/models/quarter_car.toml's values; quarter_car_liftoff.toml adds g = 9.81 m/s^2.
MS, MU, KS, KT, G = 250.0, 40.0, 16000.0, 160000.0, 9.81


def test_quarter_car_deflections_equal_m_g_over_k(paths):
    # Closed form (coordinates up, from the unstressed springs): the tyre carries both weights,
    # zu = -(ms + mu) g / kt; the suspension the body's, zs - zu = -ms g / ks.
    s = eomc.statics(paths["quarter_car_liftoff"])
    assert s.nonlinear and s.gravity and s.model == "quarter_car_liftoff"
    zu = -(MS + MU) * G / KT
    zs = zu - MS * G / KS
    assert s.deflections == pytest.approx({"zs": zs, "zu": zu}, rel=1e-12)  # Newton on a linear system: exact to rounding
    # The contact's load, compression positive: both weights.
    assert list(s.contacts.values()) == pytest.approx([(MS + MU) * G], rel=1e-12)


def test_rows_equal_the_commands_csv(paths, command):
    # The command prints each value with 17 significant digits: the same doubles.
    text = command("statics", paths["quarter_car_liftoff"], "--format", "csv")
    rows = [(r["kind"], r["name"], float(r["value"])) for r in csv.DictReader(io.StringIO(text))]
    s = eomc.statics(paths["quarter_car_liftoff"])
    assert [(r.kind, r.name, r.value) for r in s.rows] == rows
    assert s.to_pandas().columns.tolist() == ["kind", "name", "value", "note"]


def test_set_changes_the_equilibrium(paths):
    # Twice the tyre stiffness: half the wheel's deflection (closed form above).
    s = eomc.statics(paths["quarter_car_liftoff"], set={"kt": np.float64(2 * KT)})
    assert s.deflections["zu"] == pytest.approx(-(MS + MU) * G / (2 * KT), rel=1e-12)


def test_a_model_without_gravity_has_no_rows(paths):
    s = eomc.statics(paths["quarter_car"])
    assert not s.nonlinear and s.rows == [] and s.deflections == {}
    assert "equilibrium is the reference" in repr(s)


def test_errors(tmp_path):
    with pytest.raises(FileNotFoundError) as e:
        eomc.statics(tmp_path / "missing.toml")
    assert isinstance(e.value, eomc.Error) and e.value.exit_code == 5
