"""Drawing the features: after the masses and planes are laid in, the eyes (lids, iris,
pupil), the brows, the nose (its wings and shadow side) and the mouth (the line between the
lips, its corners) are drawn with small strokes along their contours, where the percept
``feature`` marks them and the ``detail`` annotation asks for the finest detail (the centre
of interest; elsewhere features stay suggested, KNOWLEDGE §6).

A drawn stroke has the colour the layers would give a brush of its size
(:class:`.colours.Targets`: ``painted_value`` and the colour annotations seen at
that size), not snapped to its band's step nor pulled to the palette: the lid's dark line,
the white of the eye, the lip's shadow keep the shapes the photo gives them, in the
painting's values. A stroke is only drawn where the painting so far still misses that
colour by ``features.delta_e``.

The same brush restores the sitter's light: on the lit skin (percepts ``skin`` and
``tone_light``), wherever the layers left the painting more than ``features.restore_light``
L* darker than the photo's own value at the brush's size, a stroke no darker than the
photo there is laid (a portrait does not dirty or age its sitter's face). Every choice is
a ``features.*`` parameter (knowledge/brush.yaml), the pressure and width curves the
layers' (``brush.*``).
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Mapping

import numpy as np

from kbpaint.engine.annotations import IN_MASK

from .brush import Brush, pass_fields
from .model import Stroke
from .colours import Targets, gamut_colours
from .tracing import draws, jittered_grid, rules_at, trace

#: Field -> knowledge parameter.
PARAMETERS = {"draw": "features.draw", "threshold": "features.threshold", "least_detail": "features.least_detail",
              "size": "features.size", "spacing": "features.spacing", "delta_e": "features.delta_e",
              "sees": "features.sees", "segments": "features.segments", "opacity": "features.opacity",
              "restore": "features.restore_light", "lit_from": "features.lit_from"}


@dataclass(frozen=True)
class Drawing:
    draw: bool
    threshold: float
    least_detail: float
    size: float
    spacing: float
    delta_e: float
    sees: float
    segments: int
    opacity: float
    restore: float
    lit_from: float

    @classmethod
    def from_parameters(cls, values: Mapping[str, float]) -> "Drawing":
        return cls(**pass_fields(values, PARAMETERS, "the drawing of the features"))


def feature_strokes(ann, percepts, look, b: Brush, d: Drawing, long: int,
                    first_id: int, rng, drivers, targets: Targets) -> list[Stroke]:
    """The drawn strokes (layer ``b.layers``, round brush), given how to look at the painting
    so far (``look()``: CIELAB, any size) and the colours to paint (``targets``, the layers'
    :class:`.colours.Targets`, without borrowing); they grow the way the layers' strokes do
    (:func:`.tracing.trace`), along the image structure, stopping at found edges."""
    feature = percepts.get("feature")
    if not d.draw or feature is None:
        return []
    h, w = feature.shape
    where = (np.asarray(feature) >= d.threshold) & (np.asarray(ann["detail"]) >= d.least_detail)
    lit = ((np.asarray(percepts["skin"]) > IN_MASK) & (np.asarray(percepts["tone_light"]) > d.lit_from)
           if "skin" in percepts and "tone_light" in percepts else np.zeros((h, w), bool))
    if not (where | lit).any():
        return []
    r = max(0.5, d.size * long)
    step = max(1.0, d.spacing * r)
    xs, ys, ix, iy = jittered_grid(h, w, step, b.jitter, rng)
    chance = draws(rng, xs.size)
    inside = where[iy, ix] | lit[iy, ix]
    xs, ys, ix, iy, chance = xs[inside], ys[inside], ix[inside], iy[inside], chance[inside]
    lab = targets.at(r * d.sees, borrowing=False)
    painted_so_far = look()
    ph, pw = painted_so_far.shape[:2]
    py, px = np.minimum((iy * ph) // h, ph - 1), np.minimum((ix * pw) // w, pw - 1)
    # the lit skin where a mark left it darker than the photo's own light: restored to that light
    photo_l = targets.photo_lightness(r * d.sees, iy, ix)
    dark = lit[iy, ix] & ~where[iy, ix] & (photo_l - painted_so_far[py, px, 0] > d.restore)
    lab = lab.capped(iy[dark], ix[dark], photo_l[dark])
    misses = ((np.linalg.norm(lab[iy, ix] - painted_so_far[py, px], axis=1) > d.delta_e) & where[iy, ix]) | dark
    xs, ys, chance = xs[misses], ys[misses], chance[misses]
    if xs.size == 0:
        return []
    order = np.argsort(chance[:, 0], kind="stable")
    xs, ys, chance = xs[order], ys[order], chance[order]
    along = {"stroke_length": np.ones((h, w), np.float32), "opposing_strokes": np.zeros((h, w), np.float32)}
    drawn = replace(b, segments=d.segments)
    paths, counts, _ = trace(xs, ys, r, lab, lab, percepts["orientation"], percepts["edge_strength"],
                             ann["edge_hardness"], np.zeros((h, w), np.uint8), along, drawn, chance)
    sx, sy = paths[:, 0, 0].astype(int), paths[:, 0, 1].astype(int)
    colours = gamut_colours(lab[sy, sx])
    out = []
    for k in range(xs.size):
        pts = paths[k, :counts[k]]
        t = np.linspace(0, 1, len(pts))
        press = (b.start_floor + (1 - b.start_floor) * float(ann["start_pressure"][sy[k], sx[k]])) * (1 - t) + b.end_pressure * t
        widths = 2 * r * (b.width_floor + (1 - b.width_floor) * press) / long
        out.append(Stroke(first_id + len(out), b.layers, first_id + len(out), "round", pts / long, widths, press,
                          tuple(float(c) for c in colours[k]), -1, d.opacity, rules_at(drivers, sy[k], sx[k])))
    return out

