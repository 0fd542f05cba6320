"""Standard fuzzy formats: the knowledge exported to fuzzylite's FLL and MATLAB's FIS, imported back, and the FLL evaluated by pyfuzzylite itself."""
from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import kbpaint
from kbpaint.cli.main import main
from kbpaint.engine.errors import KbpaintError
from kbpaint.engine.fuzzy.fll import from_fll, to_fll

FUZZYLITE = os.environ.get("KBPAINT_FUZZYLITE_PYTHON")
RUNNER = Path(__file__).with_name("fuzzylite_runner.py")


def _inputs(kb, n: int, seed: int = 0) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    x = {v.name: rng.uniform(*v.range, n) for v in kb.inputs}
    x["object"] = rng.integers(0, 6, n).astype(float)  # class codes are whole numbers
    return x


@pytest.fixture(scope="module")
def shipped():
    return kbpaint.knowledge_base()


@pytest.fixture(scope="module")
def exported(shipped, tmp_path_factory):
    path = tmp_path_factory.mktemp("fll") / "shipped.fll"
    assert main(["rules", "export", str(path)]) == 0
    return path


def test_import_of_the_export_is_the_same_knowledge(shipped, exported, tmp_path):
    back = tmp_path / "back.yaml"
    assert main(["rules", "import", str(exported), "-o", str(back)]) == 0
    kb = kbpaint.knowledge_base(back)
    assert [r.id for r in kb.rules] == [r.id for r in shipped.rules]
    assert [(r.source, r.why, r.weight) for r in kb.rules] == [(r.source, r.why, r.weight) for r in shipped.rules]
    x = _inputs(shipped, 20_000)
    ours, theirs = shipped.infer(x).outputs, kb.infer(x).outputs
    for name in ours:
        assert np.max(np.abs(ours[name] - theirs[name])) < 1e-9, name
    # and exported again, the same text
    assert to_fll(kb, "shipped")[0].split("\n")[2:] == exported.read_text().split("\n")[2:]


def test_not_over_a_condition_is_written_by_de_morgan(shipped, exported):
    text = exported.read_text()
    rule = next(r for r in shipped.rules if r.id == "no-detail-in-shadow")
    assert "not (" in rule.text
    line = text.split("# rule no-detail-in-shadow", 1)[1].split("rule: ", 1)[1].split("\n")[0]
    assert "(coi_distance is not near or edge_value_difference is not different)" in line


@pytest.mark.skipif(not FUZZYLITE, reason="set KBPAINT_FUZZYLITE_PYTHON to a Python with pyfuzzylite "
                                          "(it pins numpy < 2; .ci/run makes one)")
def test_pyfuzzylite_evaluates_the_export_like_kbpaint(shipped, exported, tmp_path):
    x = _inputs(shipped, 50_000, seed=1)
    np.savez(tmp_path / "in.npz", **x)
    r = subprocess.run([FUZZYLITE, str(RUNNER), str(exported), str(tmp_path / "in.npz"), str(tmp_path / "out.npz")],
                       capture_output=True, text=True, timeout=600)
    assert r.returncode == 0, r.stderr
    ours = shipped.infer(x).outputs
    with np.load(tmp_path / "out.npz") as theirs:
        assert sorted(theirs.files) == sorted(ours)
        for var in shipped.outputs:
            # fuzzylite's Centroid samples the midpoints of `resolution` intervals, kbpaint's
            # sampled_centroid `resolution` points from end to end: within 1.5 spacings, mostly far less
            spacing = (var.range[1] - var.range[0]) / ((var.resolution or 101) - 1)
            d = np.abs(theirs[var.name] - ours[var.name])
            assert not np.isnan(d).any(), var.name
            assert d.max() <= 1.5 * spacing and d.mean() <= 0.35 * spacing, (var.name, d.max(), d.mean(), spacing)


def test_fll_that_kbpaint_cannot_read_is_refused_at_its_line(tmp_path):
    fll = tmp_path / "sugeno.fll"
    fll.write_text("Engine: sugeno\nInputVariable: x\n  range: 0 1\n  term: low Triangle 0 0 1\n"
                   "OutputVariable: y\n  range: 0 1\n  defuzzifier: WeightedAverage TakagiSugeno\n"
                   "  term: a Linear 1 0\nRuleBlock: b\n  activation: Highest 2\n  rule: if x is low then y is a\n")
    with pytest.raises(KbpaintError) as e:
        from_fll(fll.read_text(), str(fll))
    where = [str(p.location) for p in e.value.problems]
    assert where == [f"{fll}:7:16", f"{fll}:8:11", f"{fll}:10:15"], where
    r = subprocess.run([sys.executable, "-m", "kbpaint.cli", "rules", "import", str(fll), "-o",
                        str(tmp_path / "out.yaml")], capture_output=True, text=True)
    assert r.returncode == 2 and "Traceback" not in r.stderr and "WeightedAverage" in r.stderr
    assert not (tmp_path / "out.yaml").exists()


def test_an_imported_rule_that_does_not_check_writes_nothing(tmp_path):
    fll = tmp_path / "bad.fll"
    fll.write_text("Engine: e\nInputVariable: x\n  range: 0 1\n  term: low Triangle 0 0 1\n"
                   "OutputVariable: y\n  range: 0 1\n  defuzzifier: Centroid 101\n  term: a Triangle 0 0.5 1\n"
                   "RuleBlock: b\n  rule: if x is lowish then y is a\n")
    r = subprocess.run([sys.executable, "-m", "kbpaint.cli", "rules", "import", str(fll), "-o",
                        str(tmp_path / "out.yaml")], capture_output=True, text=True)
    assert r.returncode == 2 and "lowish" in r.stderr, r.stderr
    assert list(tmp_path.iterdir()) == [fll]


def test_fis_export_and_import_give_the_same_knowledge(shipped, tmp_path):
    fis, back = tmp_path / "shipped.fis", tmp_path / "back.yaml"
    assert main(["rules", "export", str(fis)]) == 0
    text = fis.read_text()
    assert "Type='mamdani'" in text and f"NumInputs={len(shipped.inputs)}" in text
    # a rule with not (a and b) is written as two conjunctions, and joined back into one rule
    assert text.count("% rule no-detail-in-shadow\n") == 2
    assert main(["rules", "import", str(fis), "-o", str(back)]) == 0
    kb = kbpaint.knowledge_base(back)
    assert [r.id for r in kb.rules] == [r.id for r in shipped.rules]
    x = _inputs(shipped, 20_000, seed=2)
    ours, theirs = shipped.infer(x).outputs, kb.infer(x).outputs
    for name in ours:
        assert np.max(np.abs(ours[name] - theirs[name])) < 1e-9, name


def test_fis_in_matlab_parameter_order(tmp_path):
    from kbpaint.engine.fuzzy.fis import from_fis

    fis = tmp_path / "m.fis"
    fis.write_text("[System]\nName='m'\nType='mamdani'\nNumInputs=1\nNumOutputs=1\nNumRules=1\n"
                   "AndMethod='prod'\nOrMethod='probor'\nImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='bisector'\n\n"
                   "[Input1]\nName='x'\nRange=[0 10]\nNumMFs=2\nMF1='low':'gaussmf',[2 0]\nMF2='high':'sigmf',[3 7]\n\n"
                   "[Output1]\nName='y'\nRange=[0 1]\nNumMFs=1\nMF1='a':'trimf',[0 0.5 1]\n\n"
                   "[Rules]\n1, 1 (0.5) : 1\n-2, 1 (1) : 1\n")
    data, _ = from_fis(fis.read_text(), str(fis))
    x = data["variables"]["x"]["terms"]
    assert x["low"] == {"gaussmf": [0.0, 2.0]} and x["high"] == {"sigmf": [7.0, 3.0]}  # MATLAB: sigma, mean; slope, centre
    block = data["blocks"][0]
    assert block["operators"] == {"and": "product", "or": "probor", "implication": "product", "aggregation": "sum"}
    assert [r["rule"] for r in block["rules"]] == ["if x is low then y is a", "if x is not high then y is a"]
    assert block["rules"][0]["weight"] == 0.5 and data["variables"]["y"]["defuzzify"] == "bisector"
    bad = tmp_path / "sugeno.fis"
    bad.write_text("[System]\nName='s'\nType='sugeno'\n")
    with pytest.raises(KbpaintError, match="Mamdani") as e:
        from_fis(bad.read_text(), str(bad))
    assert str(e.value.problems[0].location) == f"{bad}:3:6"
