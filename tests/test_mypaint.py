"""``kbpaint render --engine mypaint``: the stroke list replayed through libmypaint."""
from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
from PIL import Image

from kbpaint.cli.main import main
from kbpaint.engine.errors import KbpaintError


def _available() -> bool:
    try:
        from kbpaint.renderer.mypaint import library, preset_text

        library()
        preset_text("tanda/oil-03-paint")
    except KbpaintError:
        return False
    return True


needs_mypaint = pytest.mark.skipif(not _available(), reason="libmypaint and mypaint-brushes are not installed "
                                                            "(apt-get install libmypaint-1.5-1 mypaint-brushes)")


@pytest.fixture(scope="module")
def painted(tmp_path_factory):
    d = tmp_path_factory.mktemp("mypaint")
    assert main(["paint", "--demo", "--long-side", "256", "-o", str(d / "skia.png"), "--strokes",
                 str(d / "strokes.json")]) == 0
    return d


@needs_mypaint
def test_a_replay_is_deterministic_and_resembles_the_skia_painting(painted):
    for name in ("a.png", "b.png"):
        assert main(["render", str(painted / "strokes.json"), "--engine", "mypaint", "-o", str(painted / name)]) == 0
    a, b = ((painted / n).read_bytes() for n in ("a.png", "b.png"))
    assert a == b
    mine = Image.open(painted / "a.png").convert("RGB")
    skia = Image.open(painted / "skia.png").convert("RGB")
    assert mine.size == skia.size

    def small(im):
        return np.asarray(im.resize((32, 32), Image.BOX), np.float64)

    assert np.abs(small(mine) - small(skia)).mean() < 12      # the same painting at low resolution
    assert np.abs(np.asarray(mine, float) - np.asarray(skia, float)).mean() > 2   # but other marks


@needs_mypaint
def test_an_edited_preset_table_is_used_and_a_broken_one_refused(painted, tmp_path, capsys):
    import json

    from kbpaint.renderer.mypaint import PRESETS_FILE

    table = json.loads(PRESETS_FILE.read_text())
    for spec in table["brushes"].values():
        spec["preset"] = "classic/knife"
    edited = tmp_path / "knife.json"
    edited.write_text(json.dumps(table))
    assert main(["render", str(painted / "strokes.json"), "--engine", "mypaint", "--presets", str(edited),
                 "-o", str(tmp_path / "knife.png")]) == 0
    assert main(["render", str(painted / "strokes.json"), "--engine", "mypaint", "-o", str(tmp_path / "oil.png")]) == 0
    assert (tmp_path / "knife.png").read_bytes() != (tmp_path / "oil.png").read_bytes()
    table["brushes"]["round"] = {"preset": "no/such-preset"}
    edited.write_text(json.dumps(table))
    assert main(["render", str(painted / "strokes.json"), "--engine", "mypaint", "--presets", str(edited),
                 "-o", str(tmp_path / "x.png")]) == 2
    assert "preset 'no/such-preset' not found" in capsys.readouterr().err
    assert not (tmp_path / "x.png").exists()


def test_without_the_library_a_clear_error_names_the_packages(painted, tmp_path):
    env = {**os.environ, "KBPAINT_LIBMYPAINT": str(tmp_path / "no-libmypaint.so")}
    r = subprocess.run([sys.executable, "-m", "kbpaint.cli", "render", str(painted / "strokes.json"), "--engine",
                        "mypaint", "-o", str(tmp_path / "x.png")], capture_output=True, text=True, env=env)
    assert r.returncode == 2 and "libmypaint-1.5-1 mypaint-brushes" in r.stderr and "Traceback" not in r.stderr
    assert not (tmp_path / "x.png").exists()
