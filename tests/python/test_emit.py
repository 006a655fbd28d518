# eomc.emit (python/output/expose_emit.cpp): the same bytes as `eomc emit`, written only where changed.
import os

import pytest

import eomc


def test_files_equal_the_commands(paths, command, tmp_path):
    # The banner names the model file as given: both get the same relative path, from the source tree.
    rel = os.path.relpath(paths["quarter_car"], paths["source"])
    command("emit", rel, "-o", tmp_path / "cmd", "--python")
    cwd = os.getcwd()
    os.chdir(paths["source"])
    try:
        e = eomc.emit(rel, python=True)
    finally:
        os.chdir(cwd)
    assert sorted(e.files) == sorted(os.listdir(tmp_path / "cmd"))
    assert {"quarter_car.hpp", "quarter_car.cpp", "quarter_car_python.cpp"} <= set(e.files)
    for name, text in e.files.items():
        assert text == (tmp_path / "cmd" / name).read_text(), name
    assert e.directory is None and e.changed is None and "not written" in repr(e)


def test_writes_only_what_changed(paths, tmp_path):
    out = tmp_path / "gen"
    first = eomc.emit(paths["quarter_car"], out)
    assert first.changed == len(first.files) == 2 and first.directory == str(out)
    assert (out / "quarter_car.hpp").read_text() == first.files["quarter_car.hpp"]
    assert eomc.emit(paths["quarter_car"], out).changed == 0


def test_errors(paths, tmp_path):
    with pytest.raises(FileNotFoundError):
        eomc.emit(tmp_path / "missing.toml")
    with pytest.raises(eomc.ModelError) as e:  # no Python module for a model with gravity (exit code 3)
        eomc.emit(paths["quarter_car_liftoff"], python=True)
    assert e.value.exit_code == 3


def test_skip_check_warns(paths):
    with pytest.warns(UserWarning, match="unverified"):
        eomc.emit(paths["quarter_car"], skip_check=True)
