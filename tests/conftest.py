from __future__ import annotations

import fcntl
import hashlib
import os
import pickle
import shutil
import tempfile
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

FIXTURES = Path(__file__).parent / "fixtures"
SHARED_PHOTOS = Path(__file__).resolve().parents[1].parent / "shared" / "photos"
#: The environment variable naming a folder that the test processes of one run share
#: (pytest-xdist's workers inherit it from the process that starts them), so that a
#: shared photo's analysis and default paintings are made once per run, not once per process.
SHARE = "KBPAINT_TEST_SHARE"


def pytest_configure(config):
    if not os.environ.get(SHARE):
        config.kbpaint_share = tempfile.mkdtemp(prefix="kbpaint-tests-")
        os.environ[SHARE] = config.kbpaint_share


def pytest_unconfigure(config):
    share = getattr(config, "kbpaint_share", None)
    if share:
        shutil.rmtree(share, ignore_errors=True)
        os.environ.pop(SHARE, None)


def _made_once(key: str, make):
    """``make()``, or what a test process of this run already made under ``key`` (the
    first to ask makes it, the others wait for it)."""
    share = os.environ.get(SHARE)
    if not share or not Path(share).is_dir():
        return make()
    path = Path(share) / key
    with open(path.with_name(key + ".lock"), "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if path.exists():
            return pickle.loads(path.read_bytes())
        value = make()
        part = path.with_name(key + ".part")
        part.write_bytes(pickle.dumps(value, protocol=pickle.HIGHEST_PROTOCOL))
        os.replace(part, path)
        return value


def shared_folder(key: str, fill) -> Path:
    """A folder that ``fill(folder)`` writes, made once per run (:func:`_made_once`: the first
    test process to ask fills it, the others wait and read the same files); tests only read it."""
    share = os.environ.get(SHARE)
    root = Path(share) if share and Path(share).is_dir() else Path(tempfile.mkdtemp(prefix="kbpaint-tests-"))

    def make():
        folder = root / key
        shutil.rmtree(folder, ignore_errors=True)  # what a failed fill left
        folder.mkdir()
        fill(folder)
        return folder

    return _made_once(key + ".folder", make)


def _frozen(arrays) -> None:
    for a in arrays:
        if isinstance(a, np.ndarray):
            a.flags.writeable = False


_SHARED_NAMES: dict[int, str] = {}  # id(shared_analysis(name)) -> name


@lru_cache(maxsize=None)
def shared_analysis(name: str):
    """The analysis of ``../shared/photos/NAME.jpg`` with the embedded defaults, made once per
    run (:func:`_made_once`); its arrays are read-only, so a test (or the code) that writes
    into them fails."""
    import kbpaint

    a = _made_once(f"analysis-{name}", lambda: kbpaint.analyze(SHARED_PHOTOS / f"{name}.jpg"))
    _frozen([a.rgb, *a.percepts.values()])
    _SHARED_NAMES[id(a)] = name
    return a


_ANNOTATIONS: dict[int, tuple] = {}  # id(analysis) -> (analysis, its default annotations, {(seed, brush): painting})


def default_painting(analysis, seed: int = 0, **brush: float):
    """``kbpaint.paint(analysis, seed=seed, set=brush)``, made once per test process for an
    analysis nothing changes, and once per run for :func:`shared_analysis`'s. The rules run
    once per analysis and process with the embedded defaults: ``brush`` may only name the
    renderer's own parameters (``renderer.brush.PARAMETERS``, ``renderer.drawing.PARAMETERS``,
    ``renderer.strands.PARAMETERS``),
    which the rules do not read."""
    import kbpaint

    asked, paintings, key, name, digest = _asked(analysis, seed, brush)
    if key not in paintings:
        def make():
            p = kbpaint.render(asked, seed=seed)
            return p.image, p.strokes

        image, strokes = make() if name is None else _made_once(f"painting-{name}-{digest}", make)
        paintings[key] = kbpaint.Painting(image, strokes, asked)
    return paintings[key]


def default_strokes(analysis, seed: int = 0, **brush: float):
    """The stroke list of :func:`default_painting` with the same arguments (the same
    strokes), planned without drawing the picture unless that painting is made already:
    for a test that reads only the strokes."""
    from kbpaint.renderer.brush import Brush
    from kbpaint.renderer.planner import plan_strokes

    asked, paintings, key, name, digest = _asked(analysis, seed, brush)
    if key in paintings:
        return paintings[key].strokes
    planned = _STROKES.setdefault(id(analysis), {})
    if key not in planned:
        def make():
            strokes = plan_strokes(asked, seed=seed, brush=Brush.from_parameters(asked.parameters))
            strokes.meta["style"] = asked.meta.get("style") or "default"
            return strokes

        planned[key] = make() if name is None else _made_once(f"strokes-{name}-{digest}", make)
    return planned[key]


def _asked(analysis, seed: int, brush: dict):
    """The annotations a default painting is made from (``brush`` over the defaults), the
    paintings made of them so far, their key, and the shared name and digest to cache under."""
    from dataclasses import replace

    import kbpaint
    from kbpaint.renderer.brush import PARAMETERS
    from kbpaint.renderer.drawing import PARAMETERS as DRAWING
    from kbpaint.renderer.strands import PARAMETERS as STRANDS

    own = {*PARAMETERS.values(), *DRAWING.values(), *STRANDS.values()}
    assert set(brush) <= own, f"not the renderer's own: {set(brush) - own}"
    if id(analysis) not in _ANNOTATIONS:
        ann = kbpaint.annotate(analysis)
        _frozen(ann.values.values())
        _ANNOTATIONS[id(analysis)] = (analysis, ann, {})
    _, ann, paintings = _ANNOTATIONS[id(analysis)]
    key = (seed, tuple(sorted(brush.items())))
    asked = replace(ann, parameters={**ann.parameters, **brush})
    return asked, paintings, key, _SHARED_NAMES.get(id(analysis)), hashlib.sha256(repr(key).encode()).hexdigest()[:16]


_STROKES: dict[int, dict] = {}  # id(analysis) -> {(seed, brush): stroke list planned alone}


def critique_checks(analysis, image, likeness=None):
    """The critique's checks of ``image`` (as rendered) by rule name."""
    from kbpaint.engine.critique import critique

    return {c.checks.split(" ")[0]: c for c in critique(analysis.rgb, image[..., :3].astype(np.float32) / 255,
                                                        analysis.percepts, analysis.plan, likeness=likeness)}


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
