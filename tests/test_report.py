"""``kbpaint report``: one self-contained page; in a real browser (Debian's Chromium driven by
Playwright), a click shows the same trace as ``kbpaint infer --at``, layers toggle, strokes
answer a hover, and nothing is logged as an error."""
from __future__ import annotations

import importlib.util
import json
import os
import re
import shutil
from pathlib import Path

import pytest

from kbpaint.cli.main import main

from conftest import SHARED_PHOTOS

CHROMIUM = os.environ.get("KBPAINT_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
HAS_PLAYWRIGHT = importlib.util.find_spec("playwright") is not None
browser = pytest.mark.skipif(not (CHROMIUM and HAS_PLAYWRIGHT),
                             reason="needs Playwright for Python and a Chromium (pip install 'kbpaint[browser]'; "
                                    "apt-get install chromium); .ci/run installs both")
#: Chromium's flags on a machine with no network and no screen.
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]
POINTS = [(230, 103), (100, 400), (400, 50)]   # on the astronaut: lit skin by the eye, the suit, the background
SIDE_LIT = SHARED_PHOTOS / "side-lit-shadowed-cheek.jpg"


def _made(d: Path, photo: list[str]) -> Path:
    assert main(["analyze", *photo, "--long-side", "512", "-o", str(d / "an")]) == 0
    assert main(["report", "--percepts", str(d / "an"), "-o", str(d / "report.html")]) == 0
    return d


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    return _made(tmp_path_factory.mktemp("report"), ["--demo"])


@pytest.fixture(scope="module")
def made_shared(tmp_path_factory):
    if not SIDE_LIT.is_file():
        pytest.skip(f"{SIDE_LIT} is not here (the shared photos sit beside the repository)")
    return _made(tmp_path_factory.mktemp("report-shared"), [str(SIDE_LIT)])


def test_the_report_is_one_file_that_needs_no_network(made):
    page = (made / "report.html").read_text()
    assert len(page.encode()) < 25 * 2**20
    # nothing fetched: no src or href pointing anywhere but into the page itself
    markup = re.sub(r"<script\b[^>]*>.*?</script>", "", page, flags=re.S)
    assert not re.search(r"""(src|href)\s*=\s*["'](?!data:|#)""", markup)
    assert "<script src" not in page and "@import" not in page and "url(http" not in page
    assert not re.search(r"fetch\(|XMLHttpRequest|import\(", page)   # the script loads nothing either
    data = json.loads(re.search(r'<script type="application/json" id="data">(.*?)</script>', page, re.S)[1]
                      .replace("<\\/", "</"))
    assert (data["width"], data["height"]) == (512, 512)
    groups = {m["group"] for m in data["maps"]}
    assert groups == {"percepts", "annotations", "rules"}
    rules = [m for m in data["maps"] if m["group"] == "rules"]
    assert len(rules) == len(data["engine"]["rules"]) and all(m["source"] for m in rules)
    temperature = next(m for m in data["maps"] if m["group"] == "annotations" and m["name"] == "temperature")
    assert (temperature["lo"], temperature["hi"]) == (-1, 1)
    at = dict(temperature["terms"])           # the legend names its terms where they peak
    assert at["cool"] < at["neutral"] < at["warm"] and at["cool"] < -0.5 and at["warm"] > 0.5
    assert len(data["layers"]) >= 3 and data["critique"] and data["value_plan"]


def test_a_report_of_a_photo_perceives_at_its_own_working_size(tmp_path, capsys):
    assert main(["report", "--demo", "--long-side", "256", "-o", str(tmp_path / "r.html")]) == 0
    assert "256x256" in capsys.readouterr().out
    assert main(["report", "--demo", "-o", str(tmp_path / "r.txt")]) == 2


def _open(made, playwright):
    chromium = playwright.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
    page = chromium.new_page(viewport={"width": 1700, "height": 1300})
    errors: list[str] = []
    page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto((made / "report.html").as_uri())
    page.wait_for_function("window.kbpaint && window.kbpaint.ready", timeout=120_000)
    return chromium, page, errors


def _same(a, b, path="trace"):
    """The same trace: equal keys, names and rule ids; numbers within float32 rounding."""
    if isinstance(a, dict):
        assert a.keys() == b.keys(), (path, set(a) ^ set(b))
        for k in a:
            _same(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), (path, len(a), len(b))
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{path}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= 1e-5, (path, a, b)
    else:
        assert a == b, (path, a, b)


def _clicks_match_infer_at(made, points, capsys):
    from playwright.sync_api import sync_playwright

    expected = {}
    for x, y in points:
        assert main(["infer", "--percepts", str(made / "an"), "--at", f"{x},{y}", "--all", "--format", "json"]) == 0
        expected[(x, y)] = json.loads(capsys.readouterr().out)["trace"]
    with sync_playwright() as p:
        chromium, page, errors = _open(made, p)
        box = page.locator("#mark-canvas").bounding_box()
        zoom = box["width"] / page.evaluate("JSON.parse(document.getElementById('data').textContent).width")
        for x, y in points:
            page.mouse.click(box["x"] + (x + 0.5) * zoom, box["y"] + (y + 0.5) * zoom)
            shown = json.loads(page.locator("#trace-json").text_content())
            _same(expected[(x, y)], shown)
            text = page.locator("#trace").inner_text()
            assert f"at x={x}, y={y}" in text
            top = max(expected[(x, y)]["rules"], key=lambda r: r["activation"])
            assert top["id"] in text
        chromium.close()
    assert not errors, errors


@browser
def test_a_click_shows_the_trace_infer_at_prints(made, capsys):
    _clicks_match_infer_at(made, POINTS, capsys)


@browser
def test_a_click_on_a_shared_photo_shows_the_trace_infer_at_prints(made_shared, capsys):
    import numpy as np

    from kbpaint.engine.perception.analysis import Analysis

    a = Analysis.load(made_shared / "an" / "percepts.npz")
    h, w = a.rgb.shape[:2]
    skin = np.argwhere(np.round(a.percepts["object"]) == 1)       # a pixel on the face, one anywhere else
    y, x = skin[len(skin) // 2]
    _clicks_match_infer_at(made_shared, [(int(x), int(y)), (w // 8, h // 8), (w - 3, h - 3)], capsys)


@browser
def test_layers_toggle_and_a_stroke_answers_a_hover(made):
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        chromium, page, errors = _open(made, p)
        def pixels():
            return page.evaluate("""() => { const d = document.getElementById('base-canvas').getContext('2d')
                .getImageData(0, 0, 512, 512).data; let s = 0; for (let i = 0; i < d.length; i += 4) s += d[i];
                return s; }""")
        page.select_option("#base", "layers")
        every = pixels()
        page.locator("#layer-0").uncheck()
        assert pixels() != every          # the first layer's masses are gone
        page.locator("#layer-0").check()
        assert pixels() == every
        # a stroke of the last layer, hovered where it is drawn
        stroke = page.evaluate("""(() => { const s = JSON.parse(document.getElementById('data').textContent)
            .strokes.filter((s) => s.rules.length); return s[s.length - 1]; })()""")
        x, y = stroke["nodes"][0], stroke["nodes"][1]
        box = page.locator("#mark-canvas").bounding_box()
        zoom = box["width"] / 512
        page.mouse.move(box["x"] + x * zoom, box["y"] + y * zoom)
        info = page.locator("#stroke-info").inner_text()
        top = page.evaluate(f"window.kbpaint.strokeAt({int(x) + 0.5}, {int(y) + 0.5})")
        assert top is not None and f"stroke {top['id']}" in info and "driven by" in info
        rules = page.evaluate("JSON.parse(document.getElementById('data').textContent).engine.rules.map(r => r.id)")
        for r in top["rules"]:
            assert rules[r] in info
        # a rule's firing map from the rules tab, with its legend
        page.click("nav button[data-tab=rules]")
        page.click("#rules-table tbody tr >> nth=0")
        page.wait_for_selector("#legend .bar")
        first = page.locator("#rules-table tbody tr >> nth=0 >> td >> nth=0").inner_text()
        assert first in page.locator("#legend").inner_text() and "(rules)" in page.locator("#legend").inner_text()
        assert first in page.locator("#rule-detail").inner_text()
        chromium.close()
    assert not errors, errors
