"""The marks of a stroke as geometry, shared by the rasteriser (Skia) and the SVG export,
so that both draw the same shapes: the body's outline, its bristle streaks, its melt and
how its paint runs out.

Paths are lists of commands on pixel coordinates: ``("M", p)``, ``("L", p)``,
``("Q", control, p)`` and ``("A", corner, p, r)``, a quarter circle of radius ``r``
to ``p`` whose tangents meet at ``corner`` (a conic of weight √2/2 in Skia, an arc in SVG).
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


def directions(pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit tangents and unit normals (the tangent turned a quarter towards +y) at the nodes."""
    d = np.empty_like(pts, dtype=np.float64)  # np.gradient's differences, without its overhead per call
    d[0], d[-1] = pts[1] - pts[0], pts[-1] - pts[-2]
    d[1:-1] = (pts[2:] - pts[:-2]) / 2.0
    d /= np.maximum(np.sqrt((d * d).sum(axis=1, keepdims=True)), 1e-9)
    return d, np.stack([-d[:, 1], d[:, 0]], axis=1)


def smooth(pts: np.ndarray) -> list[tuple]:
    """Through ``pts`` (after the first): quadratic segments through the midpoints, the nodes as controls."""
    return smooth_all(pts[None])[0]


def smooth_all(lines: np.ndarray) -> list[list[tuple]]:
    """:func:`smooth` of each of ``lines`` (m, n, 2), polylines of as many points."""
    if lines.shape[1] == 2:
        return [[("L", line[1])] for line in lines.tolist()]
    ends = (lines[:, 1:-1] + lines[:, 2:]) / 2
    ends[:, -1] = lines[:, -1]
    return [[("Q", control, end) for control, end in zip(controls, line_ends)]
            for controls, line_ends in zip(lines[:, 1:-1].tolist(), ends.tolist())]


def outline(pts: np.ndarray, widths: np.ndarray, tangents=None, brush: str = "round", end: float = 1.0) -> list[tuple]:
    """The body's outline: along one side, an end cap past the last node, back along the
    other side, a cap before the first node (``tangents``: :func:`directions` of ``pts``).
    The caps are the ``brush``'s: round (quarter circles), ``flat`` (square, reaching ``end``
    half-widths past the node) or ``filbert`` (an oval reaching ``end`` half-widths)."""
    d, unit = tangents or directions(pts)
    nrm = unit * (widths[:, None] / 2)
    left, right = pts + nrm, pts - nrm
    return ([("M", left[0])] + smooth(left) + _cap(pts[-1], d[-1], nrm[-1], widths[-1] / 2, brush, end)
            + smooth(right[::-1]) + _cap(pts[0], -d[0], -nrm[0], widths[0] / 2, brush, end))


def _cap(node, d, nrm, r, brush, end) -> list[tuple]:
    """From the side at ``node + nrm`` round to the side at ``node - nrm``, reaching along ``d``."""
    reach = d * (end * r)
    if brush == "flat":  # straight across, the corners kept
        return [("L", node + nrm + reach), ("L", node - nrm + reach), ("L", node - nrm)]
    if brush == "filbert":
        return [("Q", node + nrm + reach, node + reach), ("Q", node - nrm + reach, node - nrm)]
    tip = node + d * r
    return [("A", tip + nrm, tip, r), ("A", tip - nrm, node - nrm, r)]


@dataclass(frozen=True)
class Marks:
    """One stroke's marks at an output scale: everything either renderer needs."""

    body: list[tuple]          # outline commands
    colour: tuple              # sRGB 0..1
    opacity: float
    blur: float                # Gaussian sigma of the melted outline, pixels (0: crisp)
    fade: tuple | None         # (start point, end point, end opacity, from): the paint running out
    streaks: list[tuple]       # (commands, width px, sRGB colour, opacity) per bristle streak


def marks(s, scale: float, paint: dict, *, texture: bool = True) -> Marks:
    """The marks of stroke ``s`` (:class:`.model.Stroke`) at ``scale`` pixels per long side,
    with the stroke list's ``paint`` record (bristles, spread, shade, width, opacity, dry_from)."""
    pts = s.nodes * scale
    widths = np.maximum(s.widths * scale, MIN_PX)
    tangents = directions(pts)
    nrm = tangents[1]
    across = float(widths.mean())
    sigma = s.softness * across / 2
    fade = None
    if s.dryness > 0 and float(np.linalg.norm(pts[-1] - pts[0])) > 1:
        fade = (tuple(pts[0]), tuple(pts[-1]), s.opacity * (1 - s.dryness), paint["dry_from"])
    streaks = []
    count = int(paint.get("bristles", 0))
    if texture and s.brush != "highlight" and widths.max() >= paint["streaks_from"] and count and s.texture > 0:
        spread, tint = paint["bristle_spread"], paint["bristle_shade"]
        # the same streaks for the same stroke, at any size, whatever strokes were left out before it
        rng = random.Random(f"{s.layer} {s.nodes[0, 0]:.5f} {s.nodes[0, 1]:.5f}")
        draws = [(rng.uniform(-spread, spread), rng.uniform(-tint, tint), rng.uniform(paint["bristle_thinnest"], 1.0))
                 for _ in range(count)]  # each bristle's offset across the stroke, shade and thickness
        lines = pts + nrm * (np.array([off for off, _, _ in draws])[:, None, None] * widths[:, None])
        alpha = paint["bristle_opacity"] * s.texture * s.opacity
        for (_, shade, thickness), line, path in zip(draws, lines, smooth_all(lines)):
            colour = tuple(min(1.0, max(0.0, float(c) * (1 + shade))) for c in s.colour)
            streaks.append(([("M", line[0].tolist())] + path, max(MIN_PX, across * (thickness * paint["bristle_width"])),
                            colour, alpha))
    end = paint.get(f"{s.brush}_end", 1.0)  # how far a flat or filbert brush's end reaches
    return Marks(outline(pts, widths, tangents, s.brush, end), s.colour, s.opacity, sigma if sigma >= MIN_BLUR_PX else 0.0, fade, streaks)
