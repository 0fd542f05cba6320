"""From annotations to a stroke list, coarse to fine. A pure function of the annotations
(:class:`~kbpaint.engine.annotations.Annotations`) and a seed; every painterly choice is
a knowledge parameter (:mod:`.brush`, knowledge/brush.yaml).

Layers go from a large brush to a small one, each painting inside the gross masses seen at
its own squint (:func:`level_masses_at`): a stroke takes the step of its level mass nearest
to the painted value at that squint (edge-keeping, so a plane keeps its value up to the
darks and lights around it, which the brush's own blur would mix in), and grows only
inside that mass.
The first layer covers the canvas:
background strokes first, then the figure's gross masses one by one, shadow to light;
each finer layer adds strokes only where the ``detail`` annotation admits that brush
size *and* the canvas painted so far (rendered at half size) differs from the photo seen
at that brush size (Hertzmann's criterion), and wherever the layers before left the ground
bare (``layers.cover``; in the shadow's quiet planes ``layers.shadow_cover``), but not
where a stroke of its own layer already lies in its colour (``layers.economy``); the first
finer layers also lay in what is still painted in another mass's value (``layers.cut_in``)
and, in the dark, in another of the dark steps than the brush sees, where that step lies
nearer the photo (``layers.step_cut_in``: those steps lie closer together than the repaint
criterion sees). A stroke
starts at a jittered grid point, follows the facial planes on the face
(``plane_orientation``, weighted by ``face_plane``) and the ``orientation`` of the image
structure elsewhere (turned across it for a share of ``opposing_strokes``), grows up to a length set by ``stroke_length``, and stops where
its colour no longer matches or where it meets a found edge (high ``edge_hardness`` on a
strong edge). Lost and found edges show in the marks: on a lost edge a stroke tolerates
more colour difference (it crosses the edge), its outline is melted (``softness``), it
drags the wet paint beneath along (``brush.pickup``) and, lifting off, it runs dry; on a
found edge it stops, crisp, pressed, in its own colour. It starts with
``start_pressure`` and thins out by ``lift_off`` where it ends. Its colour is the photo's
at that brush size with the value of ``painted_value``, the chroma scaled by
``chroma_scale`` and raised in the core by ``core_emphasis``, the hue pushed along the
warm-cool axis by ``temperature``, the background subdued by ``background_treatment``
(see :class:`.colours.Targets`). In the figure's shadow, away from the features to be
drawn, strokes are quiet: no bristle marks, melted outlines, fewer dry ends
(``texture.shadow_loss``, ``edges.shadow_melt``, ``brush.shadow_dry``); on the lit skin
their marks show more (``texture.light_gain``). Off the skin a stroke melts at most
``edges.most_melt`` half-widths, however its reasons add up: a mark, not a blur. Then, value first, a stroke's hue and
chroma move towards the nearest colour of its mass's palette (the plan's, decided before
painting), the less the farther that colour is. After the layers the hair's light strands
(:mod:`.strands`) and the features (:mod:`.drawing`) are drawn; highlights come last, few
and small.
"""
from __future__ import annotations

import cv2
import numpy as np

from kbpaint.engine.annotations import IN_MASK, Annotations
from kbpaint.engine.masses import gross_masses, squint

from .brush import Brush
from .colours import Targets, broad_colours, gamut_colours, palette_colours, palette_lab, to_lab
from .drawing import Drawing, feature_strokes
from .model import Stroke, StrokeList
from .raster import Canvas
from .strands import Strands, strand_strokes
from .tracing import along_planes, draws, found_edges, jittered_grid, rules_at, trace

#: The annotations whose dominating rules a stroke records: its value, colour, size and edges.
DRIVEN = ("value_scale", "temperature", "chroma_scale", "detail", "stroke_length", "edge_hardness")
MASSES = ("shadow", "halftone", "light")


def plan_strokes(annotations: Annotations, *, seed: int = 0, brush: Brush | None = None,
                 progress=None, sink=None) -> StrokeList:
    """The stroke list for an annotated photo (:class:`~kbpaint.engine.annotations.Annotations`:
    the working-size photo, the percepts the renderer reads, every annotation, the plan's
    palettes, which rules dominated each annotation and the knowledge's parameters, from
    which :class:`.brush.Brush` is read unless ``brush`` is given). ``sink``, if given, is
    handed each layer's strokes as soon as they are planned, and then the drawn ones, in
    painting order (a :class:`.pipelined.PipelinedRaster` draws them meanwhile).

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
    targets = Targets(rgb, ann, b, borrow, broad, percepts.get("skin"), percepts.get("tone_light"),
                      percepts.get("feature"), percepts.get("hair"), percepts.get("teeth"))
    if b.follow_planes and "plane_orientation" in percepts and "face_plane" in percepts:
        orient = along_planes(orient, percepts["plane_orientation"], percepts["face_plane"])
    edge = percepts["edge_strength"]
    background = percepts.get("background", np.zeros(shape, np.float32))
    # the figure's shadows (the background recedes by its own rules)
    shadow = np.clip(percepts.get("tone_shadow", np.zeros(shape, np.float32)), 0, 1) * (background <= IN_MASK)
    # its quiet planes: the shadow away from the features to be drawn, which keep their shape
    quiet = shadow * (1 - np.clip(percepts.get("feature", np.zeros(shape, np.float32)), 0, 1))
    # the lit skin, where the paint's texture goes
    skin = np.asarray(percepts.get("skin", np.zeros(shape, np.float32))) > IN_MASK
    lit = np.clip(percepts.get("tone_light", np.zeros(shape, np.float32)), 0, 1) * skin
    detail, hardness = ann["detail"], ann["edge_hardness"]
    value = np.asarray(ann["painted_value"], np.float32) * 100
    plan = annotations.meta.get("value_plan", {})
    cuts, steps = plan.get("cuts"), np.asarray(plan.get("steps", []), np.float32) * 100
    pal_lab = palette_lab(annotations.palettes.get("overall"))
    mass_lab = {m: palette_lab(annotations.palettes.get(name)) for m, name in enumerate(MASSES)}
    gross = percepts.get("gross_tone")
    masses = gross if gross is not None else np.zeros(shape, np.float32)

    strokes: list[Stroke] = []
    sent = 0  # strokes handed to the sink
    # the painting so far, on a transparent canvas: its alpha says how much of the ground is covered
    view = Canvas(StrokeList(w, h, b.ground, [], paint=b.marks()), max(16, long // 2), texture=False, ground=False,
                  wet=False)
    seen = None  # the last level's mass size, masses and their reach
    for layer in range(b.layers):
        r = b.radius(layer, long)
        target = targets.at(r * b.sees)
        # the masses seen at this level's squint: strokes stay in them and fit them (the finer
        # levels squint no finer than perception.fine_size: the same masses as the level before)
        mass = _mass_size(r, long, b)
        if seen is None or seen[0] != mass:
            level, bands = _level(ann["painted_value"], cuts, r, long, b)
            reach = np.stack([np.minimum(cv2.distanceTransform((bands == k).astype(np.uint8), cv2.DIST_L2, 3), long)
                              for k in range(3)])
            seen = (mass, bands, reach, level)
        bands, reach, level = seen[1:]
        # and no wider than its distance to a found edge: it is laid against the edge, not across it
        found = found_edges(hardness, edge, b)
        to_found = cv2.distanceTransform((~found).astype(np.uint8), cv2.DIST_L2, 3) if found.any() else None
        step = max(1.0, b.spacing * r)
        xs, ys, ix, iy = jittered_grid(h, w, step, b.jitter, rng)
        drawn = draws(rng, xs.size)
        laying = np.zeros(xs.size, bool)  # strokes that lay in a mass rather than add detail
        bare = np.zeros(xs.size, bool)    # strokes that cover ground the layers before left bare
        if layer == 0:
            keep = np.ones(xs.size, bool)
        else:
            view.add(strokes[view.count:])
            painted, cover = _looked(view, b.ground)
            py = np.minimum((iy * painted.shape[0]) // h, painted.shape[0] - 1)
            px = np.minimum((ix * painted.shape[1]) // w, painted.shape[1] - 1)
            tolerated = b.repaint_delta_e + b.repaint_spare * (1 - np.clip(detail[iy, ix], 0, 1))
            aim = target[iy, ix]
            differs = np.linalg.norm(aim - painted[py, px], axis=1) > tolerated
            # no ground left glinting through the shadow's quiet passages
            calm = quiet[iy, ix] * (1 - np.clip(detail[iy, ix], 0, 1))
            bare = (cover[py, px] < b.cover + (b.shadow_cover - b.cover) * calm) & differs
            keep = ((detail[iy, ix] >= b.admits(layer)) & differs) | bare
            if cuts and layer <= b.cut_in:  # a mass this brush can hold, still in another mass's value: lay it in
                laying = ((np.digitize(painted[py, px, 0] / 100, cuts) != bands[iy, ix])
                          & (np.abs(painted[py, px, 0] - value[iy, ix]) > b.repaint_delta_e) & ~keep)
                keep |= laying
            if cuts and len(steps) and layer <= b.step_cut_in:  # in the dark, painted a step off what this brush sees
                sees, now = aim[:, 0], painted[py, px, 0]  # and that step nearer the photo
                photo, own = targets.photo_lightness(r * b.sees, iy, ix), _nearest_step(sees, steps)
                off = ((sees < 100 * cuts[0]) & ~keep & (_nearest_step(now, steps) != own)
                       & (np.abs(steps[own] - photo) < np.abs(now - photo)))
                laying |= off
                keep |= off
        xs, ys, laying, bare, drawn = xs[keep], ys[keep], laying[keep], bare[keep], drawn[keep]
        if xs.size == 0:
            continue
        order = np.argsort(drawn[:, 0], kind="stable")
        if layer == 0:  # the background first, then the figure mass by mass
            iy0, ix0 = ys[order].astype(int), xs[order].astype(int)
            mass = masses[iy0, ix0].astype(int)
            key = (background[iy0, ix0] < IN_MASK).astype(int) * 3 + (mass if b.shadow_first else 2 - mass)
            order = order[np.argsort(key, kind="stable")]
        xs, ys, laying, bare, drawn = xs[order], ys[order], laying[order], bare[order], drawn[order]
        # strokes stop against the photo seen sharper than the brush: its edges are not yet smeared
        guide = targets.at(r * b.stops_at)
        paths, alive_len, grew = trace(xs, ys, r, target, guide, orient, edge, hardness, bands, ann, b, drawn)
        laid = np.full((int(h // step) + 1, int(w // step) + 1, 3), np.nan, np.float32)  # this layer's colours
        sx0, sy0 = paths[:, 0, 0].astype(int), paths[:, 0, 1].astype(int)
        labs = _colours(target[sy0, sx0], 100 * level[sy0, sx0], bands[sy0, sx0],
                        None if gross is None else gross[sy0, sx0], steps, mass_lab, pal_lab, b)
        colours = gamut_colours(labs)
        index = (np.argmin(np.linalg.norm(pal_lab[None] - labs[:, None], axis=2), axis=1) if len(pal_lab)
                 else np.full(xs.size, -1))
        press, widths, lift, soft = _bodies(paths, alive_len, sx0, sy0, r, long, ann, bands, reach, to_found, b)
        bt, q = ann["background_treatment"][sy0, sx0].astype(np.float64), quiet[sy0, sx0].astype(np.float64)
        opacity = np.where(background[sy0, sx0] > IN_MASK, b.background_opacity, b.opacity)
        # the bristle marks show where detail is asked for; a receding background and the shadows are calm
        marks = np.minimum(np.maximum((detail[sy0, sx0] * (1 + b.light_gain * lit[sy0, sx0])).astype(np.float64), 0.0), 1.0)
        texture = ((b.texture_floor + (1 - b.texture_floor) * marks)
                   * (1 - b.texture_loss * bt) * (1 - b.shadow_loss * shadow[sy0, sx0].astype(np.float64)))
        softness = b.melt * soft + b.background_melt * bt + b.cut_in_melt * laying + b.shadow_melt * q * soft
        softness = np.where(skin[sy0, sx0], softness, np.minimum(softness, b.most_melt))  # flesh is blended smooth
        dryness = b.dry_end * lift * soft * (1 - (1 - b.shadow_dry) * q)
        for k in range(xs.size):
            if layer and not grew[k] and not bare[k] and detail[int(ys[k]), int(xs[k])] < b.admits(b.layers - 1):
                continue  # a dab is a drawn accent (a catchlight, a nostril) or nothing: no confetti on the planes
            n = alive_len[k]
            pts = paths[k, :n]
            sx, sy = sx0[k], sy0[k]
            if layer and b.economy and not bare[k]:  # a stroke already laid here in this colour: not laid again
                here = laid[int(sy // step), int(sx // step)]
                if not np.isnan(here[0]) and np.linalg.norm(here - labs[k]) < b.economy:
                    continue
                _lay(laid, pts, widths[k, :n] * long / 2, labs[k], step)
            strokes.append(Stroke(len(strokes), layer, len(strokes), b.shape(layer), pts / long, widths[k, :n],
                                  press[k, :n], tuple(float(c) for c in colours[k]), int(index[k]), float(opacity[k]),
                                  rules_at(drivers, sy, sx), softness=float(softness[k]), dryness=float(dryness[k]),
                                  texture=float(texture[k]), pickup=float(b.pickup * soft[k])))
        if progress:
            progress(layer, b.layers, xs.size)
        if sink:
            sink(strokes[sent:])
            sent = len(strokes)
    def look():  # the painting so far, CIELAB
        view.add(strokes[view.count:])
        return _looked(view, b.ground)[0]

    strokes += strand_strokes(ann, percepts, look, b, Strands.from_parameters(annotations.parameters),
                              long, len(strokes), np.random.default_rng([seed, 2]), drivers, targets)  # its own draws
    strokes += feature_strokes(ann, percepts, look, b, Drawing.from_parameters(annotations.parameters),
                               long, len(strokes), np.random.default_rng([seed, 1]), drivers, targets)  # its own draws
    strokes += _highlights(ann, b, long, len(strokes), drivers, orient, targets)
    if sink:
        sink(strokes[sent:])
    return StrokeList(w, h, b.ground, strokes, {"seed": seed, "layers": b.layers}, paint=b.marks())


def _colours(lab, value, band, mass, steps, mass_lab, pal_lab, b: Brush) -> np.ndarray:
    """The CIELAB colours of strokes seeing ``lab`` where they start, in their level mass
    ``band`` and gross mass ``mass`` (None: no masses): the value first, the step of the
    level mass nearest to ``value`` (L*, the painted value at the level's squint), then the
    hue and chroma pulled towards the gross mass's palette (``mass_lab``; the overall
    ``pal_lab`` for any other)."""
    lab = np.array(lab, np.float32)
    if len(steps):
        per_band = len(steps) // 3  # the plan's steps, as many in each of the dark, middle and light bands
        own = steps[:3 * per_band].reshape(3, per_band)[band]
        lab[:, 0] = own[np.arange(len(own)), np.argmin(np.abs(own - np.asarray(value)[:, None]), axis=1)]
    if mass is not None:
        mass = mass.astype(int)
        for m in np.unique(mass):
            at = mass == m
            lab[at] = palette_colours(lab[at], mass_lab.get(int(m), pal_lab), b.palette_pull,
                                      b.palette_window, b.palette_reach, b.pulled_chroma)[0]
    return lab


def _nearest_step(values: np.ndarray, steps: np.ndarray) -> np.ndarray:
    """The index of the plan's step (L*) nearest to each value (L*)."""
    return np.argmin(np.abs(np.asarray(values, np.float32)[:, None] - steps[None]), axis=1)


def _bodies(paths, counts, sx, sy, r, long, ann, bands, reach, to_found, b: Brush):
    """A layer's strokes through ``paths`` (``counts`` nodes each, starting at pixel ``sx``,
    ``sy``; brush radius ``r`` pixels, ``long`` the long side): the pressure and the width
    (fraction of the long side) at each node, padded past its count; how much it lifts off
    where it ends, and how soft its softest node is (1 - ``edge_hardness``).
    It starts with ``start_pressure`` and ends as ``lift_off`` says. The brush fits the
    value mass it paints: no wider than the mass reaches around each node (``reach``, the
    distance to another level mass, (3, h, w): one map per mass) nor than its distance to a found edge
    (``to_found``, None for none), each allowed its overlap, never thinner than the finest brush."""
    h, w = bands.shape
    n, most = paths.shape[:2]
    last = paths[np.arange(n), counts - 1].astype(np.float64)
    ex, ey = np.minimum(np.maximum(last[:, 0], 0), w - 1).astype(int), np.minimum(np.maximum(last[:, 1], 0), h - 1).astype(int)
    lift = ann["lift_off"][ey, ex].astype(np.float64)
    start = b.start_floor + (1 - b.start_floor) * ann["start_pressure"][sy, sx].astype(np.float64)
    t = np.zeros((n, most))
    for c in np.unique(counts):
        t[counts == c, :c] = np.linspace(0, 1, c)
    press = start[:, None] * (1 - t) + (b.end_pressure - b.lift_depth * lift)[:, None] * t
    widths = 2 * r * (b.width_floor + (1 - b.width_floor) * press)
    pi = np.minimum(np.maximum(paths.astype(int), 0), [w - 1, h - 1])
    px, py = pi[..., 0], pi[..., 1]
    room = reach[bands[sy, sx][:, None], py, px] + b.band_overlap * r
    if to_found is not None:
        room = np.minimum(room, to_found[py, px] + b.found_overlap * r)
    widths = np.maximum(np.minimum(widths, 2 * room), 2 * b.radius(b.layers - 1, long)) / long
    hard = np.where(np.arange(most) < counts[:, None], ann["edge_hardness"][py, px], np.inf)
    return press, widths, lift, 1 - hard.min(axis=1).astype(np.float64)


def _lay(laid: np.ndarray, pts: np.ndarray, half: np.ndarray, lab: np.ndarray, step: float) -> None:
    """Mark on ``laid`` (a grid of cells ``step`` pixels wide) the cells a stroke through ``pts``,
    ``half`` its half-widths, covers, with its colour ``lab``."""
    h, w = laid.shape[0] * step, laid.shape[1] * step
    x, y = pts[:, 0].astype(np.float64), pts[:, 1].astype(np.float64)
    x0, x1 = (np.maximum(0.0, x - half) // step).astype(int), (np.minimum(w - 1, x + half) // step).astype(int)
    y0, y1 = (np.maximum(0.0, y - half) // step).astype(int), (np.minimum(h - 1, y + half) // step).astype(int)
    for i in range(len(pts)):
        laid[y0[i]:y1[i] + 1, x0[i]:x1[i] + 1] = lab


def _looked(view: Canvas, ground) -> tuple[np.ndarray, np.ndarray]:
    """The painting so far on ``view`` (a transparent canvas): CIELAB over the ``ground``,
    and how much of the ground its paint covers (0..1)."""
    rgba = view.image().astype(np.float32) / 255
    cover = rgba[..., 3:]
    return to_lab(rgba[..., :3] * cover + np.asarray(ground, np.float32) * (1 - cover)), cover[..., 0]


def level_masses_at(value: np.ndarray, cuts, r: float, long: int, b: Brush) -> np.ndarray:
    """The gross masses a level with brush radius ``r`` (pixels; ``long`` the long side)
    paints inside: perception's squint (:func:`~kbpaint.engine.masses.squint`) of
    the painted ``value`` at the level's own mass size, ``layers.mass_merge`` radii (never
    finer than ``perception.fine_size``, the finest squint), cut into dark, middle and light
    (0, 1, 2) by the value plan's ``cuts``, smaller islands merged
    (:func:`~kbpaint.engine.masses.gross_masses`)."""
    return _level(value, cuts, r, long, b)[1]


def _level(value: np.ndarray, cuts, r: float, long: int, b: Brush) -> tuple[np.ndarray, np.ndarray]:
    """A level's squint of the painted ``value`` (0..1) and its masses (:func:`level_masses_at`;
    all one mass without ``cuts``)."""
    mass = _mass_size(r, long, b)
    squinted = squint(np.asarray(value, np.float32), mass)
    return squinted, (gross_masses(squinted, tuple(cuts), mass_size=mass) if cuts else
                      np.zeros(squinted.shape, np.uint8))


def _mass_size(r: float, long: int, b: Brush) -> float:
    """The squint (a fraction of the long side) of a level with brush radius ``r`` pixels."""
    return max(b.mass_merge * r / long, b.finest_squint)


def level_masses(annotations: Annotations, brush: Brush | None = None) -> list[np.ndarray]:
    """Each level's gross masses (:func:`level_masses_at`) for an annotated photo, coarse to fine."""
    b = brush or Brush.from_parameters(annotations.parameters)
    cuts = annotations.meta.get("value_plan", {}).get("cuts")
    value = np.broadcast_to(np.asarray(annotations.values["painted_value"], np.float32), annotations.shape)
    long = max(annotations.shape)
    return [level_masses_at(value, cuts, b.radius(layer, long), long, b) for layer in range(b.layers)] if cuts else []


def _highlights(ann, b: Brush, long, first_id, drivers, orient, targets: Targets) -> list[Stroke]:
    """The last strokes: one touch at each of the strongest peaks of the ``highlight``
    annotation above ``highlights.threshold``, at most ``highlights.count`` of them and each
    the strongest within ``highlights.spacing`` (a glint is one touch, not a cluster of
    dots), laid along the planes (``orient``), ``highlights.lift`` lighter than the photo
    seen sharp there."""
    hl = ann["highlight"]
    r = b.highlight_size * long  # its width
    k = max(3, int(2 * r) | 1)
    peaks = (hl > b.highlight_threshold) & (hl >= cv2.dilate(np.ascontiguousarray(hl), np.ones((k, k), np.uint8)))
    ys, xs = np.nonzero(peaks)
    order = np.argsort(-hl[ys, xs], kind="stable")
    ys, xs = _apart(ys[order], xs[order], b.highlight_spacing * long, b.highlight_count)
    target = targets.at(b.highlight_sees, borrowing=False)
    lab = target[ys, xs]
    lab[:, 0] = np.minimum(100.0, lab[:, 0] + b.highlight_lift)
    colours = gamut_colours(lab)
    out = []
    for y, x, colour in zip(ys, xs, colours):
        a = float(orient[y, x])
        d = np.array([np.cos(a), np.sin(a)]) * r / 2
        cx, cy = x + 0.5, y + 0.5  # the peak pixel's centre: pixel (x, y) covers [x, x + 1) x [y, y + 1)
        nodes = np.array([[cx - d[0], cy - d[1]], [cx + d[0], cy + d[1]]], np.float32) / long
        out.append(Stroke(first_id + len(out), b.layers, first_id + len(out), "highlight", nodes,
                          np.array([r, r * b.highlight_taper]) / long,
                          np.array([b.highlight_pressure, b.highlight_end_pressure]),
                          tuple(float(c) for c in colour), -1, b.opacity, rules_at(drivers, y, x)))
    return out


def _apart(ys: np.ndarray, xs: np.ndarray, spacing: float, count: int) -> tuple[np.ndarray, np.ndarray]:
    """The points (``ys``, ``xs``), in their order, each kept unless it lies within
    ``spacing`` of one kept before it; at most ``count``."""
    free = np.ones(xs.size, bool)
    kept = []
    while len(kept) < count and free.any():
        i = int(np.argmax(free))
        kept.append(i)
        free &= (xs - xs[i]) ** 2 + (ys - ys[i]) ** 2 > spacing ** 2
        free[i] = False
    return ys[kept], xs[kept]
