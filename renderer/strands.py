"""The hair's strands: after the masses are laid in, where the photo shows light strands on
fair hair (a fine line of lightness above the hair on both sides of it: white or fair hair
over the scalp, a lock catching the light), a few thin strokes are drawn along them, in the
hair's painted colour lifted by the strand's own contrast. The mass alone paints white
hair in its mean colour, the scalp's warmth mixed in, and it reads as skin; its strands say
hair. Only where the ``detail`` annotation asks for it (near the centre of interest;
elsewhere the hair stays a simplified mass, KNOWLEDGE §1, §6), out of the shadow (§3, no
detail in shadows) and where the hair looks like hair, not like the skin. Every choice is a
``strands.*`` parameter (knowledge/brush.yaml).
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Mapping

import cv2
import numpy as np

from kbpaint.engine.annotations import IN_MASK

from .brush import Brush, pass_fields
from .colours import Targets, gamut_colours, to_lab
from .model import Stroke
from .tracing import draws, jittered_grid, rules_at, trace

#: Field -> knowledge parameter.
PARAMETERS = {"draw": "strands.draw", "least_detail": "strands.least_detail", "size": "strands.size",
              "spacing": "strands.spacing", "contrast": "strands.contrast", "surround": "strands.surround",
              "lift": "strands.lift", "segments": "strands.segments", "straightness": "strands.straightness",
              "opacity": "strands.opacity", "shadow_from": "strands.shadow_from", "fair_from": "strands.fair_from",
              "skin_margin": "strands.skin_margin"}


@dataclass(frozen=True)
class Strands:
    draw: bool
    least_detail: float
    size: float
    spacing: float
    contrast: float
    surround: float
    lift: float
    segments: int
    straightness: float
    opacity: float
    shadow_from: float
    fair_from: float
    skin_margin: float

    @classmethod
    def from_parameters(cls, values: Mapping[str, float]) -> "Strands":
        return cls(**pass_fields(values, PARAMETERS, "the hair's strands"))


def _kept(which, *arrays):
    """Each of ``arrays`` at ``which`` (a mask or an order)."""
    return tuple(a[which] for a in arrays)


def strand_lift(targets: Targets, r: float, s: Strands, orientation: np.ndarray, iy, ix) -> tuple[np.ndarray, np.ndarray]:
    """How much lighter (L*) the photo is at pixels ``iy``, ``ix`` seen by a brush of radius
    ``r`` than on both sides of it, ``strands.surround`` radii away across the image structure
    (``orientation``, the way a strand runs): a line of light, not the light side of an edge;
    and the L* of the lighter side, the hair beside it."""
    h, w = orientation.shape
    th = orientation[iy, ix].astype(np.float64) + np.pi / 2
    dx, dy = np.cos(th) * s.surround * r, np.sin(th) * s.surround * r
    sides = np.maximum(*[targets.photo_lightness(r, np.clip(np.round(iy + k * dy), 0, h - 1).astype(int),
                                                 np.clip(np.round(ix + k * dx), 0, w - 1).astype(int)) for k in (-1, 1)])
    return targets.photo_lightness(r, iy, ix) - sides, sides


def hair_not_skin(rgb: np.ndarray, hair: np.ndarray, skin: np.ndarray | None, light: np.ndarray | None,
                  beside: np.ndarray, margin: float) -> np.ndarray:
    """Whether each CIELAB colour in ``beside`` (n, 3) is nearer the hair's colour (the median
    of float sRGB ``rgb`` on the ``hair`` mask) than the lit skin's (on ``skin`` where
    ``light`` holds, else all the skin) by ``margin`` or more: the object map's hair reaching
    over the forehead is not drawn as hair. All True without skin."""
    on_skin = np.zeros(hair.shape, bool) if skin is None else np.asarray(skin) > IN_MASK
    lit = on_skin & (np.asarray(light) > IN_MASK) if light is not None else on_skin
    lit = lit if lit.any() else on_skin
    if not lit.any():
        return np.ones(len(beside), bool)
    hair_lab, skin_lab = (np.median(to_lab(rgb[m][:, None])[:, 0], axis=0) for m in (hair, lit))
    return np.linalg.norm(beside - skin_lab, axis=1) - np.linalg.norm(beside - hair_lab, axis=1) >= margin


def strand_strokes(ann, percepts, look, b: Brush, s: Strands, long: int,
                   first_id: int, rng, drivers, targets: Targets) -> list[Stroke]:
    """The strands (layer ``b.layers``, round brush of radius ``strands.size``), given how to
    look at the painting so far (``look()``: CIELAB) and the layers' colours (``targets``).
    A strand starts where the photo stands ``strands.contrast`` L* or more above the fair
    hair on both sides of it (:func:`strand_lift`), the hair there looks like hair
    (:func:`hair_not_skin`) and the painting so far is darker than the strand; it grows
    along the image structure (:func:`.tracing.trace`) for at most ``strands.segments``
    radii while the photo keeps the strand's colour, and stays inside the hair."""
    hair = percepts.get("hair")
    if not s.draw or hair is None:
        return []
    on = np.asarray(hair) > IN_MASK
    h, w = on.shape
    r = max(0.5, s.size * long)
    # inside the hair, far enough from its outline for both sides of a strand to be hair
    inside = cv2.distanceTransform(on.astype(np.uint8), cv2.DIST_L2, 3) > s.surround * r
    where = inside & (np.asarray(ann["detail"]) >= s.least_detail)
    if "tone_shadow" in percepts:
        where &= np.asarray(percepts["tone_shadow"]) < s.shadow_from
    if not where.any():
        return []
    step = max(1.0, s.spacing * r)
    xs, ys, ix, iy = jittered_grid(h, w, step, b.jitter, rng)
    chance = draws(rng, xs.size)
    xs, ys, ix, iy, chance = _kept(where[iy, ix], xs, ys, ix, iy, chance)
    lift, beside = strand_lift(targets, r, s, percepts["orientation"], iy, ix)
    xs, ys, ix, iy, chance, lift = _kept((lift >= s.contrast) & (beside >= s.fair_from), xs, ys, ix, iy, chance, lift)
    hairy = hair_not_skin(targets.rgb, on, percepts.get("skin"), percepts.get("tone_light"),
                          targets.at(s.surround * r, borrowing=False).photo[iy, ix], s.skin_margin)
    xs, ys, ix, iy, chance, lift = _kept(hairy, xs, ys, ix, iy, chance, lift)
    if xs.size == 0:
        return []
    # the hair's painted colour at the strand, lifted by the strand's own contrast
    colours = targets.at(r, borrowing=False)
    lab = colours[iy, ix]
    lab[:, 0] = np.minimum(lab[:, 0] + s.lift * lift, 100)
    lab[:, 1:] = colours.photo[iy, ix][:, 1:]
    painted = look()
    ph, pw = painted.shape[:2]
    py, px = np.minimum((iy * ph) // h, ph - 1), np.minimum((ix * pw) // w, pw - 1)
    xs, ys, chance, lab = _kept(painted[py, px, 0] < lab[:, 0] - s.contrast, xs, ys, chance, lab)
    if xs.size == 0:
        return []
    xs, ys, chance, lab = _kept(np.argsort(chance[:, 0], kind="stable"), xs, ys, chance, lab)
    along = {"stroke_length": np.ones((h, w), np.float32), "opposing_strokes": np.zeros((h, w), np.float32)}
    grown = replace(b, segments=s.segments, curvature_memory=s.straightness)
    paths, counts, grew = trace(xs, ys, r, colours, colours, percepts["orientation"], percepts["edge_strength"],
                             ann["edge_hardness"], inside.astype(np.uint8), along, grown, chance)
    sx, sy = paths[:, 0, 0].astype(int), paths[:, 0, 1].astype(int)
    rgb = gamut_colours(lab)
    out = []
    for k in np.flatnonzero(grew):  # a strand is a line: one that cannot grow is not drawn
        pts = paths[k, :counts[k]]
        t = np.linspace(0, 1, len(pts))
        press = b.end_pressure * t + (1 - t)  # a strand tapers from a full touch to the lift-off
        widths = 2 * r * (b.width_floor + (1 - b.width_floor) * press) / long
        out.append(Stroke(first_id + len(out), b.layers, first_id + len(out), "round", pts / long, widths, press,
                          tuple(float(c) for c in rgb[k]), -1, s.opacity, rules_at(drivers, sy[k], sx[k])))
    return out
