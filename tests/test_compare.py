"""``kbpaint compare``: two variants from one perception, as sheets, a summary and a report tab."""
from __future__ import annotations

import json
import re

import numpy as np
import pytest
from PIL import Image

from kbpaint.cli.main import main


@pytest.fixture(scope="module")
def percepts(tmp_path_factory):
    d = tmp_path_factory.mktemp("compare") / "an"
    assert main(["analyze", "--demo", "--long-side", "192", "-o", str(d)]) == 0
    return d


def test_two_styles_side_by_side(percepts, tmp_path, capsys):
    out = tmp_path / "cmp"
    assert main(["compare", "--percepts", str(percepts), "-o", str(out), "--a-style", "realist",
                 "--b-style", "impressionistic", "--b-set", "drama=1", "--report"]) == 0
    text = capsys.readouterr().out
    assert text.startswith("a: realist   b: impressionistic drama=1")
    listed = re.findall(r"^  (\S+)\s+(\d\.\d{3})  ", text, re.M)
    assert listed and [float(v) for _, v in listed] == sorted((float(v) for _, v in listed), reverse=True)
    assert "critique checks met:" in text and (out / "summary.txt").read_text().strip() == text.strip()
    sheet = np.asarray(Image.open(out / "paintings.png"))
    assert sheet.shape[1] > 3 * sheet.shape[0]      # photo, a, b and their difference in a row
    # the two paintings differ where the variants differ: not a white difference tile
    assert np.asarray(Image.open(out / "differences.png")).std() > 10
    page = (out / "report.html").read_text()
    data = json.loads(re.search(r'id="data">(.*?)</script>', page, re.S)[1].replace("<\\/", "</"))
    assert data["compare"]["a"] == "realist" and len(data["compare"]["images"]) == 2


def test_the_same_variant_twice_is_refused(percepts, tmp_path, capsys):
    assert main(["compare", "--percepts", str(percepts), "-o", str(tmp_path / "x"), "--a-style", "realist",
                 "--b-style", "realist"]) == 2
    assert "the two variants are the same" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


def test_variants_that_perceive_differently_are_refused(percepts, tmp_path, capsys):
    assert main(["compare", "--percepts", str(percepts), "-o", str(tmp_path / "x"),
                 "--b-set", "perception.clumping=0.1"]) == 2
    err = capsys.readouterr().err
    assert "perceive differently (perception.clumping)" in err and not (tmp_path / "x").exists()
