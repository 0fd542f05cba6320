"""The three stages saved and replayed (percepts -> annotations -> strokes), the Python API,
the one-way imports, and the knowledge at hand."""
from __future__ import annotations

import multiprocessing as mp
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from skimage import data

import kbpaint
from kbpaint.cli.main import main
from kbpaint.engine import KbpaintError, load_knowledge, shipped_knowledge
from kbpaint.engine.annotations import Annotations
from kbpaint.engine.files import bundle_bytes
from kbpaint.engine.perception.analysis import Analysis

from conftest import shared_folder

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def staged():
    """The demo painted in one go, and through analyze -> infer -> paint --annotations (made
    once per run: the tests only read these files)."""
    def fill(d):
        out = lambda name: str(d / name)  # noqa: E731
        assert main(["paint", "--demo", "-o", out("once.png"), "--strokes", out("once.json"), "--svg", out("once.svg")]) == 0
        assert main(["analyze", "--demo", "-o", out("an")]) == 0
        assert main(["infer", "--percepts", out("an"), "-o", out("ann.npz")]) == 0
        assert main(["paint", "--annotations", out("ann.npz"), "-o", out("replay.png"), "--strokes", out("replay.json"),
                     "--svg", out("replay.svg")]) == 0
        assert main(["paint", "--percepts", out("an"), "-o", out("from-percepts.png")]) == 0

    return shared_folder("stages", fill)


def test_a_replayed_stage_gives_byte_identical_outputs(staged):
    for a, b in (("once.png", "replay.png"), ("once.json", "replay.json"), ("once.svg", "replay.svg"),
                 ("once.png", "from-percepts.png")):
        assert (staged / a).read_bytes() == (staged / b).read_bytes(), (a, b)


def test_bundles_hold_what_the_next_stage_needs(staged):
    a = Analysis.load(staged / "an" / "percepts.npz")
    assert a.rgb.shape == (512, 512, 3) and "value" in a.percepts and a.plan["value_plan"]["thresholds"]
    assert a.faces and a.faces[0]["box"] and a.parameters["perception.mass_size"] == pytest.approx(0.03)
    with np.load(staged / "an" / "percepts.npz") as npz:  # the percepts stay readable by name
        assert npz["value"].shape == (512, 512)
    ann = Annotations.load(staged / "ann.npz")
    assert {"painted_value", "detail", "edge_hardness"} <= set(ann.values)
    assert ann.parameters["value_plan.dominance"] == pytest.approx(0.8)
    index, ids = ann.dominant["edge_hardness"]
    assert index.shape == (512, 512) and index.max() < len(ids) and "sharp-at-centre" in ids
    assert len(ann.palettes["overall"]) == 5 and ann.meta["value_plan"]["dominant"] in ("dark", "middle", "light")


@pytest.mark.parametrize("argv, says", [
    (["infer", "--percepts", "{an}", "--plan", "x.yaml", "--explain"], "--plan: perception already ran"),
    (["infer", "--percepts", "{an}", "--crop", "0,0,1,1", "--explain"], "--crop"),
    (["infer", "--percepts", "{an}", "--demo", "--explain"], "--demo"),
    (["infer", "--percepts", "{an}", "--set", "perception.mass_size=0.05", "--explain"], "--set perception.mass_size"),
    (["paint", "--percepts", "{an}", "--mass-size", "0.05", "-o", "{tmp}/x.png"], "--mass-size"),
    (["paint", "--annotations", "{ann}", "--style", "low-key", "-o", "{tmp}/x.png"], "--style: the annotations"),
    (["paint", "--annotations", "{ann}", "--set", "drama=1", "-o", "{tmp}/x.png"], "--set"),
    (["paint", "--annotations", "{ann}", "--face", "0", "-o", "{tmp}/x.png"], "--face"),
    (["paint", "--annotations", "{an}/percepts.npz", "-o", "{tmp}/x.png"], "kbpaint-percepts file, not an annotations"),
    (["paint", "--percepts", "{ann}", "-o", "{tmp}/x.png"], "kbpaint-annotations file, not a percepts bundle"),
])
def test_options_that_cannot_apply_to_a_saved_stage_are_refused(staged, tmp_path, capsys, argv, says):
    argv = [a.format(an=staged / "an", ann=staged / "ann.npz", tmp=tmp_path) for a in argv]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert says in err and "Traceback" not in err
    assert not (tmp_path / "x.png").exists()


def test_a_bundle_of_another_version_or_bare_arrays_is_a_clear_error(tmp_path):
    (tmp_path / "old.npz").write_bytes(bundle_bytes("kbpaint-annotations", 99, {"photo": np.zeros((4, 4, 3), np.float32)}, {}))
    with pytest.raises(KbpaintError, match="format version 99 of an annotations bundle; this kbpaint reads version 1"):
        Annotations.load(tmp_path / "old.npz")
    np.savez(tmp_path / "bare.npz", value=np.zeros((4, 4)))
    with pytest.raises(KbpaintError, match="bare arrays, not a percepts bundle"):
        Analysis.load(tmp_path / "bare.npz")


def test_infer_still_reads_bare_percept_arrays_and_says_what_it_cannot_do(staged, tmp_path, capsys):
    a = Analysis.load(staged / "an" / "percepts.npz")
    np.savez(tmp_path / "bare.npz", **a.percepts)
    assert main(["infer", "--percepts", str(tmp_path / "bare.npz"), "-o", str(tmp_path / "out.npz")]) == 0
    assert "no plan, so no painted_value" in capsys.readouterr().err
    with np.load(tmp_path / "out.npz") as out:
        assert "edge_hardness" in out.files and "painted_value" not in out.files


def test_python_api_paints_what_the_command_paints(staged):
    painting = kbpaint.paint(data.astronaut())
    from kbpaint.renderer.raster import encode_png

    assert encode_png(painting.image) == (staged / "once.png").read_bytes()
    assert painting._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"
    for obj in (painting, painting.analysis, painting.annotations, painting.inference, painting.inference.knowledge_base,
                painting.inference.knowledge_base.knowledge):
        assert len(repr(obj)) < 400, type(obj)
    assert len(repr(painting.inference.knowledge_base.knowledge.variables["value"])) < 2000
    assert painting.annotations.map("edge_hardness")._repr_png_()[:4] == b"\x89PNG"
    assert painting.analysis.map("gross_tone").array.shape == (512, 512, 3)
    with pytest.raises(KbpaintError, match="no annotation 'edgy'"):
        painting.annotations.map("edgy")


def test_python_api_takes_parameters_styles_and_arrays_of_every_kind():
    rgb = data.astronaut()[::2, ::2]
    a = kbpaint.analyze(rgb, set={"perception.mass_size": 0.08})
    b = kbpaint.analyze(rgb.astype(np.float32) / 255)
    assert a.parameters["perception.mass_size"] == 0.08 and b.parameters["perception.mass_size"] == pytest.approx(0.03)
    assert (a.percepts["gross_tone"] != b.percepts["gross_tone"]).mean() > 0.05  # larger masses
    low = kbpaint.annotate(b, style="low-key")
    assert low.meta["value_plan"]["dominant"] == "dark" and low.meta["style"] == "low-key"
    for bad, says in ((np.zeros((8, 8, 2), np.uint8), "no photo"), (np.full((8, 8), 2.0), "lie in \\[0, 1\\]"),
                      (np.zeros((8, 8), np.int64), "pixel type int64")):
        with pytest.raises(KbpaintError, match=says):
            kbpaint.analyze(bad)


def _infer_in_worker(n):
    kb = load_knowledge([shipped_knowledge()])
    rng = np.random.default_rng(0)
    percepts = {v.name: rng.uniform(*v.range, n) for v in kb.inputs}
    return kb.infer(percepts).outputs["edge_hardness"].sum()


def test_the_engine_works_inside_a_daemonic_pool_worker():
    n = 260_000  # above the size from which the engine forks
    with mp.get_context("fork").Pool(1) as pool:
        inside = pool.apply(_infer_in_worker, (n,))
    assert inside == pytest.approx(_infer_in_worker(n), rel=1e-12)


def _modules_after(code: str) -> set[str]:
    out = subprocess.run([sys.executable, "-c", f"{code}\nimport sys; print(' '.join(sys.modules))"],
                         capture_output=True, text=True, check=True).stdout
    return set(out.split())


def test_imports_keep_the_arrows_one_way_and_start_light():
    assert not {"numba", "kbpaint.engine.fuzzy"} & _modules_after("import kbpaint.renderer.model")
    assert not {"numba", "skia", "cv2", "kbpaint.engine.fuzzy"} & _modules_after(
        "from kbpaint.cli.main import parser; parser()")
    assert "kbpaint.engine.fuzzy" not in _modules_after("import kbpaint.engine.errors, kbpaint.engine.files")
    assert "kbpaint.engine.perception.objects" not in _modules_after("import kbpaint.engine.perception.face_mesh")
    assert not any(m.startswith("kbpaint.engine.perception") for m in _modules_after(
        "import kbpaint.renderer.planner, kbpaint.renderer.pipelined, kbpaint.renderer.raster"))
    for f in (ROOT / "engine" / "fuzzy").glob("*.py"):  # the fuzzy core knows nothing of photos or painting
        text = f.read_text()
        assert not re.search(r"perception|\bfaces?\b|\bplanes?\b|light_direction", text), f.name


def test_workers_do_not_change_the_annotations(tmp_path):
    assert main(["infer", "--demo", "--workers", "1", "-o", str(tmp_path / "one.npz")]) == 0
    assert main(["infer", "--demo", "--workers", "2", "-o", str(tmp_path / "two.npz")]) == 0
    one, two = Annotations.load(tmp_path / "one.npz"), Annotations.load(tmp_path / "two.npz")
    assert all(np.array_equal(one.values[k], two.values[k]) for k in one.values)
    with pytest.raises(SystemExit) as exc:
        main(["infer", "--demo", "--workers", "0", "--explain"])
    assert exc.value.code == 2


def test_parameter_shortcuts_are_the_parameters(tmp_path):
    assert main(["analyze", "--demo", "--mass-size", "0.06", "--detail-side", "lights", "-o", str(tmp_path / "a")]) == 0
    assert main(["analyze", "--demo", "--set", "perception.mass_size=0.06", "--set", "perception.detail_in_lights=1",
                 "-o", str(tmp_path / "b")]) == 0
    a, b = (Analysis.load(tmp_path / x / "percepts.npz") for x in "ab")
    assert all(np.array_equal(a.percepts[k], b.percepts[k]) for k in a.percepts)
    assert a.parameters["perception.mass_size"] == 0.06 and a.parameters["perception.detail_in_lights"] == 1


def test_an_overlay_is_checked_against_the_shipped_knowledge(write, capsys):
    overlay = write("mine.yaml", "blocks:\n  - name: mine\n    rules:\n"
                                 "      - {id: mine, rule: if value is dark then detail is coarse}\n")
    assert main(["rules", "check", "--extend", str(overlay)]) == 0
    kb = load_knowledge([shipped_knowledge()])
    assert f"{len(kb.rules) + 1} rules" in capsys.readouterr().out
    assert main(["rules", "check", str(overlay)]) == 2
    assert "unknown variable 'value'" in capsys.readouterr().out


def test_knowledge_export_copies_and_refuses_to_overwrite(tmp_path, capsys):
    assert main(["knowledge", "export", str(tmp_path / "kb")]) == 0
    names = sorted(p.name for p in (tmp_path / "kb").rglob("*.yaml"))
    assert "perception.yaml" in names and "low-key.yaml" in names
    assert main(["rules", "check", str(tmp_path / "kb")]) == 0
    (tmp_path / "kb" / "tone.yaml").write_text("# mine\n")
    assert main(["knowledge", "export", str(tmp_path / "kb")]) == 2
    assert "would overwrite" in capsys.readouterr().err
    assert (tmp_path / "kb" / "tone.yaml").read_text() == "# mine\n"


def _python_blocks(path: Path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", path.read_text(), re.S)


@pytest.mark.parametrize("doc", ["README.md", "docs/api.md"])
def test_the_documented_python_snippets_run_as_written(doc, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    blocks = _python_blocks(ROOT / doc)
    assert blocks, doc
    scope: dict = {}
    for block in blocks:
        exec(compile(block, doc, "exec"), scope)  # noqa: S102 - our own documentation


def test_parameters_doc_is_current(capsys):
    assert main(["rules", "show", "--parameters"]) == 0
    table = capsys.readouterr().out
    assert table in (ROOT / "docs" / "parameters.md").read_text()
    for name in ("perception.key_high", "perception.importance_falloff", "value_plan.skin_cost"):
        assert f"`{name}`" in table


def test_dominant_rules_found_in_the_chunks_are_those_of_every_rule_evaluated_again():
    """The inference keeps which rule dominated each output at each sample, found in its own
    chunks and forked workers; they are the rules a second evaluation of every rule finds."""
    from kbpaint.engine.fuzzy.knowledge_base import dominant_rules

    kb = load_knowledge([shipped_knowledge()])
    rng = np.random.default_rng(1)
    n = 270_000  # forked, in several chunks
    inf = kb.infer({v.name: rng.uniform(*v.range, n) for v in kb.inputs}, workers=2)
    comp = kb.compiled
    again = dominant_rules(comp, lambda r: comp.strength(r, inf.inputs))
    kept = inf.dominant_rules()
    assert set(kept) == set(again) and len(kept) > 10
    for name, d in again.items():
        assert kept[name].ids == d.ids and np.array_equal(kept[name].index, d.index), name


def test_the_compiled_defuzzifier_loads_only_when_needed():
    assert "numba" not in _modules_after("import kbpaint.engine.fuzzy.knowledge_base")
    assert "numba" in _modules_after("from kbpaint.engine.fuzzy.kernel import kernel; kernel()")
