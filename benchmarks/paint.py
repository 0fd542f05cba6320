"""Painting time: a whole paint at 512 / 1024 / 2048 px working size, and re-rendering the
1024 px stroke list at 3840 px; ratios to 1024 px next to the pixel-count ratios; peak
memory; the planner and rasteriser drawing while planning against one after the other; and
the planner and rasteriser against a baseline renderer measured in the same run (the
renderer/ of git revision BASELINE, loaded beside this one, on the same annotations).

Run: python benchmarks/paint.py [PHOTO] [--baseline REV]   (default: scikit-image's astronaut,
     and the renderer before the brush knowledge)
"""
from __future__ import annotations

import importlib
import inspect
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from kbpaint.engine.annotations import annotate
from kbpaint.engine.fuzzy.knowledge_base import load_knowledge, shipped_knowledge
from kbpaint.engine.perception.analysis import Options, analyze
from kbpaint.renderer.pipelined import plan_and_render
from kbpaint.renderer.planner import plan_strokes
from kbpaint.renderer.raster import encode_png, render

BASELINE = "032b536"  # the last renderer whose decisions were Python literals
ROOT = Path(__file__).resolve().parents[1]


def baseline_renderer(rev: str):
    """The planner and rasteriser of ``rev``'s renderer/, importable beside ours (or None)."""
    out = Path(tempfile.mkdtemp()) / "kbpaint_baseline"
    out.mkdir()
    try:
        names = subprocess.run(["git", "-C", str(ROOT), "ls-tree", "--name-only", rev, "renderer/"],
                               capture_output=True, text=True, check=True).stdout.split()
        for name in names:
            if name.endswith(".py"):
                text = subprocess.run(["git", "-C", str(ROOT), "show", f"{rev}:{name}"], capture_output=True,
                                      text=True, check=True).stdout
                (out / Path(name).name).write_text(text)
    except (subprocess.CalledProcessError, FileNotFoundError):
        return None
    sys.path.insert(0, str(out.parent))
    return importlib.import_module("kbpaint_baseline.planner"), importlib.import_module("kbpaint_baseline.raster")


def _timed(work) -> float:
    t = time.perf_counter()
    work()
    return time.perf_counter() - t


def paint_once(photo, kb, side: int):
    t = time.perf_counter()
    a = analyze(photo, options=Options(long_side=side))
    t_an = time.perf_counter()
    ann = annotate(a, kb.infer(a.percepts))
    t_inf = time.perf_counter()
    strokes = plan_strokes(ann, seed=0)
    t_plan = time.perf_counter()
    encode_png(render(strokes, side))
    t_end = time.perf_counter()
    return a, ann, strokes, {"analyze": t_an - t, "infer": t_inf - t_an, "plan": t_plan - t_inf,
                             "render": t_end - t_plan, "total": t_end - t}


def main() -> None:
    rev = sys.argv[sys.argv.index("--baseline") + 1] if "--baseline" in sys.argv else BASELINE
    if "--baseline" in sys.argv:
        i = sys.argv.index("--baseline")
        del sys.argv[i:i + 2]
    from common import photo_at

    photo = photo_at(2048)
    kb = load_knowledge([shipped_knowledge()])
    times, kept = {}, {}
    for side in (512, 1024, 2048):
        a, ann, strokes, t = paint_once(photo, kb, side)
        times[side] = t["total"]
        if side == 1024:
            kept = {"analysis": a, "annotations": ann, "strokes": strokes, "plan": t["plan"], "render": t["render"]}
        print(f"{side:5d} px: {t['total']:6.2f} s  (analyze {t['analyze']:.2f}, infer {t['infer']:.2f}, "
              f"plan {t['plan']:.2f}, render {t['render']:.2f}; {len(strokes.strokes):,} strokes)")
    for side in (512, 2048):
        print(f"time {side} / 1024 = {times[side] / times[1024]:.2f}   (pixels {(side / 1024) ** 2:.2f})")
    t = time.perf_counter()
    _, image = plan_and_render(kept["annotations"], 1024, seed=0)
    encode_png(image)
    drawn_while = time.perf_counter() - t
    serial = kept["plan"] + kept["render"]
    print(f"1024 px plan + render, drawn while planned (the paint command's way): {drawn_while:.2f} s "
          f"against {serial:.2f} s one after the other (ratio {drawn_while / serial:.2f})")
    big = _timed(lambda: encode_png(render(kept["strokes"], 3840)))
    print(f"re-render the 1024 px stroke list at 3840 px: {big:.2f} s")
    base = baseline_renderer(rev)
    if base is None:
        print(f"baseline {rev}: not found in this repository's history; no ratio")
    else:
        planner, raster = base
        ann = kept["annotations"]

        def plan_old():
            if next(iter(inspect.signature(planner.plan_strokes).parameters)) == "annotations":  # of annotations
                return planner.plan_strokes(ann, seed=0)
            return planner.plan_strokes(ann.rgb, kept["analysis"].percepts, ann.values, seed=0)  # before them

        # a first, untimed run loads (or compiles: its files lie elsewhere) the baseline's compiled
        # code, as this code's was loaded by the 512 px paint before its 1024 px one was timed
        raster.render(plan_old(), 256)
        t = time.perf_counter()
        old = plan_old()
        t_plan = time.perf_counter() - t
        our_plan = min(kept["plan"], _timed(lambda: plan_strokes(ann, seed=0)))
        t_render = min(_timed(lambda: raster.encode_png(raster.render(old, 1024))) for _ in range(2))
        ours = min(kept["render"], _timed(lambda: encode_png(render(kept["strokes"], 1024))))
        t_big = _timed(lambda: raster.encode_png(raster.render(old, 3840)))
        print(f"baseline renderer {rev} on the same 1024 px annotations: plan {t_plan:.2f} s, render {t_render:.2f} s, "
              f"3840 px {t_big:.2f} s ({len(old.strokes):,} strokes)")
        print(f"ratio this / baseline: plan {our_plan / t_plan:.2f} (this code's faster of two), render "
              f"{ours / t_render:.2f} (the faster of two each), "
              f"3840 px re-render {big / t_big:.2f}")
    print(f"peak RSS {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")


if __name__ == "__main__":
    main()
