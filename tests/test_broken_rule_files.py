"""Golden tests: each broken rule file gives exactly its recorded report and exit status 2."""
from __future__ import annotations

import os

import pytest

from kbpaint.cli.main import main

from conftest import FIXTURES

BROKEN = sorted((FIXTURES / "broken").glob("*.yaml")) + [FIXTURES / "broken" / "circular" / "a.yaml"]


@pytest.mark.parametrize("path", BROKEN, ids=lambda p: p.stem if p.parent.name == "broken" else "circular")
def test_broken_file_report(path, capsys, monkeypatch):
    monkeypatch.chdir(FIXTURES)
    rel = os.path.relpath(path, FIXTURES)
    assert main(["rules", "check", rel]) == 2
    expected = path.with_suffix(".expected").read_text()
    assert capsys.readouterr().out == expected


def test_misspelled_term_names_place_and_suggestion(capsys, monkeypatch):
    monkeypatch.chdir(FIXTURES)
    assert main(["rules", "check", "broken/misspelled-term.yaml"]) == 2
    first = capsys.readouterr().out.splitlines()
    assert first[0].startswith("broken/misspelled-term.yaml:18:31: error:")
    assert "did you mean 'dark'?" in "\n".join(first)


def test_every_problem_is_reported_not_just_the_first(capsys, monkeypatch):
    monkeypatch.chdir(FIXTURES)
    main(["rules", "check", "broken/bad-terms.yaml"])
    out = capsys.readouterr().out
    assert out.count(": error:") == 7


def test_json_format_gives_located_problems(capsys, monkeypatch):
    import json

    monkeypatch.chdir(FIXTURES)
    assert main(["rules", "check", "--format", "json", "broken/misspelled-hedge.yaml"]) == 2
    problems = json.loads(capsys.readouterr().out)
    assert problems[0]["line"] == 18 and problems[0]["column"] == 31
    assert problems[0]["hint"] == "did you mean 'very'?"


def test_python_tags_are_never_constructed(tmp_path, monkeypatch, capsys):
    marker = tmp_path / "owned"
    (tmp_path / "evil.yaml").write_text(f"variables: !!python/object/apply:os.system ['touch {marker}']\n")
    monkeypatch.chdir(tmp_path)
    assert main(["rules", "check", "evil.yaml"]) == 2
    assert not marker.exists()
