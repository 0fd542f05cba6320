"""Perception time at three working sizes (512 / 1024 / 2048 px long side) on one photo
(first scaled to a 2048 px long side, so that every size is a real reduction), with
the ratios of the times and of the pixel counts to 1024 px.

Run: python benchmarks/analyze.py [PHOTO]   (default: scikit-image's astronaut)
"""
from __future__ import annotations

import resource
import time

from kbpaint.engine.perception.analysis import Options, analyze

from common import photo_at


def main() -> None:
    photo = photo_at(2048)
    times = {}
    for side in (512, 1024, 2048):
        analyze(photo, options=Options(long_side=side))  # warm caches
        t = time.perf_counter()
        a = analyze(photo, options=Options(long_side=side))
        times[side] = time.perf_counter() - t
        steps = ", ".join(f"{k} {v:.2f}" for k, v in a.timings.items())
        print(f"{side:5d} px: {times[side]:6.2f} s   ({steps})")
    for side in (512, 2048):
        print(f"time {side} / 1024 = {times[side] / times[1024]:.2f}   (pixels {(side / 1024) ** 2:.2f})")
    print(f"peak RSS {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")


if __name__ == "__main__":
    main()
