"""How a stroke grows: its direction (the facial planes' or the image structure's,
:func:`along_planes`), its path segment by segment until its colour, a found edge or its
value band stops it (:func:`trace`), and the rules that drove it (:func:`rules_at`). Shared
by the layers (:mod:`.planner`) and the drawing (:mod:`.drawing`).
"""
from __future__ import annotations

import numpy as np

from .brush import Brush


def along_planes(orientation: np.ndarray, plane_orientation: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """Stroke directions: the facial planes' where ``weight`` is 1, the image structure's
    where it is 0, blended between as axial directions (angles doubled)."""
    w = np.clip(np.asarray(weight, np.float32), 0, 1)
    c = (1 - w) * np.cos(2 * orientation) + w * np.cos(2 * plane_orientation)
    s = (1 - w) * np.sin(2 * orientation) + w * np.sin(2 * plane_orientation)
    return (0.5 * np.arctan2(s, c)).astype(np.float32)


def jittered_grid(h: int, w: int, step: float, jitter: float, rng) -> tuple[np.ndarray, ...]:
    """The places strokes may start on an ``h`` x ``w`` image: a grid ``step`` pixels apart,
    each point moved by up to ``jitter`` steps (x first, then y, from ``rng``), clamped to
    the image; x, y (floats) and their pixels ix, iy, flattened."""
    ys, xs = np.mgrid[step / 2:h:step, step / 2:w:step]
    xs = (xs + rng.uniform(-jitter, jitter, xs.shape) * step).clip(0, w - 1).ravel()
    ys = (ys + rng.uniform(-jitter, jitter, ys.shape) * step).clip(0, h - 1).ravel()
    return xs, ys, xs.astype(int), ys.astype(int)


def draws(rng, n: int) -> np.ndarray:
    """The random numbers of ``n`` candidate strokes, one row each (its place in the painting
    order, whether it opposes, by how much, which way it pulls), drawn before any is
    chosen: leaving one stroke out changes no other stroke's draws, so a small change to
    the knowledge changes the painting where it applies, not everywhere after it."""
    out = rng.random((n, 4))
    out[:, 2] = rng.standard_normal(n)
    return out


def trace(xs, ys, r, target, guide, orient, edge, hardness, bands, ann, b: Brush, drawn: np.ndarray):
    """Grow all strokes of a layer together, one segment of one radius at a time; a stroke
    stops where ``guide`` (the photo seen sharper) no longer matches its colour — the more
    tolerantly the more lost the edge there —, at a found edge (one that started on it runs
    along it, ``edges.along_found``), or where its level's mass
    (dark, middle, light: ``bands``) changes, at the next node or on the way to it: light and
    shadow do not borrow values. ``drawn``: each stroke's row of :func:`draws`.
    Returns the paths, their node counts and which strokes grew at all (the others are dabs,
    a second node ``brush.dab`` radii along their direction, or back, inside their mass)."""
    h, w = orient.shape
    n = xs.size
    ix, iy = xs.astype(int), ys.astype(int)
    segs = 1 + np.round(ann["stroke_length"][iy, ix] * (b.segments - 1)).astype(int)
    paths = np.zeros((n, b.segments + 1, 2), np.float32)
    paths[:, 0, 0], paths[:, 0, 1] = xs, ys
    start = target[iy, ix]
    theta = orient[iy, ix].astype(np.float64)
    across = drawn[:, 1] < ann["opposing_strokes"][iy, ix]
    theta = theta + across * (np.pi / 2 + b.opposing_jitter * drawn[:, 2])
    sign = np.where(drawn[:, 3] < b.pull_back, -1.0, 1.0)  # against the structure's direction, or with it
    d = np.stack([np.cos(theta), np.sin(theta)], axis=1) * sign[:, None]
    alive = np.ones(n, bool)
    count = np.ones(n, int)
    # one that starts on a found edge may run along it (it draws the edge); the others stop against it
    on_found = found_edges(hardness[iy, ix], edge[iy, ix], b) & b.along_found
    p = paths[:, 0].astype(np.float64)
    for k in range(1, b.segments + 1):
        q = p + d * r
        inside = (q[:, 0] >= 0) & (q[:, 0] <= w - 1) & (q[:, 1] >= 0) & (q[:, 1] <= h - 1)
        qi = _pixels(q, w, h)
        hard = hardness[qi[:, 1], qi[:, 0]]
        tolerance = b.stop_delta_e + b.lost_reach * (1 - hard)
        colour_ok = np.linalg.norm(guide[qi[:, 1], qi[:, 0]] - start, axis=1) < tolerance
        found = found_edges(hard, edge[qi[:, 1], qi[:, 0]], b)
        mid = _pixels(p + d * (r / 2), w, h)  # nor through an island on the way
        same_band = (bands[qi[:, 1], qi[:, 0]] == bands[iy, ix]) & (bands[mid[:, 1], mid[:, 0]] == bands[iy, ix])
        go = alive & inside & colour_ok & same_band & ~(found & ~on_found) & (k <= segs)
        paths[go, k] = q[go]
        count[go] += 1
        alive = go
        if not alive.any():
            break
        th = orient[qi[:, 1], qi[:, 0]].astype(np.float64) + across * np.pi / 2
        nd = np.stack([np.cos(th), np.sin(th)], axis=1)
        flip = (nd * d).sum(axis=1) < 0
        nd[flip] *= -1
        m = b.curvature_memory
        d = np.where(alive[:, None], m * d + (1 - m) * nd, d)  # curves gently: some memory of the direction
        d /= np.linalg.norm(d, axis=1, keepdims=True)
        p = np.where(alive[:, None], q, p)
    grew = count > 1
    # a dab: a short second node forwards, else backwards, else a quarter as far, inside its mass
    dabs = np.flatnonzero(~grew)
    start, step = paths[dabs, 0].astype(np.float64), d[dabs] * r * b.dab
    ahead, behind = start + step, start - step
    own = bands[iy[dabs], ix[dabs]]
    stays = [(bands[e[:, 1], e[:, 0]] == own)[:, None] for e in (_pixels(ahead, w, h), _pixels(behind, w, h))]
    paths[dabs, 1] = np.where(stays[0], ahead, np.where(stays[1], behind, start + step / 4)).astype(np.float32)
    count[dabs] = 2
    return paths, count, grew


def found_edges(hardness: np.ndarray, edge: np.ndarray, b: Brush) -> np.ndarray:
    """Where an edge is found: hard enough (``edges.found_hardness``) on a strong enough photo
    edge (``edges.found_strength``)."""
    return (hardness > b.found_hardness) & (edge > b.found_strength)


def _pixels(points: np.ndarray, w: int, h: int) -> np.ndarray:
    """The pixel (x, y) of each point, clamped to a ``w`` x ``h`` image."""
    return np.clip(points, 0, [w - 1, h - 1]).astype(int)


def rules_at(drivers, y, x) -> list[str]:
    out = []
    for _, (index, ids) in drivers.items():
        i = int(index[y, x])
        if i >= 0 and ids[i] not in out:
            out.append(ids[i])
    return out
