"""The automatic object map against hand-drawn masks (tests/fixtures/masks), per face backend:
IoU of skin, hair and background, eye error in % of the inter-ocular distance, seconds.

Run: python benchmarks/faces.py   (needs ../shared/photos; the mesh row needs kbpaint[mesh])
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "tests"))

from face_masks import measure, specs  # noqa: E402

from kbpaint.engine.perception import face_mesh  # noqa: E402
from kbpaint.engine.perception.analysis import Options, analyze  # noqa: E402
from kbpaint.engine.perception.photo import read_photo  # noqa: E402

PHOTOS = HERE.parents[1] / "shared" / "photos"


def fmt(v, pct=False):
    return "   -  " if v is None else (f"{v:6.1f}" if pct else f"{v:6.3f}")


def main() -> None:
    backends = ["opencv"] + (["mesh"] if face_mesh.available() else [])
    print(f"{'photo':<34} {'backend':<7} {'skin':>6} {'hair':>6} {'backgr':>6} {'eye %':>6} {'s':>5}")
    for spec in specs():
        photo = read_photo(PHOTOS / spec["photo"])
        for backend in backends:
            t = time.perf_counter()
            a = analyze(photo, options=Options(faces=backend))
            dt = time.perf_counter() - t
            face = a.faces[0] if a.faces else None
            m = measure(spec, a.percepts["object"].round().astype("uint8"), face.eyes if face else [])
            print(f"{spec['photo']:<34} {backend:<7} {fmt(m['skin'])} {fmt(m['hair'])} {fmt(m['background'])} "
                  f"{fmt(m['eye_error'], True)} {dt:5.2f}")


if __name__ == "__main__":
    main()
