"""Time-lapse of a painting as its strokes accumulate: an animated GIF or a folder of PNG frames."""
from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from kbpaint.engine.errors import KbpaintError
from kbpaint.engine.files import write_atomic

from .model import StrokeList
from .raster import encode_png, frames


def timelapse(strokes: StrokeList, target: Path, *, long_side: int = 480, count: int = 30,
              seconds: float = 4.0) -> tuple[list[tuple[Path, bytes]], int]:
    """The files of a time-lapse of ``count`` frames at ``target`` (one animated GIF, the last
    frame held, when it ends in ``.gif``; else ``frame-000.png``, ... in that folder) and the
    number of frames."""
    images = list(frames(strokes, long_side, count))
    if target.suffix.lower() == ".gif":
        from PIL import Image

        pics = [Image.fromarray(np.ascontiguousarray(f[..., :3])) for f in images]
        step = max(20, int(1000 * seconds / max(len(pics), 1)))
        buf = io.BytesIO()
        pics[0].save(buf, "GIF", save_all=True, append_images=pics[1:], loop=0,
                     duration=[step] * (len(pics) - 1) + [2000], optimize=True)
        return [(target, buf.getvalue())], len(images)
    if target.exists() and not target.is_dir():
        raise KbpaintError(f"--timelapse {target}: give a .gif file or a folder")
    return [(target / f"frame-{i:03d}.png", encode_png(f)) for i, f in enumerate(images)], len(images)


def write_timelapse(strokes: StrokeList, target: Path, **kw) -> int:
    """Write :func:`timelapse`'s files; returns the number of frames."""
    files, n = timelapse(strokes, target, **kw)
    if target.suffix.lower() != ".gif":
        target.mkdir(parents=True, exist_ok=True)
    for path, data in files:
        write_atomic(path, data)
    return n
