"""From annotations and percepts to a stroke list, coarse to fine. A pure function of its
inputs and a seed.

Layers go from a large brush to a small one (radius halving each layer). The first layer
covers the canvas: background strokes first, then the figure's gross masses one by one,
shadow to light; each finer layer adds strokes only where the
``detail`` annotation admits that brush size *and* the canvas painted so far (rendered at
half size) differs from the photo seen at that brush size (Hertzmann's criterion). A stroke starts at a jittered grid point,
follows the facial planes on the face (``plane_orientation``, weighted by ``face_plane``) and
the ``orientation`` of the image structure elsewhere (turned across it for a share of
``opposing_strokes``), grows up to a length set by ``stroke_length``, and stops where its
colour no longer matches or where it meets a found edge (high ``edge_hardness`` on a
strong edge); it may run across a lost one. It starts with ``start_pressure`` and thins
out by ``lift_off`` where it ends. Its colour is the photo's at that brush size with the
value of ``painted_value``, the chroma scaled by ``chroma_scale`` (greying towards the
complement) and raised in the core by ``core_emphasis``, the hue pushed along the
warm-cool axis by ``temperature``, and the background subdued by
``background_treatment`` (see :func:`target_colours`); then, value
first, its hue and chroma move towards the nearest colour of its mass's palette (the plan's,
decided before painting), the less the farther that colour is. Highlights come last, few and small.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import cv2
import numpy as np

from kbpaint.engine.annotations import Annotations
from kbpaint.engine.colour import WARM_AXIS

from .model import Stroke, StrokeList
from .raster import render

#: The annotations whose dominating rules a stroke records: its value, colour, size and edges.
DRIVEN = ("value_scale", "temperature", "chroma_scale", "detail", "stroke_length", "edge_hardness")


@dataclass
class BrushPlan:
    largest: float = 0.045      # radius of the first layer's brush, fraction of the long side
    layers: int = 4
    max_segments: int = 8       # a stroke of stroke_length 1 has this many segments of one radius each
    stop_delta_e: float = 14.0  # a stroke stops when the colour under it differs this much (CIELAB)
    detail_delta_e: float = 8.0  # a finer layer paints where the canvas so far differs this much from the photo
    temperature_shift: float = 9.0  # CIELAB units along the warm axis at temperature +-1
    palette_pull: float = 0.5   # how far a stroke's hue and chroma move to its mass's palette colour
    ground: tuple[float, float, float] = (0.93, 0.90, 0.84)  # a primed, warm off-white canvas
    core_chroma: float = 0.35   # chroma raised by this share at core_emphasis 1
    recession: float = 0.7      # how far background_treatment 1 moves the colour to the broad, greyed one
    follow_planes: bool = True  # on the face, strokes follow its planes rather than the image structure
    borrowing: float = 0.5      # how far borrowed_colour 1 moves a shadow's a*, b* to the clothing's


def _lab(rgb):
    return cv2.cvtColor(np.ascontiguousarray(rgb, np.float32), cv2.COLOR_RGB2Lab)


def _rgb(lab):
    return np.clip(cv2.cvtColor(np.ascontiguousarray(lab, np.float32), cv2.COLOR_Lab2RGB), 0, 1)


def target_colours(rgb: np.ndarray, ann: Mapping[str, np.ndarray], sigma: float, plan: BrushPlan,
                   borrow: np.ndarray | None = None, broad: np.ndarray | None = None) -> np.ndarray:
    """The colours to paint at one brush size: the photo seen at that size, adjusted by the annotations.

    Value: ``painted_value`` seen at that size.
    Chroma: times ``chroma_scale``, raised in the core by ``core_emphasis``; hue pushed along
    the warm-cool axis by ``temperature``. ``background_treatment`` then moves the colour
    towards ``broad`` (:func:`broad_colours`, computed here when not given): the background
    recedes.
    ``borrowed_colour`` moves a* and b* towards ``borrow`` (the clothing's colour, else the
    background's): shadows on planes turning down.
    """
    s = max(0.5, sigma)
    lab = _lab(cv2.GaussianBlur(rgb, (0, 0), s))
    lab[..., 0] = cv2.GaussianBlur(np.ascontiguousarray(ann["painted_value"], np.float32), (0, 0), s) * 100
    chroma = np.asarray(ann["chroma_scale"]) * (1 + plan.core_chroma * np.asarray(ann["core_emphasis"]))
    ab = lab[..., 1:] * chroma[..., None]
    ab += plan.temperature_shift * np.asarray(ann["temperature"])[..., None] * WARM_AXIS
    if borrow is not None:
        t = plan.borrowing * np.asarray(ann["borrowed_colour"], np.float32)[..., None]
        ab = (1 - t) * ab + t * borrow
    lab[..., 1:] = ab
    t = plan.recession * np.asarray(ann["background_treatment"], np.float32)[..., None]
    lab = (1 - t) * lab + t * (broad_colours(rgb, plan) if broad is None else broad)
    return lab


def broad_colours(rgb: np.ndarray, plan: BrushPlan) -> np.ndarray:
    """The photo seen at the largest brush, its chroma reduced: what a receding background
    merges into (CIELAB)."""
    broad = _lab(cv2.GaussianBlur(rgb, (0, 0), max(0.5, plan.largest * max(rgb.shape[:2]) / 2)))
    broad[..., 1:] *= 0.6
    return broad


def along_planes(orientation: np.ndarray, plane_orientation: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """Stroke directions: the facial planes' where ``weight`` is 1, the image structure's
    where it is 0, blended between as axial directions (angles doubled)."""
    w = np.clip(np.asarray(weight, np.float32), 0, 1)
    c = (1 - w) * np.cos(2 * orientation) + w * np.cos(2 * plane_orientation)
    s = (1 - w) * np.sin(2 * orientation) + w * np.sin(2 * plane_orientation)
    return (0.5 * np.arctan2(s, c)).astype(np.float32)


def palette_colour(lab: np.ndarray, choices: np.ndarray, pull: float) -> tuple[np.ndarray, int]:
    """A stroke's colour from a palette, value first: among the palette colours within 15 L* of
    the wanted value (else all), the one nearest in hue and chroma; the stroke keeps its value
    and moves towards that colour's a*, b* by ``pull`` times exp(-(distance / 25)^2), so that a
    palette colour far from what the photo shows (a purple for a grey) barely pulls.
    Returns the colour and its index."""
    if len(choices) == 0:
        return lab, -1
    near = np.abs(choices[:, 0] - lab[0]) <= 15
    pool = np.flatnonzero(near) if near.any() else np.arange(len(choices))
    dist = np.linalg.norm(choices[pool, 1:] - lab[1:], axis=1)
    k = int(pool[np.argmin(dist)])
    w = pull * float(np.exp(-(dist.min() / 25.0) ** 2))
    out = lab.copy()
    out[1:] = (1 - w) * lab[1:] + w * choices[k, 1:]
    return out, k


def plan_strokes(annotations: Annotations, *, seed: int = 0, plan: BrushPlan | None = None,
                 progress=None) -> StrokeList:
    """The stroke list for an annotated photo (:class:`~kbpaint.engine.annotations.Annotations`:
    the working-size photo, the percepts the renderer reads, every annotation, the plan's
    palettes and which rules dominated each annotation).

    Each stroke records the index of its colour in the overall palette and the rules
    that dominated its :data:`DRIVEN` annotations where it starts; its hue and chroma
    are drawn from its gross mass's palette.
    """
    plan = plan or BrushPlan()
    rng = np.random.default_rng(seed)
    rgb, percepts = annotations.rgb, annotations.percepts
    h, w = rgb.shape[:2]
    long = max(h, w)
    shape = (h, w)
    ann = {k: np.broadcast_to(np.asarray(v, np.float32), shape) for k, v in annotations.values.items()}
    drivers = {k: annotations.dominant[k] for k in DRIVEN if k in annotations.dominant}
    orient = percepts["orientation"]
    borrow = None if annotations.borrow is None else np.asarray(annotations.borrow, np.float32)
    broad = broad_colours(rgb, plan)
    if plan.follow_planes and "plane_orientation" in percepts and "face_plane" in percepts:
        orient = along_planes(orient, percepts["plane_orientation"], percepts["face_plane"])
    edge = percepts["edge_strength"]
    background = percepts.get("background", np.zeros(shape, np.float32))
    detail, length, opposing = ann["detail"], ann["stroke_length"], ann["opposing_strokes"]
    hardness, start_pressure, lift_off = ann["edge_hardness"], ann["start_pressure"], ann["lift_off"]
    pal_lab = _palette_lab(annotations.palettes.get("overall"))
    mass_lab = {m: _palette_lab(annotations.palettes.get(name)) for m, name in enumerate(("shadow", "halftone", "light"))}
    gross = percepts.get("gross_tone")
    masses = gross if gross is not None else np.zeros(shape, np.float32)

    strokes: list[Stroke] = []
    for layer in range(plan.layers):
        r = max(1.5, plan.largest * long / 2 ** layer)
        target = target_colours(rgb, ann, r / 2, plan, borrow, broad)
        step = max(1.0, 0.9 * r)
        ys, xs = np.mgrid[step / 2:h:step, step / 2:w:step]
        xs = (xs + rng.uniform(-0.5, 0.5, xs.shape) * step).clip(0, w - 1).ravel()
        ys = (ys + rng.uniform(-0.5, 0.5, ys.shape) * step).clip(0, h - 1).ravel()
        ix, iy = xs.astype(int), ys.astype(int)
        if layer == 0:
            keep = np.ones(xs.size, bool)
        else:
            need = 0.75 * layer / (plan.layers - 1) - 0.1
            half = max(16, long // 2)
            canvas = render(StrokeList(w, h, plan.ground, strokes), half, texture=False)[..., :3].astype(np.float32) / 255
            painted = _lab(canvas)
            py = np.minimum((iy * painted.shape[0]) // h, painted.shape[0] - 1)
            px = np.minimum((ix * painted.shape[1]) // w, painted.shape[1] - 1)
            differs = np.linalg.norm(target[iy, ix] - painted[py, px], axis=1) > plan.detail_delta_e
            keep = (detail[iy, ix] >= need) & differs
        xs, ys = xs[keep], ys[keep]
        if xs.size == 0:
            continue
        order = rng.permutation(xs.size)
        if layer == 0:  # the background first, then the figure mass by mass, dark to light
            iy0, ix0 = ys[order].astype(int), xs[order].astype(int)
            key = (background[iy0, ix0] < 0.5).astype(int) * 3 + masses[iy0, ix0].astype(int)
            order = order[np.argsort(key, kind="stable")]
        xs, ys = xs[order], ys[order]
        # strokes stop against the photo seen sharper than the brush: its edges are not yet smeared
        guide = target_colours(rgb, ann, r / 6, plan, borrow, broad)
        paths, alive_len = _trace(xs, ys, r, target, guide, orient, edge, hardness, length, opposing, plan, rng)
        for k in range(xs.size):
            n = alive_len[k]
            pts = paths[k, :n]
            sx, sy = int(pts[0, 0]), int(pts[0, 1])
            ex, ey = int(np.clip(pts[-1, 0], 0, w - 1)), int(np.clip(pts[-1, 1], 0, h - 1))
            p0 = float(start_pressure[sy, sx])
            p1 = 0.85 - 0.65 * float(lift_off[ey, ex])
            t = np.linspace(0, 1, n)
            press = (0.55 + 0.45 * p0) * (1 - t) + p1 * t
            widths = 2 * r * (0.55 + 0.45 * press) / long
            lab = target[sy, sx]
            if gross is not None and mass_lab:
                lab, _ = palette_colour(lab, mass_lab.get(int(gross[sy, sx]), pal_lab), plan.palette_pull)
            colour = tuple(float(c) for c in _rgb(lab.reshape(1, 1, 3)).ravel())
            idx = int(np.argmin(np.linalg.norm(pal_lab - lab, axis=1))) if len(pal_lab) else -1
            opacity = 0.78 if background[sy, sx] > 0.5 else 0.9
            rules = _rules_at(drivers, sy, sx) if drivers else []
            strokes.append(Stroke(len(strokes), layer, len(strokes), "flat" if layer < 2 else "round",
                                  pts / long, widths, press, colour, idx, opacity, rules))
        if progress:
            progress(layer, plan.layers, xs.size)
    strokes += _highlights(rgb, ann, plan, long, len(strokes), drivers, rng, broad)
    return StrokeList(w, h, plan.ground, strokes, {"seed": seed, "layers": plan.layers})


def _palette_lab(colours) -> np.ndarray:
    pal = np.asarray(list(colours or []), np.float32).reshape(-1, 3)
    return _lab(pal.reshape(-1, 1, 3)).reshape(-1, 3) if len(pal) else np.zeros((0, 3), np.float32)


def _trace(xs, ys, r, target, guide, orient, edge, hardness, length, opposing, plan, rng):
    """Grow all strokes of a layer together, one segment of one radius at a time; a stroke
    stops where ``guide`` (the photo seen sharper) no longer matches its colour, or at a found edge."""
    h, w = orient.shape
    n = xs.size
    segs = 1 + np.round(length[ys.astype(int), xs.astype(int)] * (plan.max_segments - 1)).astype(int)
    paths = np.zeros((n, plan.max_segments + 1, 2), np.float32)
    paths[:, 0, 0], paths[:, 0, 1] = xs, ys
    start = target[ys.astype(int), xs.astype(int)]
    theta = orient[ys.astype(int), xs.astype(int)].astype(np.float64)
    across = rng.random(n) < opposing[ys.astype(int), xs.astype(int)]
    theta = theta + across * (np.pi / 2 + rng.normal(0, 0.2, n))
    sign = np.where(rng.random(n) < 0.5, -1.0, 1.0)
    d = np.stack([np.cos(theta), np.sin(theta)], axis=1) * sign[:, None]
    alive = np.ones(n, bool)
    count = np.ones(n, int)
    p = paths[:, 0].astype(np.float64)
    for k in range(1, plan.max_segments + 1):
        q = p + d * r
        inside = (q[:, 0] >= 0) & (q[:, 0] <= w - 1) & (q[:, 1] >= 0) & (q[:, 1] <= h - 1)
        qi = np.clip(q, 0, [w - 1, h - 1]).astype(int)
        colour_ok = np.linalg.norm(guide[qi[:, 1], qi[:, 0]] - start, axis=1) < plan.stop_delta_e
        found = (hardness[qi[:, 1], qi[:, 0]] > 0.6) & (edge[qi[:, 1], qi[:, 0]] > 0.3)
        go = alive & inside & colour_ok & ~found & (k <= segs)
        paths[go, k] = q[go]
        count[go] += 1
        alive = go
        if not alive.any():
            break
        th = orient[qi[:, 1], qi[:, 0]].astype(np.float64) + across * np.pi / 2
        nd = np.stack([np.cos(th), np.sin(th)], axis=1)
        flip = (nd * d).sum(axis=1) < 0
        nd[flip] *= -1
        d = np.where(alive[:, None], 0.6 * d + 0.4 * nd, d)  # curves gently: some memory of the direction
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        p = np.where(alive[:, None], q, p)
    for k in np.flatnonzero(count == 1):  # a dab: give it a short second node along its direction
        paths[k, 1] = paths[k, 0] + (d[k] * r * 0.5).astype(np.float32)
        count[k] = 2
    return paths, count


def _rules_at(drivers, y, x) -> list[str]:
    out = []
    for _, (index, ids) in drivers.items():
        i = int(index[y, x])
        if i >= 0 and ids[i] not in out:
            out.append(ids[i])
    return out


def _highlights(rgb, ann, plan: BrushPlan, long, first_id, drivers, rng, broad) -> list[Stroke]:
    hl = ann.get("highlight")
    if hl is None:
        return []
    h, w = hl.shape
    r = max(1.0, plan.largest * long / 2 ** plan.layers)
    k = max(3, int(2 * r) | 1)
    peaks = (hl > 0.55) & (hl >= cv2.dilate(np.ascontiguousarray(hl), np.ones((k, k), np.uint8)))
    ys, xs = np.nonzero(peaks)
    if len(xs) > 200:  # sparse: the strongest few
        top = np.argsort(-hl[ys, xs], kind="stable")[:200]
        ys, xs = ys[top], xs[top]
    target = target_colours(rgb, ann, 0.5, plan, broad=broad)
    out = []
    for y, x in zip(ys, xs):
        lab = target[y, x].copy()
        lab[0] = min(100.0, lab[0] + 6)
        colour = tuple(float(c) for c in _rgb(lab.reshape(1, 1, 3)).ravel())
        a = rng.uniform(0, np.pi)
        d = np.array([np.cos(a), np.sin(a)]) * r * 0.6
        nodes = np.array([[x - d[0], y - d[1]], [x + d[0], y + d[1]]], np.float32) / long
        out.append(Stroke(first_id + len(out), plan.layers, first_id + len(out), "highlight", nodes,
                          np.array([1.2 * r, 0.6 * r]) / long, np.array([0.9, 0.3]), colour, -1, 0.95,
                          _rules_at(drivers, y, x) if drivers else []))
    return out
