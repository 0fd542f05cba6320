"""How a stroke list lays in the masses: per layer, how many strokes, how long and how wide,
how densely they cover the face's skin (and its planes, the skin away from the features),
and how many cross a gross tone mass (of their own level, or of the photo).

A painter lays the big planes of the head with few, large, long strokes inside the masses
(KNOWLEDGE §1, §7); these are the figures that say whether a stroke list does. Pure
functions of a stroke list and the percepts of its photo (``gross_tone``, ``object``,
``feature``), and each level's masses where they are given.
"""
from __future__ import annotations

import numpy as np

from kbpaint.engine.perception.objects import SKIN

from .geometry import arc_lengths, resample
from .model import StrokeList

#: Skin area the density is given per, in working pixels.
PER_AREA = 10_000
#: Skin where the feature percept is below this is a plane of the face, not a feature.
PLANE_BELOW = 0.05
#: Points sampled along each stroke to see which masses it passes.
SAMPLES = 16


def stroke_stats(strokes: StrokeList, percepts: dict[str, np.ndarray],
                 levels: list[np.ndarray] | None = None) -> list[dict]:
    """One row per layer (and a last one, ``layer`` None, for all): ``strokes``, ``length_median``
    and ``length_p90`` and ``width_median`` (working pixels), ``skin_density`` (strokes starting
    on skin per :data:`PER_AREA` px² of skin), ``plane_density`` (the same on the skin away from
    the features, where the percept ``feature`` is below :data:`PLANE_BELOW`; None without it)
    and ``crossing`` (share of strokes whose path passes more than one gross tone mass: of its
    own level's masses where ``levels`` gives them, one map per layer, coarse to fine (the
    planner's :func:`~.planner.level_masses`; the strands, drawn features and highlights, after the
    layers, against the finest), else of the photo's ``gross_tone``)."""
    gross = np.round(np.asarray(percepts["gross_tone"])).astype(int)
    h, w = gross.shape
    if levels and any(m.shape != (h, w) for m in levels):
        raise ValueError(f"the level masses are not the percepts' size {w}x{h}")
    skin = np.round(np.asarray(percepts.get("object", np.zeros((h, w))))) == SKIN
    skin_area = max(int(skin.sum()), 1)
    feature = percepts.get("feature")
    plane = skin & (np.asarray(feature) < PLANE_BELOW) if feature is not None else None
    plane_area = max(int(plane.sum()), 1) if plane is not None else 1
    scale = max(h, w)          # the percepts' own size (the stroke list may be another's)
    layer, length, width, on_skin, on_plane, crossing = (np.zeros(len(strokes.strokes), t) for t in
                                                         (int, float, float, bool, bool, bool))
    for k, s in enumerate(strokes.strokes):
        pts = s.nodes * scale
        path = np.clip(resample(pts, SAMPLES)[0].astype(int), 0, [w - 1, h - 1])
        x0, y0 = path[0]
        layer[k], length[k], width[k] = s.layer, arc_lengths(pts)[-1], np.median(s.widths) * scale
        on_skin[k], on_plane[k] = skin[y0, x0], plane is not None and plane[y0, x0]
        masses = levels[min(s.layer, len(levels) - 1)] if levels else gross
        crossing[k] = len(np.unique(masses[path[:, 1], path[:, 0]])) > 1
    rows = []
    for one in [*np.unique(layer).tolist(), None]:
        sel = layer == one if one is not None else np.ones(len(layer), bool)
        if not sel.any():
            continue
        rows.append({"layer": one, "strokes": int(sel.sum()), "length_median": round(float(np.median(length[sel])), 1),
                     "length_p90": round(float(np.percentile(length[sel], 90)), 1),
                     "width_median": round(float(np.median(width[sel])), 1),
                     "skin_density": round(PER_AREA * int(on_skin[sel].sum()) / skin_area, 2),
                     "plane_density": (round(PER_AREA * int(on_plane[sel].sum()) / plane_area, 2)
                                       if plane is not None else None),
                     "crossing": round(float(crossing[sel].mean()), 3)})
    return rows


def table(rows: list[dict]) -> str:
    head = ("layer", "strokes", "length median px", "length p90 px", "width median px",
            f"on skin per {PER_AREA:,} px²", "on its planes", "crossing a mass")
    body = [(("all" if r["layer"] is None else str(r["layer"] + 1)), f"{r['strokes']:,}", f"{r['length_median']:g}",
             f"{r['length_p90']:g}", f"{r['width_median']:g}", f"{r['skin_density']:g}",
             "—" if r["plane_density"] is None else f"{r['plane_density']:g}", f"{100 * r['crossing']:.1f}%")
            for r in rows]
    widths = [max(len(x[i]) for x in (head, *body)) for i in range(len(head))]
    return "\n".join("  ".join(v.rjust(widths[i]) for i, v in enumerate(line)) for line in (head, *body))
