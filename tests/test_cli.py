"""The command line: outputs, explanations, and one- or two-line errors with exit status 2."""
from __future__ import annotations

import json
import subprocess
import sys

import cv2
import numpy as np
import pytest

from kbpaint.cli.main import main

from conftest import FIXTURES

EXAMPLE = str(FIXTURES / "example.yaml")


@pytest.fixture
def percepts(tmp_path):
    y, x = np.mgrid[0:60, 0:80]
    path = tmp_path / "p.npz"
    np.savez(path, value=x / 79.0, coi_distance=np.hypot(x - 40, y - 30) / 50.0)
    return path


def test_version_is_the_installed_packages(capsys):
    from importlib.metadata import version

    with pytest.raises(SystemExit) as stop:
        main(["--version"])
    assert stop.value.code == 0
    assert capsys.readouterr().out == f"kbpaint {version('kbpaint')}\n"


def test_rules_check_shipped_is_clean(capsys):
    assert main(["rules", "check"]) == 0
    assert capsys.readouterr().out.strip().endswith("no problems")


def test_rules_show_prints_rules_back_as_text(capsys):
    assert main(["rules", "show", EXAMPLE]) == 0
    out = capsys.readouterr().out
    assert "sharp-at-centre: if coi_distance is near and value is not mid then edge_hardness is hard" in out


def test_infer_writes_annotations_and_explains(percepts, tmp_path, capsys):
    out = tmp_path / "a.npz"
    assert main(["infer", "--knowledge", EXAMPLE, "--percepts", str(percepts), "-o", str(out), "--explain"]) == 0
    text = capsys.readouterr().out
    assert "sharp-at-centre" in text and "edge_hardness in [0, 1]" in text
    with np.load(out) as a:
        assert a["edge_hardness"].shape == (60, 80) and a["edge_hardness"].dtype == np.float32


def test_explain_json_and_trace(percepts, capsys):
    assert main(["infer", "--knowledge", EXAMPLE, "--percepts", str(percepts), "--explain", "--at", "40,30",
                 "--format", "json"]) == 0
    report = json.loads(capsys.readouterr().out)
    rules = {r["id"]: r for r in report["summary"]["rules"]}
    near = rules["sharp-at-centre"]
    assert 0 < near["share"] < 0.5
    cx, cy = near["centroid"]
    assert abs(cx - 40) < 3 and abs(cy - 30) < 3  # it fires around the centre of interest
    t = report["trace"]
    assert t["at"] == {"x": 40, "y": 30}
    assert {i["name"]: i["value"] for i in t["inputs"]}["coi_distance"] == 0.0
    out = t["outputs"][0]
    assert out["dominating_rule"] == "sharp-at-centre" and out["value"] > 0.7


def test_explain_text_fits_long_ids_lists_disabled_rules_and_warns_of_weak_support(percepts, tmp_path, capsys):
    long_id = "a-rule-whose-identifier-is-much-longer-than-thirty-characters"
    overlay = tmp_path / "overlay.yaml"
    overlay.write_text(f"""
parameters:
  explain.weak_support: {{default: 0.5, range: [0, 1]}}
blocks:
  - name: more
    rules:
      - id: {long_id}
        if: value is light
        then: edge_hardness is found
disable: [soft-away-from-centre]
""")
    assert main(["infer", "--knowledge", EXAMPLE, "--knowledge", str(overlay), "--percepts", str(percepts),
                 "--explain"]) == 0
    text = capsys.readouterr().out
    rows = [line for line in text.splitlines() if line.startswith(("rule ", long_id, "sharp-at-centre"))]
    assert len(rows) == 3
    # the columns line up: 'fired' and each share end in the same column, past the longest id
    assert len({line.index("fired") + 5 if line.startswith("rule ") else line.index("%") + 1 for line in rows}) == 1
    assert rows[0].index("fired") > len(long_id)
    assert "soft-away-from-centre" in text and "disabled" in text.split("soft-away-from-centre", 1)[1].split("\n")[0]
    # light values fire the long rule weakly at the edge of 'light': below 0.5 it is weak support
    assert "warning: weak support at" in text


def test_trace_hides_rules_that_do_not_fire_names_terms_and_has_no_float_noise(percepts, capsys):
    args = ["infer", "--knowledge", EXAMPLE, "--percepts", str(percepts), "--at", "0,0"]
    assert main(args) == 0
    text = capsys.readouterr().out
    assert "sharp-at-centre:" not in text  # it does not fire in the corner
    assert "(1 rules do not fire here; --all lists them)" in text
    assert "value = 0 (dark)" in text
    assert main(args + ["--all"]) == 0
    assert "0.000  sharp-at-centre" in capsys.readouterr().out
    assert main(args + ["--format", "json"]) == 0
    trace = json.loads(capsys.readouterr().out)["trace"]
    assert [r["id"] for r in trace["rules"]] == ["soft-away-from-centre"] and trace["rules_not_firing"] == 1
    numbers = [i["value"] for i in trace["inputs"]] + [o["value"] for o in trace["outputs"]]
    numbers += [m for i in trace["inputs"] for m in i["memberships"].values()]
    assert all(n == 0 or abs(n) > 1e-9 for n in numbers)


def test_maps_are_pngs_of_the_percepts_size(percepts, tmp_path, capsys):
    maps = tmp_path / "maps"
    assert main(["infer", "--knowledge", EXAMPLE, "--percepts", str(percepts), "--maps", str(maps)]) == 0
    names = sorted(p.name for p in maps.iterdir())
    assert names == ["output-edge_hardness.png", "rule-sharp-at-centre.png", "rule-soft-away-from-centre.png"]
    img = cv2.imread(str(maps / "rule-sharp-at-centre.png"))
    assert img.shape == (60, 80, 3)
    assert img[30, 40].tolist() != img[0, 0].tolist()  # bright at the centre, dark in the corner


def _run(args, cwd=None):
    return subprocess.run([sys.executable, "-m", "kbpaint.cli", *args], capture_output=True, text=True, cwd=cwd)


@pytest.mark.parametrize("case", ["missing-file", "corrupt", "nan", "at-outside", "bad-set", "unknown-style",
                                  "nothing-to-do", "bad-option"])
def test_user_errors_are_short_and_exit_2(case, tmp_path, percepts):
    out = tmp_path / "out.npz"
    args = {"missing-file": ["infer", "--percepts", str(tmp_path / "nope.npz"), "-o", str(out)],
            "corrupt": ["infer", "--percepts", str(tmp_path / "bad.npz"), "-o", str(out)],
            "nan": ["infer", "--knowledge", EXAMPLE, "--percepts", str(tmp_path / "nan.npz"), "-o", str(out)],
            "at-outside": ["infer", "--knowledge", EXAMPLE, "--percepts", str(percepts), "--at", "500,2"],
            "bad-set": ["infer", "--percepts", str(percepts), "--set", "x=abc", "--explain"],
            "unknown-style": ["infer", "--percepts", str(percepts), "--style", "nope", "--explain"],
            "nothing-to-do": ["infer", "--knowledge", EXAMPLE, "--percepts", str(percepts)],
            "bad-option": ["infer", "--frobnicate"]}[case]
    (tmp_path / "bad.npz").write_bytes(b"not a zip at all")
    np.savez(tmp_path / "nan.npz", value=np.array([0.1, np.nan]), coi_distance=np.zeros(2))
    r = _run(args)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    lines = [line for line in r.stderr.splitlines() if line.strip()]
    assert 1 <= len(lines) <= 4, r.stderr  # message (+ hint); argparse adds its usage line
    assert not out.exists()


def test_written_files_get_ordinary_permissions(tmp_path):
    import os

    from kbpaint.engine.files import write_atomic

    old = os.umask(0o022)
    try:
        write_atomic(tmp_path / "a.png", b"x")
    finally:
        os.umask(old)
    assert (tmp_path / "a.png").stat().st_mode & 0o777 == 0o644
