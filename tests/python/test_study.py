# eomc.study (python/analysis/expose_study.cpp) against closed forms, eomc.simulate and the files of
# `eomc simulate --draw/--sweep --stat`.
import csv
import pathlib

import numpy as np
import pytest

import eomc

from test_sweep import closed_form_hz


def test_grid_study_f1_and_peak(paths, tmp_path):
    # The study's peak is over every integration step: the same as simulate's samples when it
    # keeps every step (output_every = 1 instead of the scenario's 10).
    every_step = tmp_path / "every_step.toml"
    every_step.write_text(pathlib.Path(paths["quarter_car_step"]).read_text().replace("output_every = 10", "output_every = 1"))
    s = eomc.study(paths["quarter_car"], every_step, ["f1", "peak:zs"], sweep={"ks": (12000, 20000, 3)})
    assert s.case == "nominal" and s.parameter_names == ["ks"] and s.statistic_labels == ["f1", "peak:zs"]
    assert s.parameters.shape == (3, 1) and s.statistics.shape == (3, 2)
    np.testing.assert_array_equal(s.parameters[:, 0], [12000, 16000, 20000])
    for k, ks in enumerate(s.parameters[:, 0]):
        assert s.statistics[k, 0] == pytest.approx(closed_form_hz(ks=ks)[0], rel=1e-10)
        # The study integrates a model program, simulate the derived matrices: the same numbers to rounding.
        run = eomc.simulate(paths["quarter_car"], every_step, set={"ks": ks})["nominal"]
        assert s.statistics[k, 1] == pytest.approx(np.abs(run.output("zs")).max(), rel=1e-9)
    assert s.summary["f1"]["min"] == pytest.approx(s.statistics[:, 0].min(), rel=1e-15)


def test_monte_carlo_equals_the_commands_files(paths, command, tmp_path):
    command("simulate", paths["quarter_car"], paths["quarter_car_step"], "--draw", "cs=normal:1000:100", "--samples", 6,
            "--seed", 7, "--stat", "peak:zs", "--stat", "f1", "-o", tmp_path)
    s = eomc.study(paths["quarter_car"], paths["quarter_car_step"], ["peak:zs", "f1"], draws={"cs": ("normal", 1000, 100)},
                   samples=6, seed=7, threads=1)
    with open(tmp_path / "samples.csv") as fh:
        rows = list(csv.DictReader(fh))
    df = s.to_pandas()
    assert ["point"] + df.columns.tolist() == list(rows[0]) == ["point", "cs", "peak:zs", "f1"]
    for column in df.columns:
        np.testing.assert_allclose(df[column].to_numpy(), [float(r[column]) for r in rows], rtol=1e-9)
    with open(tmp_path / "summary.csv") as fh:
        summary = {r["statistic"]: r for r in csv.DictReader(fh)}
    for label, values in s.summary.items():
        for key, value in values.items():
            assert value == pytest.approx(float(summary[label][key]), rel=1e-9, abs=1e-12), (label, key)
    assert s.to_pandas("summary").columns.tolist() == ["mean", "std", "min", "p5", "p50", "p95", "max"]
    # A point's result depends on its seed and index alone, not on the threads.
    t2 = eomc.study(paths["quarter_car"], paths["quarter_car_step"], ["peak:zs", "f1"], draws={"cs": ("normal", 1000, 100)},
                    samples=6, seed=7, threads=2)
    np.testing.assert_array_equal(t2.statistics, s.statistics)
    np.testing.assert_array_equal(t2.parameters, s.parameters)


def test_errors(paths, tmp_path):
    with pytest.raises(FileNotFoundError):
        eomc.study(paths["quarter_car"], tmp_path / "missing.toml", "f1", sweep={"ks": (1, 2, 2)})
    with pytest.raises(eomc.UsageError):
        eomc.study(paths["quarter_car"], paths["quarter_car_step"], "max:zs", sweep={"ks": (1, 2, 2)})
    with pytest.raises(ValueError):
        eomc.study(paths["quarter_car"], paths["quarter_car_step"], "f1", draws={"cs": ("poisson", 1, 2)}, samples=2)
    with pytest.raises(ValueError):
        eomc.study(paths["quarter_car"], paths["quarter_car_step"], "f1", sweep={"ks": (1, 2, 2)}, step=-1)
