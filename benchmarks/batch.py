"""Batch throughput: 8 paintings (2 photos x 2 styles x 2 drama values) at 512 px, in this
process one after another (the baseline), on the local pool of 2 processes, and on a
2-worker Dask LocalCluster (when kbpaint[dask] is installed); paintings per minute and the
ratio to the baseline, each run into a fresh folder. Also the share of the baseline's time
that reusing perception saves: without reuse every painting would perceive its photo.

Run: python benchmarks/batch.py [PHOTO PHOTO]   (default: scikit-image's astronaut and its mirror image)
"""
from __future__ import annotations

import importlib.util
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from PIL import Image

from kbpaint.batch import Options, plan_batch, run_batch, variants
from kbpaint.executors import Dask, Pool, Serial

LONG_SIDE = 512
GRID = variants(["default", "impressionistic"], [("drama", [0.0, 1.0])])


def photos(folder: Path) -> list[Path]:
    if len(sys.argv) > 2:
        return [Path(p) for p in sys.argv[1:3]]
    from skimage import data

    a = data.astronaut()
    Image.fromarray(a).save(folder / "astronaut.png")
    Image.fromarray(np.ascontiguousarray(a[:, ::-1])).save(folder / "mirrored.png")
    return [folder / "astronaut.png", folder / "mirrored.png"]


def timed(name: str, make, pics: list[Path], root: Path):
    batch = plan_batch(pics, root / name, variants=GRID, options=Options(long_side=LONG_SIDE))
    runner = make()
    start = time.perf_counter()
    try:
        outcome = run_batch(batch, runner)
    finally:
        runner.close()
    seconds = time.perf_counter() - start
    assert not outcome.failed, outcome.failed
    return seconds, outcome


def main() -> None:
    root = Path(tempfile.mkdtemp())
    pics = photos(root)
    n = len(pics) * len(GRID)
    runs = [("serial", Serial), ("pool-2", lambda: Pool(2))]
    if importlib.util.find_spec("distributed"):
        runs.append(("dask-local-2", lambda: Dask("local", 2)))
    else:
        print("(Dask's distributed is not installed: no LocalCluster run)")
    print(f"{n} paintings at {LONG_SIDE} px ({len(pics)} photos x {len(GRID)} variants)")
    base = None
    for name, make in runs:
        seconds, outcome = timed(name, make, pics, root)
        base = base or seconds
        print(f"  {name:13s} {seconds:6.1f} s  {60 * n / seconds:5.1f} paintings/min  x{base / seconds:.2f} "
              f"of serial")
        if name == "serial":
            per_photo = outcome.perception_seconds / outcome.perceived
            saved = per_photo * (n - outcome.perceived)
            print(f"  perception: {per_photo:.2f} s per photo; reusing it saves {saved:.1f} s, "
                  f"{saved / (seconds + saved):.0%} of a serial batch without reuse")


if __name__ == "__main__":
    main()
