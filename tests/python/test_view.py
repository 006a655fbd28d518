# eomc.view: the page of `eomc view` as a string, for a notebook to show inline.
import json

import pytest

import eomc


def scene_of(html):
    start = html.index('data-eomc="scene">') + len('data-eomc="scene">')
    return json.loads(html[start:html.index("</script>", start)])


def test_view_returns_the_modes_page(paths):
    html = eomc.view(paths["quarter_car"])
    assert html.startswith("<!doctype html>")
    assert "The MIT License" in html  # three.js's licence travels with it
    scene = scene_of(html)
    assert scene["name"] == "quarter_car"
    modes = eomc.modes(paths["quarter_car"])
    shapes = [m["shape"] for m in scene["cases"][0]["modes"]]
    coordinates = scene["cases"][0]["coordinates"]
    for j, shape in enumerate(shapes):
        for i, name in enumerate(modes["coordinates"]):
            assert shape[coordinates.index(name)] == pytest.approx(modes["shapes"][i, j], rel=1e-6, abs=1e-12)


def test_view_of_a_run_and_its_modes(paths):
    html = eomc.view(paths["tractor"], paths["bump"], modes=True, set={"M5": 130})
    scene = scene_of(html)
    assert [c["name"] for c in scene["cases"]] == ["soft", "stiff"]
    assert all("run" in c and "modes" in c for c in scene["cases"])


def test_view_errors_are_model_errors(paths, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[model]\nname = \"bad\"\n")
    with pytest.raises(eomc.ModelError):
        eomc.view(str(bad))
