# eomc.psd (python/analysis/expose_psd.cpp) against `eomc psd` and against the spectral integral
# of eomc.frf's response on the same grid.
import csv
import json

import numpy as np
import pytest

import eomc

ROAD = """[road]
description = "ISO 8608 class C"
class = "C"
tracks = "identical"

[wheels]
zr = { track = "left", distance = 0 }
"""


@pytest.fixture
def road(tmp_path):
    path = tmp_path / "road.toml"
    path.write_text(ROAD)
    return path


def test_rms_is_the_integral_of_the_frf_over_the_road_psd(paths, road):
    # Independent route: S_zs(f) = |H_zs/zr(f)|^2 G(f), G(f) = Gd(f/v)/v with ISO 8608 class C's
    # Gd(n) = 256e-6 m^3 (n / 0.1)^-2; the RMS the square root of its trapezoidal integral on the grid.
    v = 20.0
    r = eomc.psd(paths["quarter_car"], road, v, outputs=["zs", "zs''"], points=400)
    f = r.frequencies_hz
    np.testing.assert_allclose(f, np.geomspace(0.5, 50, 400), rtol=1e-12)
    G = 256e-6 * (f / v / 0.1) ** -2 / v
    np.testing.assert_allclose(r.road_psd, G, rtol=1e-12)
    h = eomc.frf(paths["quarter_car"], "zr", "zs", 0.5, 50, points=400, log=True).response("zs", "zr")
    S = np.abs(h) ** 2 * G
    np.testing.assert_allclose(r.psd[:, 0], S, rtol=1e-9)
    np.testing.assert_allclose(r.psd[:, 1], (2 * np.pi * f) ** 4 * S, rtol=1e-9)
    trapezoid = np.sqrt(np.sum(0.5 * (S[1:] + S[:-1]) * np.diff(f)))
    assert r.rms["zs"] == pytest.approx(trapezoid, rel=1e-9)


def test_equals_the_commands_files(paths, road, command, tmp_path):
    command("psd", paths["quarter_car"], road, "--speed", 20, "--output", "zs", "--output", "zs''", "--output", "tyre",
            "--comfort", "zs''=z", "-o", tmp_path / "out")
    with open(tmp_path / "out" / "psd.json") as fh:
        j = json.load(fh)
    r = eomc.psd(paths["quarter_car"], road, 20, outputs=["zs", "zs''", "tyre"], comfort="zs''=z")
    assert r.outputs == ["zs", "zs''", "tyre"]
    for name, value in j["rms"].items():
        assert r.rms[name] == pytest.approx(value, rel=1e-15), name  # the JSON prints the shortest exact text
    assert [c["weighted_rms"] for c in r.comfort] == pytest.approx([c["weighted_rms"] for c in j["comfort"]], rel=1e-15)
    assert r.comfort[0]["weighting"] == "Wk" and r.comfort[0]["axis"] == "z"
    # The tutorial's figure (docs/tutorial.md, section 6): 1.15943 m/s^2 weighted, below the unweighted 1.37434.
    assert r.comfort[0]["weighted_rms"] == pytest.approx(1.15943, abs=5e-6) and r.rms["zs''"] == pytest.approx(1.37434, abs=5e-6)
    with open(tmp_path / "out" / "psd.csv") as fh:
        rows = list(csv.DictReader(fh))
    df = r.to_pandas()
    assert ["frequency_hz"] + df.columns.tolist() == list(rows[0])
    for column in df.columns:
        np.testing.assert_allclose(df[column].to_numpy(), [float(x[column]) for x in rows], rtol=1e-9)


def test_errors(paths, road, tmp_path):
    with pytest.raises(FileNotFoundError) as e:
        eomc.psd(paths["quarter_car"], tmp_path / "no_road.toml", 20, outputs="zs")
    assert e.value.filename == str(tmp_path / "no_road.toml")
    with pytest.raises(ValueError):  # nothing asked for
        eomc.psd(paths["quarter_car"], road, 20)
    with pytest.raises(eomc.UsageError):  # the speed must be positive
        eomc.psd(paths["quarter_car"], road, 0, outputs="zs")
    with pytest.raises(ValueError):  # an axis that ISO 2631-1 does not have
        eomc.psd(paths["quarter_car"], road, 20, comfort="zs''=w")
