from __future__ import annotations

from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

FIXTURES = Path(__file__).parent / "fixtures"
SHARED_PHOTOS = Path(__file__).resolve().parents[1].parent / "shared" / "photos"


def _frozen(arrays) -> None:
    for a in arrays:
        if isinstance(a, np.ndarray):
            a.flags.writeable = False


@lru_cache(maxsize=None)
def shared_analysis(name: str):
    """The analysis of ``../shared/photos/NAME.jpg`` with the embedded defaults, made once per
    test process; its arrays are read-only, so a test (or the code) that writes into them fails."""
    import kbpaint

    a = kbpaint.analyze(SHARED_PHOTOS / f"{name}.jpg")
    _frozen([a.rgb, *a.percepts.values()])
    return a


_ANNOTATIONS: dict[int, tuple] = {}  # id(analysis) -> (analysis, its default annotations, {(seed, brush): painting})


def default_painting(analysis, seed: int = 0, **brush: float):
    """``kbpaint.paint(analysis, seed=seed, set=brush)``, made once per test process for an
    analysis nothing changes (such as :func:`shared_analysis`'s). The rules run once per
    analysis with the embedded defaults: ``brush`` may only name the renderer's own
    parameters (``renderer.brush.PARAMETERS``), which the rules do not read."""
    from dataclasses import replace

    import kbpaint
    from kbpaint.renderer.brush import PARAMETERS

    assert set(brush) <= set(PARAMETERS.values()), f"not the renderer's own: {set(brush) - set(PARAMETERS.values())}"
    if id(analysis) not in _ANNOTATIONS:
        ann = kbpaint.annotate(analysis)
        _frozen(ann.values.values())
        _ANNOTATIONS[id(analysis)] = (analysis, ann, {})
    _, ann, paintings = _ANNOTATIONS[id(analysis)]
    key = (seed, tuple(sorted(brush.items())))
    if key not in paintings:
        paintings[key] = kbpaint.render(replace(ann, parameters={**ann.parameters, **brush}), seed=seed)
    return paintings[key]


@pytest.fixture
def write(tmp_path):
    """Write a knowledge file into a temporary folder and return its path."""

    def _write(name: str, text: str) -> Path:
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
        return path

    return _write


# property-based tests draw the same examples on every run (a fixed seed), so a CI failure reproduces
from hypothesis import settings  # noqa: E402

settings.register_profile("kbpaint", derandomize=True)
settings.load_profile("kbpaint")
