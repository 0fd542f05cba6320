"""The marks of a stroke as geometry, shared by the rasteriser (Skia) and the SVG export,
so that both draw the same shapes: the body's outline, its bristle streaks, its melt and
how its paint runs out.

A path is a :class:`Shape`: a string of verbs and the points they consume, in pixel
coordinates: ``M`` (move to a point), ``L`` (line to a point), ``Q`` (quadratic: a control
point and an end) and ``A`` (a quarter circle: the corner where its end tangents meet and
its end; a conic of weight √2/2 in Skia, an arc in SVG). The marks of many strokes are
computed together (:func:`marks_all`), those with as many nodes and the same brush as one
set of arrays.
"""
from __future__ import annotations

import random
from dataclasses import dataclass

import numpy as np

MIN_PX = 0.6       # no mark is drawn thinner than this many output pixels (it would vanish in anti-aliasing)
MIN_BLUR_PX = 0.3  # a melt narrower than this many output pixels is invisible: the outline stays sharp


def arc_lengths(pts: np.ndarray) -> np.ndarray:
    """The length of a polyline from its first point to each of its points."""
    seg = np.hypot(*np.diff(pts, axis=0).T) if len(pts) > 1 else np.zeros(0)
    return np.concatenate([[0.0], np.cumsum(seg)])


def resample(pts: np.ndarray, count: int, *values: np.ndarray) -> tuple[np.ndarray, ...]:
    """``count`` points evenly spaced along the polyline ``pts``, and each of ``values`` (one
    number per point of ``pts``) interpolated at them."""
    t = arc_lengths(pts)
    at = np.linspace(0.0, t[-1], count)
    points = np.stack([np.interp(at, t, pts[:, 0]), np.interp(at, t, pts[:, 1])], axis=1)
    return (points, *(np.interp(at, t, v) for v in values))


@dataclass(frozen=True)
class Shape:
    """A path: ``verbs`` (one letter each, see the module) and the ``points`` (k, 2) they use in order."""

    verbs: str
    points: np.ndarray


def directions(pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit tangents and unit normals (the tangent turned a quarter towards +y) at the nodes
    of polylines ``pts`` (..., n, 2)."""
    d = np.empty_like(pts, dtype=np.float64)  # np.gradient's differences, without its overhead per call
    d[..., 0, :], d[..., -1, :] = pts[..., 1, :] - pts[..., 0, :], pts[..., -1, :] - pts[..., -2, :]
    d[..., 1:-1, :] = (pts[..., 2:, :] - pts[..., :-2, :]) / 2.0
    d /= np.maximum(np.sqrt((d * d).sum(axis=-1, keepdims=True)), 1e-9)
    return d, np.stack([-d[..., 1], d[..., 0]], axis=-1)


def _smooth(lines: np.ndarray) -> tuple[str, np.ndarray]:
    """Through polylines ``lines`` (..., n, 2) after their first points: quadratic segments
    through the midpoints, the nodes as controls (a line for two nodes)."""
    n = lines.shape[-2]
    if n == 2:
        return "L", lines[..., 1:, :]
    ends = (lines[..., 1:-1, :] + lines[..., 2:, :]) / 2
    ends[..., -1, :] = lines[..., -1, :]
    return "Q" * (n - 2), np.stack([lines[..., 1:-1, :], ends], axis=-2).reshape(*lines.shape[:-2], 2 * (n - 2), 2)


def _cap(node, d, nrm, r, brush: str, end: float) -> tuple[str, list]:
    """From the side at ``node + nrm`` round to the side at ``node - nrm``, reaching along
    ``d`` (arrays (m, 2); ``r`` (m, 1)): the verbs and their points."""
    reach = d * (end * r)
    if brush == "flat":  # straight across, the corners kept
        return "LLL", [node + nrm + reach, node - nrm + reach, node - nrm]
    if brush == "filbert":
        return "QQ", [node + nrm + reach, node + reach, node - nrm + reach, node - nrm]
    tip = node + d * r
    return "AA", [tip + nrm, tip, tip - nrm, node - nrm]


def outlines(pts: np.ndarray, widths: np.ndarray, tangents, brush: str = "round", end: float = 1.0) -> tuple[str, np.ndarray]:
    """The bodies' outlines of strokes of ``n`` nodes (``pts`` (m, n, 2), ``widths`` (m, n),
    ``tangents`` their :func:`directions`): along one side, an end cap past the last node,
    back along the other side, a cap before the first node. The caps are the ``brush``'s:
    round (quarter circles), ``flat`` (square, reaching ``end`` half-widths past the node) or
    ``filbert`` (an oval reaching ``end`` half-widths). Returns the verbs and points (m, k, 2)."""
    d, unit = tangents
    nrm = unit * (widths[..., None] / 2)
    left, right = pts + nrm, pts - nrm
    side, left_pts = _smooth(left)
    _, right_pts = _smooth(right[:, ::-1])
    cap1, end_pts = _cap(pts[:, -1], d[:, -1], nrm[:, -1], widths[:, -1:] / 2, brush, end)
    cap0, start_pts = _cap(pts[:, 0], -d[:, 0], -nrm[:, 0], widths[:, :1] / 2, brush, end)
    points = np.concatenate([left[:, :1], left_pts, np.stack(end_pts, axis=1), right_pts, np.stack(start_pts, axis=1)], axis=1)
    return "M" + side + cap1 + side + cap0, points


@dataclass(frozen=True)
class Marks:
    """One stroke's marks at an output scale: everything either renderer needs."""

    body: Shape                # outline
    colour: tuple              # sRGB 0..1
    opacity: float
    blur: float                # Gaussian sigma of the melted outline, pixels (0: crisp)
    fade: tuple | None         # (start point, end point, end opacity, from): the paint running out
    streaks: list[tuple]       # (Shape, width px, sRGB colour, opacity) per bristle streak


def marks(s, scale: float, paint: dict, *, texture: bool = True) -> Marks:
    """The marks of stroke ``s`` (:class:`.model.Stroke`) at ``scale`` pixels per long side,
    with the stroke list's ``paint`` record (bristles, spread, shade, width, opacity, dry_from)."""
    return marks_all([s], scale, paint, texture=texture)[0]


def marks_all(strokes, scale: float, paint: dict, *, texture: bool = True) -> list[Marks]:
    """:func:`marks` of each of ``strokes``, in order."""
    strokes = list(strokes)
    groups: dict[tuple, list[int]] = {}
    for i, s in enumerate(strokes):
        groups.setdefault((len(s.nodes), s.brush), []).append(i)
    out: list = [None] * len(strokes)
    count = int(paint.get("bristles", 0))
    for (n, brush), members in groups.items():
        group = [strokes[i] for i in members]
        pts = np.stack([s.nodes for s in group]) * scale
        widths = np.maximum(np.stack([s.widths for s in group]) * scale, MIN_PX)
        tangents = directions(pts)
        end = paint.get(f"{brush}_end", 1.0)  # how far a flat or filbert brush's end reaches
        verbs, bodies = outlines(pts, widths, tangents, brush, end)
        across = widths.mean(axis=1)
        spans = np.sqrt(((pts[:, -1] - pts[:, 0]) ** 2).sum(axis=1))
        streaky = texture and brush != "highlight" and count > 0
        textured = [k for k in np.flatnonzero(widths.max(axis=1) >= paint["streaks_from"]).tolist()
                    if group[k].texture > 0] if streaky else []
        streaks = dict(zip(textured, _streaks([group[k] for k in textured], pts[textured], widths[textured],
                                              tangents[1][textured], across[textured], count, paint)))
        for k, (i, s) in enumerate(zip(members, group)):
            sigma = s.softness * float(across[k]) / 2
            fade = None
            if s.dryness > 0 and spans[k] > 1:
                fade = (tuple(pts[k, 0]), tuple(pts[k, -1]), s.opacity * (1 - s.dryness), paint["dry_from"])
            out[i] = Marks(Shape(verbs, bodies[k]), s.colour, s.opacity, sigma if sigma >= MIN_BLUR_PX else 0.0, fade,
                           streaks.get(k, []))
    return out


def _streaks(strokes, pts, widths, nrm, across, count: int, paint: dict) -> list[list[tuple]]:
    """The bristle streaks of strokes of as many nodes (``pts`` (m, n, 2), ``widths`` (m, n),
    unit normals ``nrm``, mean widths ``across`` (m,)): per stroke, (Shape, width px, sRGB
    colour, opacity) per streak."""
    if not strokes:
        return []
    spread, tint, thinnest = paint["bristle_spread"], paint["bristle_shade"], paint["bristle_thinnest"]
    draws = []
    for s in strokes:  # the same streaks for the same stroke, at any size, whatever strokes were left out before it
        rng = random.Random(f"{s.layer} {s.nodes[0, 0]:.5f} {s.nodes[0, 1]:.5f}")
        draws.append([(rng.uniform(-spread, spread), rng.uniform(-tint, tint), rng.uniform(thinnest, 1.0))
                      for _ in range(count)])  # each bristle's offset across the stroke, shade and thickness
    offset, shade, thickness = np.moveaxis(np.array(draws), -1, 0)  # (m, count) each
    lines = pts[:, None] + nrm[:, None] * (offset[:, :, None, None] * widths[:, None, :, None])
    verbs, paths = _smooth(lines)
    points = np.concatenate([lines[:, :, :1], paths], axis=2)
    width = np.maximum(MIN_PX, across[:, None] * (thickness * paint["bristle_width"])).tolist()
    colour = np.clip(np.array([s.colour for s in strokes])[:, None, :] * (1 + shade[:, :, None]), 0.0, 1.0).tolist()
    verbs = "M" + verbs
    return [[(Shape(verbs, line), w, tuple(c), paint["bristle_opacity"] * s.texture * s.opacity)
             for line, w, c in zip(lines_k, width_k, colour_k)]
            for s, lines_k, width_k, colour_k in zip(strokes, points, width, colour)]
