"""From annotations to a stroke list, coarse to fine. A pure function of the annotations
(:class:`~kbpaint.engine.annotations.Annotations`) and a seed; every painterly choice is
a knowledge parameter (:mod:`.brush`, knowledge/brush.yaml).

Layers go from a large brush to a small one. The first layer covers the canvas:
background strokes first, then the figure's gross masses one by one, shadow to light;
each finer layer adds strokes only where the ``detail`` annotation admits that brush
size *and* the canvas painted so far (rendered at half size) differs from the photo seen
at that brush size (Hertzmann's criterion). A stroke starts at a jittered grid point,
follows the facial planes on the face (``plane_orientation``, weighted by ``face_plane``)
and the ``orientation`` of the image structure elsewhere (turned across it for a share
of ``opposing_strokes``), grows up to a length set by ``stroke_length``, and stops where
its colour no longer matches or where it meets a found edge (high ``edge_hardness`` on a
strong edge). Lost and found edges show in the marks: on a lost edge a stroke tolerates
more colour difference (it crosses the edge), its outline is melted (``softness``) and,
lifting off, it runs dry; on a found edge it stops, crisp, pressed. It starts with
``start_pressure`` and thins out by ``lift_off`` where it ends. Its colour is the photo's
at that brush size with the value of ``painted_value``, the chroma scaled by
``chroma_scale`` and raised in the core by ``core_emphasis``, the hue pushed along the
warm-cool axis by ``temperature``, the background subdued by ``background_treatment``
(see :func:`target_colours`); then, value first, its hue and chroma move towards the
nearest colour of its mass's palette (the plan's, decided before painting), the less the
farther that colour is. Highlights come last, few and small.
"""
from __future__ import annotations

from typing import Mapping

import cv2
import numpy as np

from kbpaint.engine.annotations import Annotations
from kbpaint.engine.colour import WARM_AXIS

from .brush import Brush
from .model import Stroke, StrokeList
from .raster import Canvas

#: The annotations whose dominating rules a stroke records: its value, colour, size and edges.
DRIVEN = ("value_scale", "temperature", "chroma_scale", "detail", "stroke_length", "edge_hardness")
MASSES = ("shadow", "halftone", "light")


def _lab(rgb):
    return cv2.cvtColor(np.ascontiguousarray(rgb, np.float32), cv2.COLOR_RGB2Lab)


def in_gamut(lab: np.ndarray) -> tuple[float, float, float]:
    """The sRGB colour of CIELAB ``lab`` with its value and hue kept: a colour outside sRGB
    (a dark, vivid orange, say) loses chroma until it fits, the way a painter greys a
    colour to darken it, rather than having its channels clipped, which would change its value."""
    lab = np.asarray(lab, np.float32).reshape(1, 1, 3)
    lo, hi = 0.0, 1.0
    full = cv2.cvtColor(lab, cv2.COLOR_Lab2RGB)
    if full.min() >= 0 and full.max() <= 1:
        return tuple(float(c) for c in full.ravel())
    for _ in range(12):  # bisection on the chroma's share
        mid = (lo + hi) / 2
        rgb = cv2.cvtColor(lab * np.array([1, mid, mid], np.float32), cv2.COLOR_Lab2RGB)
        lo, hi = (mid, hi) if rgb.min() >= -1e-4 and rgb.max() <= 1 + 1e-4 else (lo, mid)
    rgb = cv2.cvtColor(lab * np.array([1, lo, lo], np.float32), cv2.COLOR_Lab2RGB)
    return tuple(float(c) for c in np.clip(rgb, 0, 1).ravel())


def target_colours(rgb: np.ndarray, ann: Mapping[str, np.ndarray], sigma: float, b: Brush,
                   borrow: np.ndarray | None, broad: np.ndarray) -> np.ndarray:
    """The colours to paint at one brush size: the photo seen at that size, adjusted by the annotations.

    Value: ``painted_value`` seen at that size. Chroma: times ``chroma_scale``, raised
    in the core by ``core_emphasis`` (``colour.core_chroma``), at most ``colour.most_chroma``
    times the photo's; hue pushed along the
    warm-cool axis by ``temperature`` (``colour.temperature_shift``). ``borrowed_colour``
    moves a* and b* towards ``borrow`` (the clothing's colour, else the background's) by
    ``colour.borrowing``: shadows on planes turning down. ``background_treatment`` then
    moves the hue and chroma towards ``broad`` (:func:`broad_colours`) by
    ``background.merge``: the background recedes, in the value the plan gave it.
    """
    s = max(0.5, sigma)
    lab = _lab(cv2.GaussianBlur(rgb, (0, 0), s))
    lab[..., 0] = cv2.GaussianBlur(np.ascontiguousarray(ann["painted_value"], np.float32), (0, 0), s) * 100
    chroma = np.minimum(np.asarray(ann["chroma_scale"]) * (1 + b.core_chroma * np.asarray(ann["core_emphasis"])),
                        b.most_chroma)
    ab = lab[..., 1:] * chroma[..., None]
    ab += b.temperature_shift * np.asarray(ann["temperature"])[..., None] * WARM_AXIS
    if borrow is not None:
        t = b.borrowing * np.asarray(ann["borrowed_colour"], np.float32)[..., None]
        ab = (1 - t) * ab + t * borrow
    lab[..., 1:] = ab
    t = b.merge * np.asarray(ann["background_treatment"], np.float32)[..., None]
    lab[..., 1:] = (1 - t) * lab[..., 1:] + t * broad
    return lab


def broad_colours(rgb: np.ndarray, b: Brush) -> np.ndarray:
    """The hue and chroma (CIELAB a*, b*) of the photo seen at ``background.merge_sees`` radii of
    the largest brush, the chroma reduced to ``background.broad_chroma``: what a receding background merges into. Its
    value stays the plan's: the background greys and simplifies, the one dominant value holds."""
    s = max(0.5, b.radius(0, max(rgb.shape[:2])) * b.merge_sees)
    return _lab(cv2.GaussianBlur(rgb, (0, 0), s))[..., 1:] * b.broad_chroma


def along_planes(orientation: np.ndarray, plane_orientation: np.ndarray, weight: np.ndarray) -> np.ndarray:
    """Stroke directions: the facial planes' where ``weight`` is 1, the image structure's
    where it is 0, blended between as axial directions (angles doubled)."""
    w = np.clip(np.asarray(weight, np.float32), 0, 1)
    c = (1 - w) * np.cos(2 * orientation) + w * np.cos(2 * plane_orientation)
    s = (1 - w) * np.sin(2 * orientation) + w * np.sin(2 * plane_orientation)
    return (0.5 * np.arctan2(s, c)).astype(np.float32)


def palette_colour(lab: np.ndarray, choices: np.ndarray, pull: float, window: float,
                   reach: float) -> tuple[np.ndarray, int]:
    """A stroke's colour from a palette, value first: among the palette colours within
    ``window`` L* of the wanted value (else all), the one nearest in hue and chroma; the
    stroke keeps its value and moves towards that colour's a*, b* by ``pull`` times
    exp(-(distance / reach)^2), so that a palette colour far from what the photo shows (a
    purple for a grey) barely pulls. Returns the colour and its index."""
    if len(choices) == 0:
        return lab, -1
    near = np.abs(choices[:, 0] - lab[0]) <= window
    pool = np.flatnonzero(near) if near.any() else np.arange(len(choices))
    dist = np.linalg.norm(choices[pool, 1:] - lab[1:], axis=1)
    k = int(pool[np.argmin(dist)])
    w = pull * float(np.exp(-(dist.min() / reach) ** 2))
    out = lab.copy()
    out[1:] = (1 - w) * lab[1:] + w * choices[k, 1:]
    return out, k


def plan_strokes(annotations: Annotations, *, seed: int = 0, brush: Brush | None = None,
                 progress=None) -> StrokeList:
    """The stroke list for an annotated photo (:class:`~kbpaint.engine.annotations.Annotations`:
    the working-size photo, the percepts the renderer reads, every annotation, the plan's
    palettes, which rules dominated each annotation and the knowledge's parameters, from
    which :class:`.brush.Brush` is read unless ``brush`` is given).

    Each stroke records the index of its colour in the overall palette and the rules
    that dominated its :data:`DRIVEN` annotations where it starts; its hue and chroma
    are drawn from its gross mass's palette.
    """
    b = brush or Brush.from_parameters(annotations.parameters)
    rng = np.random.default_rng(seed)
    rgb, percepts = annotations.rgb, annotations.percepts
    h, w = rgb.shape[:2]
    long = max(h, w)
    shape = (h, w)
    ann = {k: np.broadcast_to(np.asarray(v, np.float32), shape) for k, v in annotations.values.items()}
    drivers = {k: annotations.dominant[k] for k in DRIVEN if k in annotations.dominant}
    orient = percepts["orientation"]
    borrow = None if annotations.borrow is None else np.asarray(annotations.borrow, np.float32)
    broad = broad_colours(rgb, b)
    if b.follow_planes and "plane_orientation" in percepts and "face_plane" in percepts:
        orient = along_planes(orient, percepts["plane_orientation"], percepts["face_plane"])
    edge = percepts["edge_strength"]
    background = percepts.get("background", np.zeros(shape, np.float32))
    detail, hardness, lift_off = ann["detail"], ann["edge_hardness"], ann["lift_off"]
    value = np.asarray(ann["painted_value"], np.float32) * 100
    plan = annotations.meta.get("value_plan", {})
    cuts, steps = plan.get("cuts"), np.asarray(plan.get("steps", []), np.float32) * 100
    pal_lab = _palette_lab(annotations.palettes.get("overall"))
    mass_lab = {m: _palette_lab(annotations.palettes.get(name)) for m, name in enumerate(MASSES)}
    gross = percepts.get("gross_tone")
    masses = gross if gross is not None else np.zeros(shape, np.float32)

    strokes: list[Stroke] = []
    view = Canvas(StrokeList(w, h, b.ground, [], paint=b.marks()), max(16, long // 2), texture=False)  # so far
    for layer in range(b.layers):
        r = b.radius(layer, long)
        target = target_colours(rgb, ann, r * b.sees, b, borrow, broad)
        # the value plan's masses, islands smaller than this brush merged: strokes stay in them and fit them
        bands = _masses(ann["painted_value"], cuts, r, b.mass_merge) if cuts else np.zeros(shape, np.uint8)
        reach = [np.minimum(cv2.distanceTransform((bands == k).astype(np.uint8), cv2.DIST_L2, 3), long) for k in range(3)]
        # and no wider than its distance to a found edge: it is laid against the edge, not across it
        found = (hardness > b.found_hardness) & (edge > b.found_strength)
        to_found = cv2.distanceTransform((~found).astype(np.uint8), cv2.DIST_L2, 3) if found.any() else None
        step = max(1.0, b.spacing * r)
        ys, xs = np.mgrid[step / 2:h:step, step / 2:w:step]
        xs = (xs + rng.uniform(-b.jitter, b.jitter, xs.shape) * step).clip(0, w - 1).ravel()
        ys = (ys + rng.uniform(-b.jitter, b.jitter, ys.shape) * step).clip(0, h - 1).ravel()
        ix, iy = xs.astype(int), ys.astype(int)
        laying = np.zeros(xs.size, bool)  # strokes that lay in a mass rather than add detail
        if layer == 0:
            keep = np.ones(xs.size, bool)
        else:
            view.add(strokes[view.count:])
            canvas = view.image()[..., :3].astype(np.float32) / 255
            painted = _lab(canvas)
            py = np.minimum((iy * painted.shape[0]) // h, painted.shape[0] - 1)
            px = np.minimum((ix * painted.shape[1]) // w, painted.shape[1] - 1)
            differs = np.linalg.norm(target[iy, ix] - painted[py, px], axis=1) > b.repaint_delta_e
            keep = (detail[iy, ix] >= b.admits(layer)) & differs
            if cuts and layer <= b.cut_in:  # a mass this brush can hold, still in another mass's value: lay it in
                laying = ((np.digitize(painted[py, px, 0] / 100, cuts) != bands[iy, ix])
                          & (np.abs(painted[py, px, 0] - value[iy, ix]) > b.repaint_delta_e) & ~keep)
                keep |= laying
        xs, ys, laying = xs[keep], ys[keep], laying[keep]
        if xs.size == 0:
            continue
        order = rng.permutation(xs.size)
        if layer == 0:  # the background first, then the figure mass by mass
            iy0, ix0 = ys[order].astype(int), xs[order].astype(int)
            mass = masses[iy0, ix0].astype(int)
            key = (background[iy0, ix0] < 0.5).astype(int) * 3 + (mass if b.shadow_first else 2 - mass)
            order = order[np.argsort(key, kind="stable")]
        xs, ys, laying = xs[order], ys[order], laying[order]
        # strokes stop against the photo seen sharper than the brush: its edges are not yet smeared
        guide = target_colours(rgb, ann, r * b.stops_at, b, borrow, broad)
        paths, alive_len, grew = trace(xs, ys, r, target, guide, orient, edge, hardness, bands, ann, b, rng)
        for k in range(xs.size):
            if layer and not grew[k] and detail[int(ys[k]), int(xs[k])] < b.admits(b.layers - 1):
                continue  # a dab is a drawn accent (a catchlight, a nostril) or nothing: no confetti on the planes
            n = alive_len[k]
            pts = paths[k, :n]
            sx, sy = int(pts[0, 0]), int(pts[0, 1])
            ex, ey = int(np.clip(pts[-1, 0], 0, w - 1)), int(np.clip(pts[-1, 1], 0, h - 1))
            lift = float(lift_off[ey, ex])
            p0 = float(ann["start_pressure"][sy, sx])
            p1 = b.end_pressure - b.lift_depth * lift
            t = np.linspace(0, 1, n)
            press = (b.start_floor + (1 - b.start_floor) * p0) * (1 - t) + p1 * t
            widths = 2 * r * (b.width_floor + (1 - b.width_floor) * press)
            # the brush fits the value mass it paints: no wider than the band is around each node
            pi = np.clip(pts.astype(int), 0, [w - 1, h - 1])
            room = reach[bands[sy, sx]][pi[:, 1], pi[:, 0]] + b.band_overlap * r
            if to_found is not None:
                room = np.minimum(room, to_found[pi[:, 1], pi[:, 0]] + b.found_overlap * r)
            widths = np.maximum(np.minimum(widths, 2 * room), 2 * b.radius(b.layers - 1, long)) / long
            lab = target[sy, sx].copy()
            if len(steps):  # a value first: the step of the value plan nearest to what this brush sees, in its band
                own = steps[3 * bands[sy, sx]:3 * bands[sy, sx] + 3]
                lab[0] = own[np.argmin(np.abs(own - lab[0]))]
            if gross is not None:
                lab, _ = palette_colour(lab, mass_lab.get(int(gross[sy, sx]), pal_lab), b.palette_pull,
                                        b.palette_window, b.palette_reach)
            colour = in_gamut(lab)
            idx = int(np.argmin(np.linalg.norm(pal_lab - lab, axis=1))) if len(pal_lab) else -1
            opacity = b.background_opacity if background[sy, sx] > 0.5 else b.opacity
            soft = 1 - float(hardness[pi[:, 1], pi[:, 0]].min())  # its edges melt as much as its softest node asks
            rules = rules_at(drivers, sy, sx)
            # the bristle marks show where detail is asked for; a receding background is calm
            texture = ((b.texture_floor + (1 - b.texture_floor) * float(np.clip(detail[sy, sx], 0, 1)))
                       * (1 - b.texture_loss * float(ann["background_treatment"][sy, sx])))
            strokes.append(Stroke(len(strokes), layer, len(strokes), b.shape(layer),
                                  pts / long, widths, press, colour, idx, opacity, rules,
                                  softness=(b.melt * soft + b.background_melt * float(ann["background_treatment"][sy, sx])
                                            + b.cut_in_melt * laying[k]),
                                  dryness=b.dry_end * lift * soft, texture=texture))
        if progress:
            progress(layer, b.layers, xs.size)
    from .drawing import Drawing, feature_strokes  # drawing builds on this module's colours and tracing

    def look():  # the painting so far, CIELAB
        view.add(strokes[view.count:])
        return _lab(view.image()[..., :3].astype(np.float32) / 255)

    strokes += feature_strokes(rgb, ann, percepts, look, b, Drawing.from_parameters(annotations.parameters),
                               long, len(strokes), np.random.default_rng([seed, 1]), drivers, broad)  # its own draws
    strokes += _highlights(rgb, ann, b, long, len(strokes), drivers, rng, broad)
    return StrokeList(w, h, b.ground, strokes, {"seed": seed, "layers": b.layers}, paint=b.marks())


def _masses(value: np.ndarray, cuts, r: float, merge: float) -> np.ndarray:
    """Dark, middle and light (0, 1, 2) of ``value`` by the value plan's ``cuts``, with
    islands smaller than ``merge`` brush radii ``r`` merged into their surroundings (a median)."""
    bands = np.digitize(value, cuts).astype(np.uint8)
    k = int(r * merge) | 1
    return cv2.medianBlur(bands, min(k, 255)) if k >= 3 else bands


def _palette_lab(colours) -> np.ndarray:
    pal = np.asarray(list(colours or []), np.float32).reshape(-1, 3)
    return _lab(pal.reshape(-1, 1, 3)).reshape(-1, 3) if len(pal) else np.zeros((0, 3), np.float32)


def trace(xs, ys, r, target, guide, orient, edge, hardness, bands, ann, b: Brush, rng):
    """Grow all strokes of a layer together, one segment of one radius at a time; a stroke
    stops where ``guide`` (the photo seen sharper) no longer matches its colour — the more
    tolerantly the more lost the edge there —, at a found edge, or where the value plan's
    band (dark, middle, light: ``bands``) changes: light and shadow do not borrow values.
    Returns the paths, their node counts and which strokes grew at all (the others are dabs)."""
    h, w = orient.shape
    n = xs.size
    ix, iy = xs.astype(int), ys.astype(int)
    segs = 1 + np.round(ann["stroke_length"][iy, ix] * (b.segments - 1)).astype(int)
    paths = np.zeros((n, b.segments + 1, 2), np.float32)
    paths[:, 0, 0], paths[:, 0, 1] = xs, ys
    start = target[iy, ix]
    theta = orient[iy, ix].astype(np.float64)
    across = rng.random(n) < ann["opposing_strokes"][iy, ix]
    theta = theta + across * (np.pi / 2 + rng.normal(0, b.opposing_jitter, n))
    sign = np.where(rng.random(n) < 0.5, -1.0, 1.0)
    d = np.stack([np.cos(theta), np.sin(theta)], axis=1) * sign[:, None]
    alive = np.ones(n, bool)
    count = np.ones(n, int)
    p = paths[:, 0].astype(np.float64)
    for k in range(1, b.segments + 1):
        q = p + d * r
        inside = (q[:, 0] >= 0) & (q[:, 0] <= w - 1) & (q[:, 1] >= 0) & (q[:, 1] <= h - 1)
        qi = np.clip(q, 0, [w - 1, h - 1]).astype(int)
        hard = hardness[qi[:, 1], qi[:, 0]]
        tolerance = b.stop_delta_e + b.lost_reach * (1 - hard)
        colour_ok = np.linalg.norm(guide[qi[:, 1], qi[:, 0]] - start, axis=1) < tolerance
        found = (hard > b.found_hardness) & (edge[qi[:, 1], qi[:, 0]] > b.found_strength)
        same_band = bands[qi[:, 1], qi[:, 0]] == bands[iy, ix]
        go = alive & inside & colour_ok & same_band & ~found & (k <= segs)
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
    for k in np.flatnonzero(~grew):  # a dab: give it a short second node along its direction
        paths[k, 1] = paths[k, 0] + (d[k] * r * b.dab).astype(np.float32)
        count[k] = 2
    return paths, count, grew


def rules_at(drivers, y, x) -> list[str]:
    out = []
    for _, (index, ids) in drivers.items():
        i = int(index[y, x])
        if i >= 0 and ids[i] not in out:
            out.append(ids[i])
    return out


def _highlights(rgb, ann, b: Brush, long, first_id, drivers, rng, broad) -> list[Stroke]:
    hl = ann["highlight"]
    h, w = hl.shape
    r = b.highlight_size * long  # its width
    k = max(3, int(2 * r) | 1)
    peaks = (hl > b.highlight_threshold) & (hl >= cv2.dilate(np.ascontiguousarray(hl), np.ones((k, k), np.uint8)))
    ys, xs = np.nonzero(peaks)
    if len(xs) > b.highlight_count:  # sparse: the strongest few
        top = np.argsort(-hl[ys, xs], kind="stable")[:b.highlight_count]
        ys, xs = ys[top], xs[top]
    target = target_colours(rgb, ann, b.highlight_sees, b, None, broad)
    out = []
    for y, x in zip(ys, xs):
        lab = target[y, x].copy()
        lab[0] = min(100.0, lab[0] + b.highlight_lift)
        colour = in_gamut(lab)
        a = rng.uniform(0, np.pi)
        d = np.array([np.cos(a), np.sin(a)]) * r / 2
        nodes = np.array([[x - d[0], y - d[1]], [x + d[0], y + d[1]]], np.float32) / long
        out.append(Stroke(first_id + len(out), b.layers, first_id + len(out), "highlight", nodes,
                          np.array([r, r * b.highlight_taper]) / long,
                          np.array([b.highlight_pressure, b.highlight_end_pressure]),
                          colour, -1, b.opacity, rules_at(drivers, y, x)))
    return out
