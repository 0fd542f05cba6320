"""Tone: lightness, the value-clumping correction, the nine fine values nested in the three
gross masses (the squint and the masses themselves: :mod:`kbpaint.engine.masses`), the value
plan and the six tone types.

All functions are pure functions of arrays; sizes are fractions of the image's long
side, so the same settings give the same maps at any resolution.
"""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from ..filters import blur
from .settings import Perception

SHADOW, HALFTONE, LIGHT = 0, 1, 2
MASS_NAMES = ("shadow", "halftone", "light")


def lightness(rgb: np.ndarray) -> np.ndarray:
    """CIE L* of sRGB pixels, scaled to [0, 1]."""
    lab = cv2.cvtColor(np.ascontiguousarray(rgb, np.float32), cv2.COLOR_RGB2Lab)
    return np.clip(lab[..., 0] / 100.0, 0, 1)


def correct_clumping(value: np.ndarray, *, strength: float, detail_side: str, detail_scale: float,
                     darks_below: float, lights_above: float, mask: np.ndarray | None = None,
                     anchor: np.ndarray | None = None, kept: float = 0.0,
                     lights_kept: float = 0.0) -> np.ndarray:
    """Stretch values the camera clumped, and recover detail on one side only.

    The value moves ``strength`` of the way to its rank among the figure's values
    (histogram equalisation spreads what piles up at the extremes into the middle), and
    the whole picture then moves back by ``kept`` times the move of the median value of
    ``anchor`` (the sitter's skin): the correction stretches the values around the
    complexion and keeps it, rather than lightening a dark complexion among darker hair
    and clothing or darkening a fair one among lighter whites. Where that lifts the lighter
    half of ``anchor`` above the photo's own value, ``lights_kept`` of the lift is taken
    back (with the complexion kept there is no lift at the median itself): the camera has
    already piled the lit skin up towards white, and the correction is there to undo
    that, not to add to it. Then local detail (value
    minus its surroundings at ``detail_scale``, a fraction of the long side) is amplified
    by ``strength`` in the darks (``detail_side='darks'``: fully below ``darks_below``,
    fading out by 0.5) or the lights (fully above ``lights_above``, fading in from 0.5),
    never both.
    """
    if not 0 <= strength <= 1:
        raise ValueError("strength must lie in [0, 1]")
    if detail_side not in ("darks", "lights"):
        raise ValueError("detail_side is 'darks' or 'lights'")
    sample = value[mask] if mask is not None and mask.any() else value.ravel()
    hist, edges = np.histogram(sample, bins=256, range=(0, 1))
    cdf = np.cumsum(hist) / max(hist.sum(), 1)
    out = value + strength * (np.interp(value, edges[1:], cdf) - value)
    if anchor is not None and anchor.any():
        median = float(np.median(value[anchor]))
        out -= strength * kept * (float(np.interp(median, edges[1:], cdf)) - median)
        lights = anchor & (value > median)
        out[lights] -= lights_kept * np.maximum(out[lights] - value[lights], 0)
    sigma = max(1.0, detail_scale * max(value.shape))
    detail = value - blur(value.astype(np.float32), sigma)
    side = 1 - _smoothstep(darks_below, 0.5, value) if detail_side == "darks" else _smoothstep(0.5, lights_above, value)
    return np.clip(out + strength * detail * side, 0, 1).astype(np.float32)


def _smoothstep(a: float, b: float, x: np.ndarray) -> np.ndarray:
    """0 below ``a``, 1 above ``b``, a smooth step between (a hard one where they meet)."""
    if b <= a:
        return (x >= a).astype(np.float32)
    t = np.clip((x - a) / (b - a), 0, 1)
    return t * t * (3 - 2 * t)


def three_class_otsu(values: np.ndarray, nbins: int = 128) -> tuple[float, float]:
    """The two thresholds of a three-class Otsu (Liao, Chen and Chung 2001; the same result
    as scikit-image's ``threshold_multiotsu(values, classes=3, nbins=nbins)``): the histogram's
    bin centres at which the between-class variance is largest, over every pair of cuts."""
    lo, hi = float(values.min()), float(values.max())
    hist, edges = np.histogram(values, bins=nbins, range=(lo, hi))
    centres = (edges[:-1] + edges[1:]) / 2
    p = hist.astype(np.float64)
    m = p * centres
    cp, cm = np.concatenate([[0.0], np.cumsum(p)]), np.concatenate([[0.0], np.cumsum(m)])

    def score(a, b):  # a class of the bins a..b-1: its weight times its mean squared
        w = cp[b] - cp[a]
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(w > 0, (cm[b] - cm[a]) ** 2 / w, 0.0)

    i, j = np.meshgrid(np.arange(nbins), np.arange(nbins), indexing="ij")
    total = score(0, i + 1) + score(i + 1, j + 1) + score(j + 1, nbins)
    total[j <= i] = -np.inf
    a, b = np.unravel_index(int(np.argmax(total)), total.shape)
    return float(centres[a]), float(centres[b])


def _three_levels(values: np.ndarray) -> tuple[float, float]:
    """Two thresholds splitting ``values`` into three classes (multi-Otsu; terciles if degenerate)."""
    if values.size >= 16 and np.ptp(values) > 1e-3:
        t = three_class_otsu(values)
        if t[1] > t[0]:
            return t
    q = np.quantile(values, [1 / 3, 2 / 3]) if values.size else np.array([1 / 3, 2 / 3])
    return float(q[0]), float(q[1]) if q[1] > q[0] else float(q[0]) + 1e-3


@dataclass
class ValuePlan:
    """How the source's tones divide into masses (editable in the plan file)."""

    thresholds: tuple[float, float]            # squinted value splitting shadow | halftone | light
    key: str                                   # high | middle | low
    dominant: str                              # dark | middle | light: the largest mass of the figure
    shares: dict[str, float]                   # area share of each mass in the figure
    painted_range: tuple[float, float] = (0.0, 1.0)  # where the source's 0..1 lands: re-centre / rescale

    @property
    def bands(self) -> dict[str, tuple[float, float]]:
        """Value range of each mass: adjacent, never overlapping (light and shadow do not borrow)."""
        t1, t2 = self.thresholds
        return {"shadow": (0.0, t1), "halftone": (t1, t2), "light": (t2, 1.0)}


def value_plan(squinted: np.ndarray, figure: np.ndarray | None = None,
               *, key_bounds: tuple[float, float], thresholds: tuple[float, float] | None = None,
               painted_range: tuple[float, float] = (0.0, 1.0)) -> ValuePlan:
    """Thresholds of the three masses (multi-Otsu on the figure's squinted values unless
    given), the key (median figure value below ``key_bounds[0]`` low, above
    ``key_bounds[1]`` high) and the dominant value (the mass with the largest share of the figure)."""
    fig = squinted[figure] if figure is not None and figure.any() else squinted.ravel()
    t1, t2 = thresholds if thresholds is not None else _three_levels(fig)
    masses = np.digitize(fig, [t1, t2])
    shares = {name: float(np.mean(masses == i)) for i, name in enumerate(MASS_NAMES)}
    median = float(np.median(fig))
    key = "high" if median > key_bounds[1] else "low" if median < key_bounds[0] else "middle"
    dominant = ("dark", "middle", "light")[int(np.argmax([shares[n] for n in MASS_NAMES]))]
    return ValuePlan((float(t1), float(t2)), key, dominant, shares, painted_range)


def fine_values(fine: np.ndarray, gross: np.ndarray) -> np.ndarray:
    """Nine values nested in the gross masses: 3 x mass + (0, 1, 2) by the finer value within the mass."""
    out = np.zeros(gross.shape, np.uint8)
    for m in (SHADOW, HALFTONE, LIGHT):
        inside = gross == m
        t = _three_levels(fine[inside]) if inside.any() else (0.0, 1.0)
        out[inside] = 3 * m + np.digitize(fine[inside], t)
    return out


def class_values(fine: np.ndarray, fine_map: np.ndarray, plan: ValuePlan) -> np.ndarray:
    """The value of each of the nine classes, as a per-pixel map.

    A class's value is the mean fine value of its pixels, clamped into its mass's band
    and kept in order within the mass, so that no class of the light mass is darker
    than one of the halftone or the shadow mass; then the plan's ``painted_range``
    re-centres and rescales the tonal space (source 0 and 1 land on its two ends).
    """
    table = np.zeros(9, np.float32)
    for m, name in enumerate(MASS_NAMES):
        lo, hi = plan.bands[name]
        prev = lo
        for s in range(3):
            sel = fine_map == 3 * m + s
            v = float(fine[sel].mean()) if sel.any() else lo + (s + 0.5) * (hi - lo) / 3
            prev = table[3 * m + s] = float(np.clip(v, max(lo, prev), hi))
    lo, hi = plan.painted_range
    return (lo + (hi - lo) * table)[fine_map]


def tone_types(value: np.ndarray, squinted: np.ndarray, chroma: np.ndarray, plan: ValuePlan,
               settings: Perception, *, surface: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """Memberships in [0, 1] of the six tone types, and of the core (``settings``: the
    ``perception.*`` parameters, knowledge/perception.yaml).

    light / halftone / shadow: soft versions of the gross masses (``tone_transition`` in
    value either side of each threshold). cast_shadow: shadow within a mass size of a
    *hard* shadow-to-light boundary (light and shadow values both within
    ``hard_edge_radius``, and a steep fine-scale gradient between them).
    reflected_light: shadow lighter than the shadow around it, fully at
    ``reflected_lift``. highlight: small (``highlight_size``), near-white
    (``highlight_value``), low-chroma (below ``highlight_chroma``) spots standing
    ``highlight_contrast`` above their surroundings (a white top-hat of the value).
    core: halftone next to the shadow mass, fading with the distance to it over
    ``core_width``; only on ``surface`` when given.
    """
    mass_size = settings.mass_size
    t1, t2 = plan.thresholds
    d = settings.tone_transition
    shadow = 1 - _smoothstep(t1 - d, t1 + d, squinted)
    light = _smoothstep(t2 - d, t2 + d, squinted)
    halftone = np.clip(1 - shadow - light, 0, 1)
    size = max(value.shape)
    r = max(1, int(round(settings.hard_edge_radius * size)))
    disk = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))
    near_light = cv2.dilate(squinted, disk) > t2
    near_shadow = cv2.erode(squinted, disk) < t1
    gx = cv2.Sobel(value, cv2.CV_32F, 1, 0, ksize=3)
    gy = cv2.Sobel(value, cv2.CV_32F, 0, 1, ksize=3)
    steep = np.hypot(gx, gy) / 8 * r > 0.5 * (t2 - t1)
    hard = (near_light & near_shadow & steep).astype(np.uint8)
    reach = max(1.0, mass_size * size)
    dist = cv2.distanceTransform(1 - hard, cv2.DIST_L2, 5)
    cast = shadow * np.exp(-dist / reach) * (hard.any())
    if surface is not None:
        cast = cast * surface
    sigma = max(1.0, mass_size * size)
    w = blur(shadow, sigma)
    local = blur(value * shadow, sigma) / np.maximum(w, 1e-3)
    reflected = shadow * np.clip((value - local) / settings.reflected_lift, 0, 1)
    rh = max(1, int(round(settings.highlight_size * size)))
    small = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * rh + 1, 2 * rh + 1))
    tophat = value - cv2.morphologyEx(value, cv2.MORPH_OPEN, small)
    hc, hv = settings.highlight_contrast, settings.highlight_value
    highlight = (np.clip((tophat - hc) / (2 * hc), 0, 1) * _smoothstep(hv - 0.08, hv + 0.08, value)
                 * (1 - np.clip(chroma / settings.highlight_chroma, 0, 1)))
    # the core: halftone on the turn into the shadow mass, fading over a core width
    to_shadow = cv2.distanceTransform((squinted >= t1).astype(np.uint8), cv2.DIST_L2, 5)
    core = halftone * np.exp(-to_shadow / max(1.0, settings.core_width * size)) * (squinted < t2)
    if surface is not None:
        core = core * surface
    return {k: v.astype(np.float32) for k, v in (("light", light), ("halftone", halftone), ("shadow", shadow),
                                                  ("cast_shadow", cast), ("reflected_light", reflected),
                                                  ("highlight", highlight), ("core", core))}


def shadow_contrast(value: np.ndarray, tones: dict[str, np.ndarray], skin: np.ndarray) -> float:
    """How much darker the skin's shadow side is than its lit side: 1 - mean shadow value /
    mean light value, weighted by the tone memberships; 0 without a lit and a shadowed side."""
    w_light, w_shadow = tones["light"] * skin, tones["shadow"] * skin
    if w_light.sum() < 1 or w_shadow.sum() < 1:
        return 0.0
    light = float((value * w_light).sum() / w_light.sum())
    shadow = float((value * w_shadow).sum() / w_shadow.sum())
    return round(float(np.clip(1 - shadow / max(light, 1e-6), 0, 1)), 4)
