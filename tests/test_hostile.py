"""Hostile inputs: every bad file, option or stroke list is exit 2 with a short message naming
it, never a traceback, a hang, a read outside the knowledge or a half-written set of outputs.
The inputs are made here (no large fixtures); docs/limits.md lists the limits."""
from __future__ import annotations

import json
import os
import signal
import zipfile
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kbpaint.cli.main import main
from kbpaint.engine.errors import KbpaintError
from kbpaint.engine.fuzzy.expressions import ExpressionError, parse_expression
from kbpaint.engine.fuzzy.rule_text import RuleSyntaxError, parse_rule
from kbpaint.renderer.model import StrokeList


def _png(path: Path, h: int, w: int) -> Path:
    cv2.imwrite(str(path), np.full((h, w, 3), 128, np.uint8))
    return path


def _strokes(**change) -> str:
    one = {"id": 0, "layer": 0, "order": 0, "brush": "flat", "nodes": [[0.1, 0.1], [0.2, 0.2]],
           "widths": [0.05, 0.05], "pressure": [0.5, 0.5], "colour": [0.5, 0.4, 0.3], "palette_index": -1,
           "opacity": 0.9, "softness": 0.0, "dryness": 0.0, "texture": 1.0, "pickup": 0.5, "rules": []}
    doc = {"format": "kbpaint-strokes", "version": 5, "canvas": {"width": 100, "height": 100, "ground": [1, 1, 1]},
           "paint": {"bristles": 4, "bristle_spread": 0.38, "bristle_shade": 0.08, "bristle_opacity": 0.35,
                     "bristle_width": 0.12, "dry_from": 0.4, "impasto": 0.5, "light_angle": 135, "canvas": 0.3,
                     "weave": 0.004, "bristle_thinnest": 0.4, "ridge": 0.12, "relief_gain": 25, "weave_depth": 0.3,
                     "relief_light": 0.35, "relief_shadow": 0.45, "ridge_round": 1, "flat_end": 0.7,
                     "filbert_end": 0.7, "body": 0.55, "streaks_from": 3, "pickup_length": 1.5}, "meta": {}, "strokes": [one]}
    for key, value in change.items():
        if key in one:
            one[key] = value
        else:
            doc[key] = value
    return json.dumps(doc)


@pytest.fixture
def box(tmp_path):
    """A folder of hostile things, and an empty folder for outputs."""
    d = tmp_path / "in"
    d.mkdir()
    os.mkfifo(d / "fifo")
    (d / "folder").mkdir()
    (d / "empty.jpg").write_bytes(b"")
    (d / "garbage.jpg").write_bytes(os.urandom(2000))
    good = _png(d / "good.png", 96, 96)
    (d / "truncated.png").write_bytes(good.read_bytes()[:200])
    _png(d / "one.png", 1, 1)
    _png(d / "row.png", 1, 5000)
    _png(d / "column.png", 5000, 1)
    with open(d / "huge.jpg", "wb") as f:
        f.truncate(300 * 2**20)  # sparse: a photo over the size limit, never read
    with open(d / "huge.yaml", "wb") as f:
        f.truncate(9 * 2**20)
    (d / "latin1.yaml").write_bytes("parameters: {caf\xe9: {default: 1}}\n".encode("latin-1"))
    (d / "deep.yaml").write_text("x: " + "[" * 4000 + "]" * 4000 + "\n")
    (d / "digits.yaml").write_text("parameters:\n  a: {default: " + "9" * 5000 + "}\n")
    rule = "blocks:\n  - name: b\n    rules:\n      - {{id: r, rule: \"if {} then detail is fine\"}}\n"
    (d / "parens.yaml").write_text(rule.format("(" * 5000 + "value is dark" + ")" * 5000))
    (d / "nots.yaml").write_text(rule.format("not " * 5000 + "value is dark"))
    (d / "expr.yaml").write_text("variables:\n  v: {kind: input, range: [0, 1], terms: {t: {trimf: [0, \""
                                 + "(" * 3000 + "0.5" + ")" * 3000 + "\", 1]}}}\n")
    (d / "inc-fifo.yaml").write_text("include: [fifo]\n")
    (d / "inc-abs.yaml").write_text("include: [/etc/passwd]\n")
    (d / "inc-up.yaml").write_text("include: ['../../../../etc/hostname']\n")
    (d / "link.yaml").symlink_to("/etc/hostname")
    (d / "inc-link.yaml").write_text("include: [link.yaml]\n")
    (d / "tag.yaml").write_text("parameters: !!python/object/apply:os.system ['true']\n")
    for name, text in {"plan-list.yaml": "value_plan: [1, 2]\n", "plan-palette.yaml": "palette: 5\n",
                       "plan-hex.yaml": "palette: {overall: [{srgb: 'zz'}]}\n", "plan-colour.yaml": "colour: warm\n",
                       "plan-thresholds.yaml": "value_plan: {thresholds: [0.7, 0.2]}\n"}.items():
        (d / name).write_text(text)
    (d / "plan-latin1.yaml").write_bytes("colour: {light_temperature: ch\xe4ud}\n".encode("latin-1"))
    for name, text in {
        "s-json.json": "{not json", "s-deep.json": "[" * 100000 + "]" * 100000,
        "s-colour2.json": _strokes(colour=[0.5, 0.5]), "s-colour5.json": _strokes(colour=[5, 0, 0]),
        "s-colour-neg.json": _strokes(colour=[-3, 0, 0]), "s-nonodes.json": _strokes(nodes=[]),
        "s-width.json": _strokes(widths=[-0.1, 0.05]), "s-widths-short.json": _strokes(widths=[0.05]),
        "s-nan.json": _strokes().replace("[0.1, 0.1]", "[NaN, 0.1]"),
        "s-inf.json": _strokes().replace("[0.1, 0.1]", "[Infinity, 0.1]"),
        "s-opacity.json": _strokes().replace('"opacity": 0.9', '"opacity": NaN'),
        "s-brush.json": _strokes(brush="airbrush"), "s-version.json": _strokes(version=1),
        "s-canvas.json": _strokes(canvas={"width": 0, "height": 100, "ground": [1, 1, 1]}),
        "s-many-nodes.json": _strokes(nodes=[[0.1, 0.1]] * 20000, widths=[0.1] * 20000, pressure=[0.5] * 20000),
    }.items():
        (d / name).write_text(text)
    (d / "s-latin1.json").write_bytes(_strokes().replace('"rules": []', '"rules": ["caf\xe9"]').encode("latin-1"))
    with zipfile.ZipFile(d / "bomb.npz", "w") as z:  # a header claiming 20000 x 20000 floats
        header = {"descr": "<f4", "fortran_order": False, "shape": (20000, 20000)}
        buf = __import__("io").BytesIO()
        np.lib.format.write_array_header_1_0(buf, header)
        z.writestr("value.npy", buf.getvalue() + b"\0" * 64)
    out = tmp_path / "out"
    out.mkdir()
    (out / "a-file").write_text("x")
    (out / "folder.svg").mkdir()
    return d, out


CASES = [
    # knowledge files
    (["rules", "check", "{in}/fifo"], "named pipe"),
    (["rules", "check", "/dev/zero"], "character device"),
    (["rules", "check", "{in}/huge.yaml"], "more than the 8 MiB"),
    (["rules", "check", "{in}/latin1.yaml"], "not UTF-8"),
    (["rules", "check", "--extend", "{in}/deep.yaml"], "nested more deeply"),
    (["rules", "check", "--extend", "{in}/digits.yaml"], "not a usable number"),
    (["rules", "check", "--extend", "{in}/parens.yaml"], "nested too deeply"),
    (["rules", "check", "--extend", "{in}/nots.yaml"], "nested too deeply"),
    (["rules", "check", "--extend", "{in}/expr.yaml"], "nested too deeply"),
    (["rules", "check", "--extend", "{in}/inc-fifo.yaml"], "named pipe"),
    (["rules", "check", "--extend", "{in}/inc-abs.yaml"], "leaves the knowledge folder"),
    (["rules", "check", "--extend", "{in}/inc-up.yaml"], "leaves the knowledge folder"),
    (["rules", "check", "--extend", "{in}/inc-link.yaml"], "leaves the knowledge folder"),
    (["rules", "check", "--extend", "{in}/tag.yaml"], "is not allowed"),
    (["paint", "--demo", "-o", "{out}/p.png", "--style", "{in}/fifo"], "unknown style"),
    # photos
    (["paint", "{in}/fifo", "-o", "{out}/p.png"], "named pipe"),
    (["paint", "{in}/folder", "-o", "{out}/p.png"], "a folder, not a photo"),
    (["paint", "/dev/zero", "-o", "{out}/p.png"], "character device"),
    (["paint", "{in}/nothing.jpg", "-o", "{out}/p.png"], "no such photo"),
    (["paint", "{in}/empty.jpg", "-o", "{out}/p.png"], "empty"),
    (["paint", "{in}/garbage.jpg", "-o", "{out}/p.png"], "not a readable image"),
    (["paint", "{in}/truncated.png", "-o", "{out}/p.png"], "truncated"),
    (["paint", "{in}/huge.jpg", "-o", "{out}/p.png"], "more than the 256 MiB"),
    (["paint", "{in}/one.png", "-o", "{out}/p.png"], "too small"),
    (["paint", "{in}/row.png", "-o", "{out}/p.png"], "too small"),
    (["paint", "{in}/column.png", "-o", "{out}/p.png"], "too small"),
    (["paint", "{in}/good.png", "-o", "{out}/p.png", "--objects", "{in}/fifo"], "named pipe"),
    (["paint", "{in}/good.png", "-o", "{out}/p.png", "--coi", "{in}/fifo.png"], "no such map"),
    (["paint", "{in}/good.png", "-o", "{out}/p.png", "--objects", "{in}/one.png"], "object map is 1x1"),
    # plans
    (["paint", "{in}/good.png", "-o", "{out}/p.png", "--plan", "{in}/plan-list.yaml"], "value_plan must be a mapping"),
    (["paint", "{in}/good.png", "-o", "{out}/p.png", "--plan", "{in}/plan-palette.yaml"], "palette must be a mapping"),
    (["paint", "{in}/good.png", "-o", "{out}/p.png", "--plan", "{in}/plan-hex.yaml"], "#rrggbb"),
    (["paint", "{in}/good.png", "-o", "{out}/p.png", "--plan", "{in}/plan-colour.yaml"], "colour must be a mapping"),
    (["paint", "{in}/good.png", "-o", "{out}/p.png", "--plan", "{in}/plan-thresholds.yaml"], "two increasing"),
    (["paint", "{in}/good.png", "-o", "{out}/p.png", "--plan", "{in}/plan-latin1.yaml"], "not UTF-8"),
    (["paint", "{in}/good.png", "-o", "{out}/p.png", "--plan", "/dev/zero"], "character device"),
    # stroke lists
    (["render", "{in}/s-json.json", "-o", "{out}/r.png"], "not valid JSON"),
    (["render", "{in}/s-deep.json", "-o", "{out}/r.png"], "not a usable JSON document"),
    (["render", "{in}/s-latin1.json", "-o", "{out}/r.png"], "not UTF-8"),
    (["render", "{in}/s-colour2.json", "-o", "{out}/r.png"], "strokes[0].colour"),
    (["render", "{in}/s-colour5.json", "-o", "{out}/r.png"], "strokes[0].colour: 5 lies outside"),
    (["render", "{in}/s-colour-neg.json", "-o", "{out}/r.png"], "strokes[0].colour: -3 lies outside"),
    (["render", "{in}/s-nonodes.json", "-o", "{out}/r.png"], "strokes[0].nodes"),
    (["render", "{in}/s-width.json", "-o", "{out}/r.png"], "strokes[0].widths"),
    (["render", "{in}/s-widths-short.json", "-o", "{out}/r.png"], "strokes[0].widths"),
    (["render", "{in}/s-nan.json", "-o", "{out}/r.png"], "NaN is not a number"),
    (["render", "{in}/s-inf.json", "-o", "{out}/r.png"], "Infinity is not a number"),
    (["render", "{in}/s-opacity.json", "-o", "{out}/r.png"], "NaN is not a number"),
    (["render", "{in}/s-brush.json", "-o", "{out}/r.png"], "'airbrush' is not one of"),
    (["render", "{in}/s-version.json", "-o", "{out}/r.png"], "version 1 is not supported"),
    (["render", "{in}/s-canvas.json", "-o", "{out}/r.png"], "canvas.width"),
    (["render", "{in}/s-many-nodes.json", "-o", "{out}/r.png"], "2 to 10,000 nodes"),
    (["render", "{in}/fifo", "-o", "{out}/r.png"], "named pipe"),
    # bundles
    (["infer", "--percepts", "{in}/bomb.npz", "--explain"], "larger than the"),
    (["infer", "--percepts", "{in}/fifo", "--explain"], "named pipe"),
    (["paint", "--annotations", "{in}/garbage.jpg", "-o", "{out}/p.png"], "not a readable .npz"),
    # outputs
    (["paint", "{in}/good.png", "-o", "{out}"], "expected a .png file"),
    (["paint", "{in}/good.png", "-o", "{out}/missing/p.png"], "does not exist"),
    (["paint", "{in}/good.png", "-o", "{in}/good.png"], "is the input"),
    (["paint", "{in}/good.png", "-o", "{out}/p.png", "--svg", "{out}/folder.svg"], "is a folder"),
    (["paint", "{in}/good.png", "-o", "{out}/p.png", "--timelapse", "{out}/a-file"], "exists and is not a folder"),
    (["analyze", "{in}/good.png", "-o", "{out}/a-file"], "exists and is not a folder"),
    (["infer", "{in}/good.png", "--maps", "{out}/a-file"], "exists and is not a folder"),
    (["knowledge", "export", "{out}/a-file"], "exists and is not a folder"),
]

OPTION_CASES = [
    ["paint", "--demo", "-o", "{out}/p.png", "--size", "0"],
    ["paint", "--demo", "-o", "{out}/p.png", "--size", "-1"],
    ["paint", "--demo", "-o", "{out}/p.png", "--size", "20000"],
    ["paint", "--demo", "-o", "{out}/p.png", "--seed", "-1"],
    ["paint", "--demo", "-o", "{out}/p.png", "--seed", "x"],
    ["paint", "--demo", "-o", "{out}/p.png", "--long-side", "50"],
    ["paint", "--demo", "-o", "{out}/p.png", "--face", "-1"],
    ["paint", "--demo", "-o", "{out}/p.png", "--ground", "zz"],
    ["paint", "--demo", "-o", "{out}/p.png", "--ground", "#12345"],
    ["paint", "--demo", "-o", "{out}/p.png", "--workers", "0"],
    ["paint", "--demo", "-o", "{out}/p.png", "--set", "drama=nan"],
    ["paint", "--demo", "-o", "{out}/p.png", "--set", "drama=inf"],
    ["paint", "--demo", "-o", "{out}/p.png", "--clumping", "2"],
    ["paint", "--demo", "-o", "{out}/p.png", "--crop", "1,2"],
    ["render", "{in}/s-json.json", "-o", "{out}/r.png", "--size", "0"],
    ["infer", "--demo", "--explain", "--threshold", "nan"],
    ["infer", "--demo", "--explain", "--threshold", "2"],
    ["infer", "--demo", "--at", "1,x"],
]


@pytest.fixture(autouse=True)
def no_hang():
    """A hostile input must never hang: fail the test after 60 s."""
    def expire(signum, frame):
        raise TimeoutError("hung on a hostile input")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.alarm(60)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, previous)


def _run(argv, box, capsys):
    d, out = box
    before = sorted(p.name for p in out.iterdir())
    code = main([a.format(**{"in": d, "out": out}) for a in argv])
    captured = capsys.readouterr()
    err = captured.err + captured.out  # 'rules check' reports on stdout
    assert sorted(p.name for p in out.iterdir()) == before, "outputs left behind"
    return code, err


@pytest.mark.parametrize("argv, says", CASES, ids=[" ".join(a[:2] + a[-2:]) for a, _ in CASES])
def test_a_hostile_input_is_a_short_clear_error(argv, says, box, capsys):
    code, err = _run(argv, box, capsys)
    assert code == 2, err
    assert "Traceback" not in err and says in err, err
    lines = [line for line in err.splitlines() if not line.startswith("  layer") and "error(s)" not in line]
    first = [line for line in lines if "error" in line][0]
    assert len(lines) <= 6 and len(first) < 400, err


@pytest.mark.parametrize("argv", OPTION_CASES, ids=[" ".join(a[-2:]) for a in OPTION_CASES])
def test_a_bad_option_is_refused_before_any_work(argv, box, capsys):
    with pytest.raises(SystemExit) as exc:
        _run(argv, box, capsys)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and len(err.splitlines()) <= 3


def test_a_failing_last_output_leaves_no_output_at_all(box, capsys, monkeypatch):
    """An error while the SVG is made: neither the PNG nor the JSON appears."""
    import kbpaint.renderer.svg as svg

    d, out = box

    def broken(*a, **k):
        raise KbpaintError("the SVG could not be made")

    monkeypatch.setattr(svg, "to_svg", broken)
    code, err = _run(["paint", "--demo", "-o", "{out}/p.png", "--strokes", "{out}/p.json", "--svg", "{out}/p.svg"],
                     box, capsys)
    assert code == 2 and not list(out.glob("p.*")) and not list(out.glob(".p.*"))


def test_an_interrupt_during_the_writes_keeps_the_old_files(box, capsys, monkeypatch):
    """SIGTERM while the outputs are written: the previous run's files stay, no temporary file remains."""
    from kbpaint.engine import files

    d, out = box
    assert main(["paint", "--demo", "-o", str(out / "p.png"), "--strokes", str(out / "p.json")]) == 0
    old = (out / "p.png").read_bytes(), (out / "p.json").read_bytes()
    calls = []
    real = files.Outputs.add

    def add_then_signal(self, path, data):
        real(self, path, data)
        calls.append(path)
        if len(calls) == 2:
            os.kill(os.getpid(), signal.SIGTERM)

    monkeypatch.setattr(files.Outputs, "add", add_then_signal)
    assert main(["paint", "--demo", "-o", str(out / "p.png"), "--strokes", str(out / "p.json"), "--seed", "9"]) == 130
    assert ((out / "p.png").read_bytes(), (out / "p.json").read_bytes()) == old
    assert sorted(p.name for p in out.iterdir()) == sorted(["a-file", "folder.svg", "p.png", "p.json"])


# -- property-based: the parsers' only outcomes are a result or a located KbpaintError-like error --

WORDS = st.sampled_from(["if", "then", "and", "or", "not", "is", "very", "somewhat", "(", ")", "value", "dark",
                         "detail", "fine", "x", "1", "", " ", "is not", "((", "))"])


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(WORDS, max_size=30).map(" ".join) | st.text(max_size=80))
def test_rule_text_parses_or_says_where(text):
    try:
        parse_rule(text)
    except RuleSyntaxError as exc:
        assert 0 <= exc.offset <= len(text)


@settings(max_examples=150, deadline=None)
@given(st.text(alphabet="0123456789.+-*/() abcx_e", max_size=60))
def test_expressions_parse_or_say_where(text):
    try:
        parse_expression(text)
    except ExpressionError as exc:
        assert 0 <= exc.offset <= len(text)


@settings(max_examples=120, deadline=None)
@given(st.dictionaries(st.sampled_from(["colour", "nodes", "widths", "pressure", "opacity", "brush", "softness",
                                        "layer", "rules"]),
                       st.one_of(st.none(), st.booleans(), st.integers(-5, 5), st.floats(allow_nan=False),
                                 st.text(max_size=5), st.lists(st.floats(-2, 2), max_size=4),
                                 st.lists(st.lists(st.floats(-2, 2), max_size=3), max_size=3)), max_size=3))
def test_stroke_lists_load_or_fail_with_their_json_path(change):
    text = _strokes(**change)
    try:
        StrokeList.from_json(text, "s.json")
    except KbpaintError as exc:
        assert exc.problems[0].message.startswith("s.json: ")


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(st.recursive(st.one_of(st.none(), st.booleans(), st.integers(-10, 10), st.floats(allow_nan=False),
                              st.text(max_size=8)),
                    lambda inner: st.lists(inner, max_size=3) | st.dictionaries(
                        st.sampled_from(["value_plan", "thresholds", "palette", "overall", "srgb", "colour",
                                         "light_temperature", "edge_plan", "gain", "painted_range"]), inner, max_size=3),
                    max_leaves=12))
def test_plans_load_or_fail_clearly(tmp_path_factory, data):
    import yaml

    from kbpaint.engine.perception.plan import read_plan

    path = tmp_path_factory.mktemp("plan") / "plan.yaml"
    path.write_text(yaml.safe_dump(data))
    try:
        read_plan(path)
    except KbpaintError as exc:
        assert str(path) in exc.problems[0].message


def test_a_huge_photo_is_reduced_on_reading_and_says_so(tmp_path):
    """A small file of 80 megapixels: reduced before it becomes a float image (memory stays bounded)."""
    from kbpaint.engine.perception.photo import DECODE_BUDGET, file_size, read_photo

    big = np.zeros((8000, 10000, 3), np.uint8)
    big[::7] = 200
    cv2.imwrite(str(tmp_path / "big.png"), big)
    del big
    photo = read_photo(tmp_path / "big.png")
    h, w = photo.rgb.shape[:2]
    assert h * w <= DECODE_BUDGET and abs(w / h - 1.25) < 0.01
    assert "80 megapixels were reduced" in photo.notes[0]
    assert file_size(photo) == (8000, 10000)  # what an object map drawn on it must match


@pytest.mark.parametrize("missing,reader", [("value_plan.ground_dark_reach", "the value plan"),
                                            ("features.delta_e", "the drawing of the features"),
                                            ("brush.end_pressure", "the renderer")])
def test_a_knowledge_tree_without_a_parameter_the_code_reads_is_a_clear_error(tmp_path, capsys, missing, reader):
    """A knowledge tree of one's own (--knowledge), or one written before a parameter was
    added, that lacks a parameter the value plan or the renderer reads: exit 2 naming it,
    and no painting."""
    import shutil

    import yaml

    from kbpaint.engine.fuzzy.knowledge_base import shipped_knowledge

    tree = tmp_path / "knowledge"
    shutil.copytree(shipped_knowledge(), tree, ignore=shutil.ignore_patterns("__pycache__", "*.py"))
    for path in tree.glob("*.yaml"):
        doc = yaml.safe_load(path.read_text())
        if missing in (doc.get("parameters") or {}):
            del doc["parameters"][missing]
            path.write_text(yaml.safe_dump(doc, sort_keys=False))
    assert main(["paint", "--demo", "--long-side", "128", "--knowledge", str(tree), "-o", str(tmp_path / "p.png")]) == 2
    err = capsys.readouterr().err
    assert f"the knowledge defines no parameter(s) {missing}" in err and reader in err, err
    assert not (tmp_path / "p.png").exists()


def test_the_value_plan_lists_every_parameter_it_reads():
    """engine/painted.py's PARAMETERS (checked before the value plan runs) names each
    value_plan.* parameter its code reads, and each is a shipped parameter."""
    import inspect
    import re

    from kbpaint.engine import painted
    from kbpaint.engine.fuzzy.knowledge_base import shipped_parameters

    read = set(re.findall(r'"(value_plan\.[a-z_]+)"', inspect.getsource(painted)))
    assert read and read <= set(painted.PARAMETERS) <= set(shipped_parameters())
