"""Painting time: a whole `paint` at 512 / 1024 / 2048 px working size, and re-rendering its
stroke list at 3840 px; ratios to 1024 px next to the pixel-count ratios; peak memory.

Run: python benchmarks/paint.py [PHOTO]   (default: scikit-image's astronaut)
"""
from __future__ import annotations

import resource
import time

from kbpaint.engine import load_knowledge, shipped_knowledge
from kbpaint.engine.annotations import annotate
from kbpaint.engine.perception.analysis import Options, analyze
from kbpaint.renderer.planner import plan_strokes
from kbpaint.renderer.raster import encode_png, render

from common import photo_at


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
    return strokes, {"analyze": t_an - t, "infer": t_inf - t_an, "plan": t_plan - t_inf, "render": t_end - t_plan,
                     "total": t_end - t}


def main() -> None:
    photo = photo_at(2048)
    kb = load_knowledge([shipped_knowledge()])
    times = {}
    strokes_1024 = None
    for side in (512, 1024, 2048):
        strokes, t = paint_once(photo, kb, side)
        times[side] = t["total"]
        if side == 1024:
            strokes_1024 = strokes
        print(f"{side:5d} px: {t['total']:6.2f} s  (analyze {t['analyze']:.2f}, infer {t['infer']:.2f}, "
              f"plan {t['plan']:.2f}, render {t['render']:.2f}; {len(strokes.strokes):,} strokes)")
    for side in (512, 2048):
        print(f"time {side} / 1024 = {times[side] / times[1024]:.2f}   (pixels {(side / 1024) ** 2:.2f})")
    t = time.perf_counter()
    encode_png(render(strokes_1024, 3840))
    print(f"re-render the 1024 px stroke list at 3840 px: {time.perf_counter() - t:.2f} s")
    print(f"peak RSS {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")


if __name__ == "__main__":
    main()
