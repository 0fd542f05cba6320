"""The wet paint a stroke drags along: as the brush travels, the paint it carries turns
towards the paint beneath it (:func:`picked_up`). The canvas is read as it stands when the
stroke is laid, so strokes are worked out one at a time; the work per stroke is a compiled
kernel (:data:`kernel`), loaded once like the melt's."""
from __future__ import annotations

import math

import numpy as np

from kbpaint.engine.jit import LoadedOnce

from .geometry import MIN_PX
from .melt import UNSEEN

#: Where a stroke feels the paint beneath it: at each node, a 3 x 3 grid as wide as its bristles spread.
_ACROSS, _DOWN = np.array([-1.0, 0.0, 1.0] * 3), np.repeat([-1.0, 0.0, 1.0], 3)
_SAMPLES = len(_ACROSS)


def picked_up(s, pixels: np.ndarray, ground, long_side: int, paint: dict) -> tuple | None:
    """Stroke ``s`` dragging the wet paint of ``pixels`` (the canvas before it, BGRA
    premultiplied; ``ground`` its bare ground's RGB, 0..255, None for a transparent one)
    along: the brush starts with its own colour and, as it travels, the paint it carries
    turns towards the paint beneath (the mean of what it feels around each node after the
    first, as far out as its bristles spread), two thirds of the way in ``pickup_length``
    stroke widths; bare ground gives nothing. Its colour at each node is its own moved
    ``s.pickup`` of the way to what it carries.
    Returns (the first node, the last, in pixels; the nodes' positions along the line between
    them, 0..1; their sRGB colours), or None where that changes nothing (a dab, a dry place)."""
    pts = s.nodes * long_side
    (x0, y0), (x1, y1) = pts[0].tolist(), pts[-1].tolist()
    cx, cy = x1 - x0, y1 - y0
    span2 = cx * cx + cy * cy
    if span2 < 1:
        return None
    width = np.maximum(s.widths * long_side, MIN_PX)
    colours = np.empty((len(pts), 3))
    bare = np.zeros(3) if ground is None else np.asarray(ground, np.float64)
    if not kernel()(pts, width, pixels, bare, ground is not None, paint["bristle_spread"], paint["pickup_length"],
                    s.pickup, np.asarray(s.colour, np.float64), colours):
        return None
    t = np.maximum.accumulate(np.clip(((pts[:, 0] - x0) * cx + (pts[:, 1] - y0) * cy) / span2, 0, 1))
    return (x0, y0), (x1, y1), t, colours


def _carry(pts, width, pixels, ground, dry_ground, spread, length, pickup, load, colours):  # pragma: no cover - compiled
    """The colours of :func:`picked_up` at the nodes, written into ``colours`` (n, 3); False
    where none moves by half a level (:data:`~.melt.UNSEEN`) from the stroke's own."""
    h, w = pixels.shape[0], pixels.shape[1]
    n = pts.shape[0]
    carried = load.copy()
    colours[0] = load
    moved = False
    wet = np.zeros(4)
    for k in range(1, n):
        q = spread * width[k]
        wet[:] = 0.0
        for j in range(_SAMPLES):
            y = min(h - 1, max(0, int(pts[k, 1] + q * _DOWN[j])))
            x = min(w - 1, max(0, int(pts[k, 0] + q * _ACROSS[j])))
            b, g, r, a = pixels[y, x, 0], pixels[y, x, 1], pixels[y, x, 2], pixels[y, x, 3]
            if a == 0:
                continue
            if dry_ground and max(abs(int(r) - ground[0]), abs(int(g) - ground[1]), abs(int(b) - ground[2])) <= 1:
                continue  # bare ground is dry
            wet[0] += r
            wet[1] += g
            wet[2] += b
            wet[3] += a
        amount = wet[3]
        if amount:
            travel = math.hypot(pts[k, 0] - pts[k - 1, 0], pts[k, 1] - pts[k - 1, 1]) / (length * width[k])
            rate = -math.expm1(-travel) * amount / (255 * _SAMPLES)
            for c in range(3):
                carried[c] += rate * (wet[c] / amount - carried[c])
        for c in range(3):
            colours[k, c] = load[c] + pickup * (carried[c] - load[c])
            moved = moved or abs(colours[k, c] - load[c]) >= UNSEEN
    return moved


#: The compiled :func:`_carry`: ``kernel()`` loads it on first use (see
#: :class:`~kbpaint.engine.jit.LoadedOnce`), ``warm_up()`` beforehand in a thread.
kernel = LoadedOnce(_carry, lambda: (np.zeros((2, 2)), np.ones(2), np.zeros((1, 1, 4), np.uint8), np.zeros(3), True,
                                     1.0, 1.0, 0.5, np.zeros(3), np.zeros((2, 3))), "kbpaint-pickup", nogil=True)
warm_up = kernel.warm_up
