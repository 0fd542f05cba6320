"""Rasterising a stroke list with Skia: anti-aliased variable-width strokes with bristle streaks.

Each stroke is filled as an outline built from its width profile (round ends, smooth
sides through the nodes), at its opacity. A stroke on a lost edge has its outline
melted (a blur of ``softness`` half-widths); one that lifts off dry loses ``dryness`` of
its paint towards its end (its opacity falls along it), leaving its bristle marks
broken over the canvas. Then bristle streaks run along it (the stroke list's ``paint``
record: how many, how spread, how much lighter and darker than its colour, how opaque),
so that the eye reads paint rather than flat shapes. The shapes come from
:mod:`.geometry`, which the SVG export draws too. Everything scales with the output
size; the same stroke list gives the same pixels every time.
"""
from __future__ import annotations

from dataclasses import replace

import cv2
import numpy as np
import skia

from . import melt
from .geometry import marks_all
from .melt import UNSEEN
from .model import StrokeList
from .pickup import picked_up
from .surface import relief

CONIC = 0.7071067811865476  # the weight of a conic that is a quarter circle


def _colour(rgb, alpha: float) -> skia.Color4f:
    r, g, b = rgb
    return skia.Color4f(min(1.0, max(0.0, float(r))), min(1.0, max(0.0, float(g))), min(1.0, max(0.0, float(b))),
                        float(alpha))


#: Skia's verb for each of :class:`.geometry.Shape`'s.
_VERBS = {"M": 0, "L": 1, "Q": 2, "A": 3}
_FRAMES: dict[str, tuple[bytes, bytes]] = {}  # verbs -> what comes before and after the points in Skia's serial form


def _path(shape) -> skia.Path:
    """A :class:`.geometry.Shape` as a Skia path, read from Skia's serial form (a header,
    the points as float32, the conic weights, the verbs padded to four bytes): one call,
    the same path as built verb by verb."""
    frame = _FRAMES.get(shape.verbs)
    if frame is None:
        conics = shape.verbs.count("A")
        verbs = bytes(_VERBS[v] for v in shape.verbs)
        head = np.array([5, len(shape.points), conics, len(verbs)], "<i4").tobytes()  # version 5, winding fill
        tail = np.full(conics, CONIC, "<f4").tobytes() + verbs + bytes(-len(verbs) % 4)
        frame = _FRAMES[shape.verbs] = (head, tail)
    path = skia.Path()
    if not path.readFromMemory(frame[0] + shape.points.astype("<f4").tobytes() + frame[1]):
        raise ValueError(f"not a path: {shape.verbs}")
    return path


def _surface(strokes: StrokeList, long_side: int, *, ground: bool = True) -> tuple[skia.Surface, np.ndarray]:
    """A canvas of the stroke list's shape at ``long_side``: its ground, or transparent; and
    its pixels (BGRA, premultiplied, Skia's own raster layout), which the surface draws into
    and a stroke reads."""
    aw, ah = strokes.aspect
    pixels = np.zeros((max(1, round(ah * long_side)), max(1, round(aw * long_side)), 4), np.uint8)
    surface = skia.Surface(pixels, colorType=skia.kBGRA_8888_ColorType, alphaType=skia.kPremul_AlphaType)
    surface.getCanvas().clear(skia.Color4f(*strokes.ground, 1.0) if ground else skia.Color4f(0, 0, 0, 0))
    return surface, pixels


def render(strokes: StrokeList, long_side: int, *, upto: int | None = None, texture: bool = True) -> np.ndarray:
    """RGBA uint8 image of the strokes (the first ``upto`` of them), long side ``long_side`` pixels,
    with the paint's relief and the canvas (:mod:`.surface`); without ``texture`` the bristle
    streaks and the relief are left out (a quick look at the colours)."""
    canvas = Canvas(strokes, long_side, texture=texture, relief=True)
    canvas.add(strokes.strokes[:upto])
    return canvas.image()


class Canvas:
    """A canvas that strokes are added to in order, a batch at a time, and that can be looked
    at between additions, each stroke drawn once: the finished painting (``relief=True``: the
    paint's relief and the canvas weave, :func:`render`, the pipelined rasteriser), the
    planner's view of its painting after every layer (``texture=False``), the time-lapse's
    frames, the report's layers (``ground=False``: on a transparent canvas). ``wet`` False draws
    every stroke in its own colour, the wet paint it would drag along left out (the
    planner's view: it decides where strokes go, which the wet paint does not change)."""

    def __init__(self, strokes: StrokeList, long_side: int, *, texture: bool = True, ground: bool = True,
                 relief: bool = False, wet: bool = True):
        self.paint, self.long_side, self.texture, self.count, self.wet = strokes.paint, long_side, texture, 0, wet
        self.surface, self.pixels = _surface(strokes, long_side, ground=ground)
        self.ground = np.round(np.asarray(strokes.ground) * 255) if ground else None
        relief_on = relief and texture and (strokes.paint.get("impasto", 0) > 0 or strokes.paint.get("canvas", 0) > 0)
        self.height = _height_surface(strokes, long_side) if relief_on else None

    def add(self, strokes) -> None:
        c = self.surface.getCanvas()
        h = self.height.getCanvas() if self.height is not None else None
        strokes = list(strokes)
        for s, m in zip(strokes, marks_all(strokes, self.long_side, self.paint, texture=self.texture)):
            paths = _paths(m)
            wet = self.wet and s.pickup > 0 and picked_up(s, self.pixels, self.ground, self.long_side, self.paint)
            _draw(c, m, paths, wet or None, self.pixels)
            if h is not None:
                _draw(h, _as_height(m, self.paint), paths)
            self.count += 1

    def image(self) -> np.ndarray:
        """RGBA uint8, with the relief and the canvas when there is a height field."""
        image = self.surface.makeImageSnapshot().toarray(colorType=skia.kRGBA_8888_ColorType)
        if self.height is None:
            return image
        z = self.height.makeImageSnapshot().toarray(colorType=skia.kRGBA_8888_ColorType)[..., 0].astype(np.float32) / 255
        return relief(image, z, self.paint, self.long_side)


def layer_images(strokes: StrokeList, long_side: int) -> list[np.ndarray]:
    """Each layer's strokes alone, RGBA on a transparent canvas without the relief: laid
    over the ground in order they give the painting's layers one by one."""
    out = []
    for layer in sorted({s.layer for s in strokes.strokes}):
        view = Canvas(strokes, long_side, ground=False)
        view.add(s for s in strokes.strokes if s.layer == layer)
        out.append(view.image())
    return out


def _height_surface(strokes: StrokeList, long_side: int) -> skia.Surface:
    aw, ah = strokes.aspect
    surface = skia.Surface(max(1, round(aw * long_side)), max(1, round(ah * long_side)))
    surface.getCanvas().clear(skia.Color4f(0, 0, 0, 1))
    return surface


def _as_height(m, paint: dict):
    """The marks of a stroke in grey: its body one layer of paint thick (unblurred: the relief
    is in the ridges, not in a melted outline), its streaks ridges as high as its bristle
    marks show (a calm passage is smooth)."""
    full = max(paint.get("bristle_opacity", 0.0) * m.opacity, 1e-6)
    body = paint["body"]
    return replace(m, colour=(body,) * 3, opacity=1.0, blur=0.0, fade=None,
                   streaks=[(shape, width, (min(1.0, body + paint["ridge"]),) * 3, min(1.0, alpha / full) ** 2) for shape, width, _, alpha in m.streaks])


def frames(strokes: StrokeList, long_side: int, count: int = 30):
    """The painting as it grows: ``count`` RGBA images at evenly spaced numbers of strokes,
    drawn on one canvas (the last is the finished painting)."""
    view = Canvas(strokes, long_side)
    n = len(strokes.strokes)
    for stop in sorted({max(1, round(n * (k + 1) / count)) for k in range(count)}) if n else [0]:
        view.add(strokes.strokes[view.count:stop])
        yield view.image()


def _paths(m) -> tuple[skia.Path, list[skia.Path]]:
    """The Skia paths of a stroke's body and streaks, built once for the paint and its relief."""
    return _path(m.body), [_path(shape) for shape, *_ in m.streaks]


def _draw(c: skia.Canvas, m, paths=None, wet=None, pixels: np.ndarray | None = None) -> None:
    """Draw marks ``m`` (their Skia ``paths``), the body in its colour, or along the colours of
    :func:`picked_up` (``wet``), its paint running out as its ``fade`` says; a melted body
    by :func:`.melt.draw` onto ``pixels`` (the canvas's own, when given)."""
    body_path, streak_paths = paths or _paths(m)
    gradient = _gradient(m, wet)
    if pixels is not None and melt.worth_it(body_path, m.blur):
        melt.draw(pixels, body_path, m.blur, gradient)
    else:
        body = skia.Paint(AntiAlias=True, Style=skia.Paint.kFill_Style)
        if m.blur:
            body.setMaskFilter(skia.MaskFilter.MakeBlur(skia.kNormal_BlurStyle, m.blur))
        p0, p1, stops, colours, alphas = gradient
        if len(stops) == 1:
            body.setColor4f(_colour(colours[0], alphas[0]))
        else:
            body.setShader(skia.GradientShader.MakeLinear(
                [skia.Point(*p0), skia.Point(*p1)], [_colour(c, a).toColor() for c, a in zip(colours, alphas)], stops))
        c.drawPath(body_path, body)
    if not m.streaks:
        return
    streak = skia.Paint(AntiAlias=True, Style=skia.Paint.kStroke_Style, StrokeCap=skia.Paint.kRound_Cap)
    for path, (_, width, colour, alpha) in zip(streak_paths, m.streaks):
        streak.setStrokeWidth(width)
        streak.setColor4f(skia.Color4f(*colour, alpha))  # streak colours lie in 0..1 (geometry, _as_height)
        c.drawPath(path, streak)


def _gradient(m, wet=None) -> tuple:
    """How a body's paint runs from its first node to its last: (start point, end point,
    stops 0..1, sRGB colours, opacities); one stop for a plain colour. A wet stroke (``wet``,
    from :func:`picked_up`) runs through the colours it carries (at the nodes' positions
    along it), with as few stops as a dry stroke's fade: where its paint runs out (its
    ``fade``), its own colour at the start, the colour it has where the fade begins and at
    its end, the opacity falling off from there; without a fade, its own colour up to the
    node before it first carries paint, then on to its end. (A stop at every node costs
    half as much again to draw.)"""
    if wet is not None:
        p0, p1, t, colours = wet
        if m.fade:
            start = m.fade[3]
            stops, alpha = [0.0, start, 1.0], [m.opacity, m.opacity, m.fade[2]]
        else:
            moved = np.flatnonzero(np.abs(colours - colours[0]).max(axis=1) > UNSEEN)
            depart = float(t[moved[0] - 1]) if len(moved) and moved[0] > 1 else 0.0
            stops = [0.0, depart, 1.0] if depart > 0 else [0.0, 1.0]
            alpha = [m.opacity] * len(stops)
        at = [colours[0]] + [[np.interp(x, t, channel) for channel in colours.T] for x in stops[1:-1]] + [colours[-1]]
        return p0, p1, stops, at, alpha
    if m.fade:
        p0, p1, end_alpha, start = m.fade
        return p0, p1, [0.0, start, 1.0], [m.colour] * 3, [m.opacity, m.opacity, end_alpha]
    return (0.0, 0.0), (0.0, 0.0), [0.0], [m.colour], [m.opacity]


#: How the PNGs written are compressed: zlib's run-length strategy after PNG's row filters. A
#: painting's grain leaves the usual string matching little to find: on portraits at 500 and
#: 1000 px this wrote files 10-20 % smaller than its level 3, in 60 % of the time.
PNG_COMPRESSION = 3
PNG_STRATEGY = cv2.IMWRITE_PNG_STRATEGY_RLE


def encode_png(rgba: np.ndarray) -> bytes:
    ok, data = cv2.imencode(".png", cv2.cvtColor(np.ascontiguousarray(rgba), cv2.COLOR_RGBA2BGRA),
                            [cv2.IMWRITE_PNG_COMPRESSION, PNG_COMPRESSION, cv2.IMWRITE_PNG_STRATEGY, PNG_STRATEGY])
    if not ok:
        raise ValueError("the painting could not be encoded as PNG")
    return data.tobytes()
