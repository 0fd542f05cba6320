"""Rasterising a stroke list with Skia: anti-aliased variable-width strokes with bristle streaks.

Each stroke is filled as an outline built from its width profile (round ends, smooth
sides through the nodes), at its opacity; then a few bristle streaks run along it, a
little lighter and darker than its colour, so that the eye reads paint rather than
flat shapes. Everything scales with the output size; the same stroke list gives the
same pixels every time.
"""
from __future__ import annotations

import random

import numpy as np
import skia

from .geometry import directions
from .model import Stroke, StrokeList

BRISTLES = 4


def _outline(pts: np.ndarray, widths: np.ndarray, d: np.ndarray, unit_normal: np.ndarray) -> skia.Path:
    nrm = unit_normal * (widths[:, None] / 2)
    left, right = pts + nrm, pts - nrm
    path = skia.Path()
    path.moveTo(*left[0])
    _smooth(path, left)
    end, r_end = pts[-1], widths[-1] / 2
    path.conicTo(*(end + d[-1] * r_end + nrm[-1]), *(end + d[-1] * r_end), 0.7071)
    path.conicTo(*(end + d[-1] * r_end - nrm[-1]), *right[-1], 0.7071)
    _smooth(path, right[::-1])
    start, r0 = pts[0], widths[0] / 2
    path.conicTo(*(start - d[0] * r0 - nrm[0]), *(start - d[0] * r0), 0.7071)
    path.conicTo(*(start - d[0] * r0 + nrm[0]), *left[0], 0.7071)
    path.close()
    return path


def _smooth(path: skia.Path, pts: np.ndarray) -> None:
    """Quadratic segments through the midpoints, with the nodes as control points."""
    if len(pts) == 2:
        path.lineTo(*pts[1])
        return
    for i in range(1, len(pts) - 1):
        mid = (pts[i] + pts[i + 1]) / 2
        path.quadTo(*pts[i], *(mid if i < len(pts) - 2 else pts[i + 1]))


def _colour(rgb, alpha: float) -> skia.Color4f:
    r, g, b = (min(1.0, max(0.0, float(c))) for c in rgb)
    return skia.Color4f(r, g, b, float(alpha))


def _canvas(strokes: StrokeList, long_side: int):
    aw, ah = strokes.aspect
    surface = skia.Surface(max(1, round(aw * long_side)), max(1, round(ah * long_side)))
    surface.getCanvas().clear(skia.Color4f(*strokes.ground, 1.0))
    body = skia.Paint(AntiAlias=True, Style=skia.Paint.kFill_Style)
    streak = skia.Paint(AntiAlias=True, Style=skia.Paint.kStroke_Style, StrokeCap=skia.Paint.kRound_Cap)
    return surface, body, streak


def render(strokes: StrokeList, long_side: int, *, upto: int | None = None, texture: bool = True) -> np.ndarray:
    """RGBA uint8 image of the strokes (the first ``upto`` of them), long side ``long_side`` pixels;
    without ``texture`` the bristle streaks are left out (a quick look at the colours)."""
    surface, body, streak = _canvas(strokes, long_side)
    c = surface.getCanvas()
    for s in strokes.strokes[:upto]:
        _draw(c, s, long_side, body, streak, texture)
    return surface.makeImageSnapshot().toarray(colorType=skia.kRGBA_8888_ColorType)


def frames(strokes: StrokeList, long_side: int, count: int = 30):
    """The painting as it grows: ``count`` RGBA images at evenly spaced numbers of strokes,
    drawn on one canvas (the last is the finished painting)."""
    surface, body, streak = _canvas(strokes, long_side)
    c = surface.getCanvas()
    n = len(strokes.strokes)
    marks = sorted({max(1, round(n * (k + 1) / count)) for k in range(count)}) if n else [0]
    done = 0
    for mark in marks:
        for s in strokes.strokes[done:mark]:
            _draw(c, s, long_side, body, streak, True)
        done = mark
        yield surface.makeImageSnapshot().toarray(colorType=skia.kRGBA_8888_ColorType)


def _draw(c: skia.Canvas, s: Stroke, scale: float, body: skia.Paint, streak: skia.Paint, texture: bool) -> None:
    pts = s.nodes * scale
    widths = np.maximum(s.widths * scale, 0.6)
    d, nrm = directions(pts)
    body.setColor4f(_colour(s.colour, s.opacity))
    c.drawPath(_outline(pts, widths, d, nrm), body)
    if not texture or s.brush == "highlight" or widths.max() < 3:
        return
    rng = random.Random(s.id)  # the same streaks for the same stroke, at any size
    for b in range(BRISTLES):
        off = rng.uniform(-0.38, 0.38)
        shade = rng.uniform(-0.09, 0.07)
        thickness = rng.uniform(0.05, 0.12)
        line = pts + nrm * (off * widths[:, None])
        path = skia.Path()
        path.moveTo(*line[0])
        _smooth(path, line)
        streak.setStrokeWidth(float(max(0.6, widths.mean() * thickness)))
        streak.setColor4f(_colour(np.asarray(s.colour) * (1 + shade), 0.35 * s.opacity))
        c.drawPath(path, streak)


def encode_png(rgba: np.ndarray) -> bytes:
    img = skia.Image.fromarray(np.ascontiguousarray(rgba), colorType=skia.kRGBA_8888_ColorType)
    return bytes(img.encodeToData(skia.kPNG, 100))
