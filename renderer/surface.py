"""The paint's surface: a height field laid down by the strokes, lit by a raking light
(impasto), and the canvas weave where the paint is thin.

Each stroke is drawn a second time, in grey, into a height map: its body at the thickness
of its paint (less where it ran dry), its bristle streaks as ridges on top; a later stroke
covers the ridges of the one beneath, as wet paint does. The colour image is then shaded
by the height map's slope towards a light from ``light_angle`` (``texture.impasto`` the
strength), and where the height is low — thin paint, bare ground — the weave of the
canvas shows (``texture.canvas``, a weave of period ``texture.weave`` of the long side).
Pure numpy on the two images, so the cost is linear in the output's pixels.
"""
from __future__ import annotations

import cv2
import numpy as np

MIN_ROUND_PX = 0.6  # the ridges' rounding is at least this many output pixels (sharper aliases)


def _shade(z: np.ndarray, long_side: int, angle: float, gain: float, rounding: float) -> np.ndarray:
    """-1..1: how far each pixel of the height map ``z`` faces away from / towards the light,
    the ridges rounded by ``rounding`` thousandths of the long side."""
    z = cv2.GaussianBlur(z, (0, 0), max(MIN_ROUND_PX, rounding * long_side / 1000))
    scale = long_side / 1000.0  # slopes in the same units at any output size
    gx = cv2.Sobel(z, cv2.CV_32F, 1, 0, ksize=3) / 8 * scale
    gy = cv2.Sobel(z, cv2.CV_32F, 0, 1, ksize=3) / 8 * scale
    a = np.deg2rad(angle)
    lx, ly = np.cos(a), -np.sin(a)  # 135 degrees: from the upper left (image y points down)
    return np.tanh(-(gx * lx + gy * ly) * gain)


def relief(colour: np.ndarray, height: np.ndarray, paint: dict, long_side: int) -> np.ndarray:
    """``colour`` (RGBA uint8) shaded by ``height`` (float 0..1, same size) per the
    stroke list's ``paint`` record (``impasto``, ``light_angle``, ``canvas``, ``weave``, the
    relief's ``relief_light``, ``relief_shadow`` and ``ridge_round``): no record, no relief."""
    impasto, canvas = paint.get("impasto", 0.0), paint.get("canvas", 0.0)
    if impasto <= 0 and canvas <= 0:
        return colour
    h, w = height.shape
    angle, rounding = paint["light_angle"], paint["ridge_round"]
    shade = np.zeros((h, w), np.float32)
    if impasto > 0:
        shade += impasto * _shade(height.astype(np.float32), long_side, angle, paint["relief_gain"], rounding)
    if canvas > 0:  # the weave, showing where the paint is thin or the ground bare
        period = max(4.0, paint["weave"] * long_side)  # finer would alias away
        across = np.sin(2 * np.pi * np.arange(w, dtype=np.float32) / period)
        down = np.sin(2 * np.pi * np.arange(h, dtype=np.float32) / period)
        weave = 0.5 * (down[:, None] * across[None, :] + 1)
        thin = (1 - np.clip(height / paint["body"], 0, 1)) ** 2
        shade += canvas * _shade((paint["weave_depth"] * weave).astype(np.float32), long_side, angle,
                                 paint["relief_gain"], rounding) * thin
    rgb = colour[..., :3].astype(np.float32) / 255
    s = np.clip(shade, -1, 1)[..., None]
    up, down = np.maximum(s, 0) * paint["relief_light"], np.minimum(s, 0) * paint["relief_shadow"]
    lit = rgb + (1 - rgb) * up + rgb * down
    out = colour.copy()
    out[..., :3] = np.clip(lit * 255 + 0.5, 0, 255).astype(np.uint8)
    return out
