# eomc.sweep (python/analysis/expose_sweep.cpp) against the quarter car's closed-form frequencies
# and `eomc modes --sweep`'s sweep.csv.
import csv

import numpy as np
import pytest

import eomc

MS, MU, KS, KT = 250.0, 40.0, 16000.0, 160000.0  # tests/data/models/quarter_car.toml


def closed_form_hz(ks=KS, kt=KT):
    # Undamped 2-DOF: w^2 are the roots of ms mu w^4 - (ms (ks + kt) + mu ks) w^2 + ks kt = 0.
    b, c = (MS * (ks + kt) + MU * ks) / (MS * MU), ks * kt / (MS * MU)
    d = np.sqrt(b * b - 4 * c)
    return np.sqrt([(b - d) / 2, (b + d) / 2]) / (2 * np.pi)


def test_quarter_car_kt_sweep_equals_the_closed_form(paths):
    s = eomc.sweep(paths["quarter_car"], {"kt": (120000, 200000.0, 5)}, modes=3)
    assert s.parameter_names == ["kt"] and s.values.shape == (5, 1) and s.frequencies_hz.shape == (5, 3)
    np.testing.assert_array_equal(s.values[:, 0], [120000, 140000, 160000, 180000, 200000])
    for k, kt in enumerate(s.values[:, 0]):
        np.testing.assert_allclose(s.frequencies_hz[k, :2], closed_form_hz(kt=kt), rtol=1e-10)
    assert np.isnan(s.frequencies_hz[:, 2]).all()  # two modes only: the third column is empty, as in the CSV
    assert s.topologies == 1


def test_equals_the_commands_csv(paths, command, tmp_path):
    command("modes", paths["quarter_car"], "--sweep", "ks=12000:20000:3", "--sweep", "cs=800:1200:3", "--sweep-modes", 2,
            "-o", tmp_path)
    with open(tmp_path / "sweep.csv") as fh:
        rows = list(csv.DictReader(fh))
    df = eomc.sweep(paths["quarter_car"], {"ks": (12000, 20000, 3), "cs": ("800", np.float32(1200), np.int64(3))}, modes=2).to_pandas()
    assert ["point"] + df.columns.tolist() == list(rows[0])
    for column in df.columns:
        np.testing.assert_allclose(df[column].to_numpy(), [float(r[column]) for r in rows], rtol=1e-9)


def test_errors(paths, tmp_path):
    with pytest.raises(FileNotFoundError):
        eomc.sweep(tmp_path / "missing.toml", {"ks": (1, 2, 2)})
    with pytest.raises(eomc.UsageError):  # N = 0, refused by the same parser as --sweep
        eomc.sweep(paths["quarter_car"], {"ks": (1, 2, 0)})
    with pytest.raises(ValueError):
        eomc.sweep(paths["quarter_car"], {})
    with pytest.raises(TypeError):
        eomc.sweep(paths["quarter_car"], {"ks": (1, 2)})
