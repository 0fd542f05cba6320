"""``kbpaint strokes stats``: per-layer counts, lengths, density on the skin and mass crossings."""
from __future__ import annotations

import numpy as np
import pytest

from kbpaint.cli.main import main
from kbpaint.engine.perception.objects import SKIN
from kbpaint.renderer.model import Stroke, StrokeList
from kbpaint.renderer.stats import stroke_stats


def _stroke(i, layer, nodes):
    nodes = np.asarray(nodes, float) / 100
    n = len(nodes)
    return Stroke(i, layer, i, "flat", nodes, np.full(n, 0.04), np.ones(n), (0.5, 0.5, 0.5), 0, 1.0)


def test_the_figures_of_a_made_stroke_list():
    gross = np.zeros((100, 100), np.float32)
    gross[:, 50:] = 2                                   # two masses, left and right
    obj = np.zeros((100, 100), np.float32)
    obj[:50, :] = SKIN                                  # skin on the top half: 5,000 px²
    strokes = StrokeList(100, 100, (1, 1, 1), [
        _stroke(0, 0, [(10, 10), (40, 10)]),            # on skin, inside the left mass, 30 px
        _stroke(1, 0, [(30, 70), (70, 70)]),            # off skin, across the masses, 40 px
        _stroke(2, 1, [(60, 20), (60, 30)]),            # on skin, inside the right mass, 10 px
    ])
    rows = {r["layer"]: r for r in stroke_stats(strokes, {"gross_tone": gross, "object": obj})}
    assert rows[0]["strokes"] == 2 and rows[0]["crossing"] == 0.5 and rows[0]["length_median"] == 35.0
    assert rows[0]["skin_density"] == 2.0 and rows[1]["skin_density"] == 2.0   # 1 stroke per 5,000 px²
    assert rows[None]["strokes"] == 3 and abs(rows[None]["crossing"] - 1 / 3) < 1e-3
    assert rows[1]["width_median"] == 4.0 and rows[0]["plane_density"] is None
    feature = np.zeros((100, 100), np.float32)
    feature[:50, 50:] = 1                               # the right half of the skin is a feature
    rows = {r["layer"]: r for r in stroke_stats(strokes, {"gross_tone": gross, "object": obj, "feature": feature})}
    assert rows[0]["plane_density"] == 4.0 and rows[1]["plane_density"] == 0.0  # 1 stroke per 2,500 px² of planes
    # against each level's own masses: the first level sees one mass, the second (and after) the photo's two
    levels = [np.zeros((100, 100), np.uint8), np.where(np.arange(100) < 25, 0, 1)[None, :].repeat(100, 0)]
    rows = {r["layer"]: r for r in stroke_stats(strokes, {"gross_tone": gross, "object": obj}, levels)}
    assert rows[0]["crossing"] == 0.0 and rows[1]["crossing"] == 0.0
    levels[1] = np.where(np.arange(100) < 25, 0, 1)[:, None].repeat(100, 1)   # the second level cut at y = 25
    assert {r["layer"]: r for r in stroke_stats(strokes, {"gross_tone": gross, "object": obj}, levels)}[1]["crossing"] == 1.0
    with pytest.raises(ValueError, match="not the percepts' size"):
        stroke_stats(strokes, {"gross_tone": gross, "object": obj}, [np.zeros((50, 50), np.uint8)])


def test_the_command_on_a_painting(tmp_path, capsys):
    assert main(["analyze", "--demo", "--long-side", "192", "-o", str(tmp_path / "an")]) == 0
    assert main(["paint", "--percepts", str(tmp_path / "an"), "-o", str(tmp_path / "p.png"),
                 "--strokes", str(tmp_path / "s.json")]) == 0
    capsys.readouterr()
    assert main(["strokes", "stats", str(tmp_path / "s.json"), "--percepts", str(tmp_path / "an"), "--json"]) == 0
    import json

    rows = json.loads(capsys.readouterr().out)
    total = rows[-1]
    assert total["layer"] is None and total["strokes"] == sum(r["strokes"] for r in rows[:-1])
    # the first layer's strokes are the longest and widest: the masses before the detail
    assert rows[0]["width_median"] == max(r["width_median"] for r in rows[:-1])
    # against each level's own masses (the annotations it was painted from)
    assert main(["infer", "--percepts", str(tmp_path / "an"), "-o", str(tmp_path / "a.npz")]) == 0
    capsys.readouterr()
    assert main(["strokes", "stats", str(tmp_path / "s.json"), "--percepts", str(tmp_path / "an"),
                 "--annotations", str(tmp_path / "a.npz"), "--json"]) == 0
    own = json.loads(capsys.readouterr().out)
    assert [r["strokes"] for r in own] == [r["strokes"] for r in rows]
    assert own[0]["crossing"] < rows[0]["crossing"]  # the first level's masses are the ones its strokes stay in
    assert main(["strokes", "stats", str(tmp_path / "s.json"), "--percepts", str(tmp_path / "an"),
                 "--annotations", str(tmp_path / "an")]) == 2
    assert "annotations" in capsys.readouterr().err
