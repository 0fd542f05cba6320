"""A stroke's colour: the photo seen at the brush's size, adjusted by the annotations
(:class:`Targets`), what a receding background merges into (:func:`broad_colours`), a
palette's pull (:func:`palette_colours`) and the greying that keeps a colour inside sRGB
(:func:`gamut_colours`). Pure functions of arrays and the brush's parameters (:mod:`.brush`),
shared by the layers (:mod:`.planner`) and the drawing (:mod:`.drawing`).
"""
from __future__ import annotations

from typing import Mapping

import cv2
import numpy as np

from kbpaint.engine.annotations import IN_MASK
from kbpaint.engine.colour import WARM_AXIS
from kbpaint.engine.filters import blur, blur_within

from .brush import Brush


#: The least blur (Gaussian sigma, pixels) any view of the photo takes: below it the blur
#: leaves the pixels as they are.
SHARPEST = 0.5


def to_lab(rgb):
    """CIELAB of float sRGB."""
    return cv2.cvtColor(np.ascontiguousarray(rgb, np.float32), cv2.COLOR_RGB2Lab)


def gamut_colours(lab: np.ndarray) -> np.ndarray:
    """The sRGB colours (n, 3) of CIELAB colours ``lab`` (n, 3) with their value and hue kept:
    a colour outside sRGB (a dark, vivid orange, say) loses chroma until it fits, the way a
    painter greys a colour to darken it, rather than having its channels clipped, which
    would change its value."""
    lab = np.ascontiguousarray(lab, np.float32).reshape(-1, 1, 3)
    if len(lab) == 0:
        return np.zeros((0, 3), np.float32)
    out = cv2.cvtColor(lab, cv2.COLOR_Lab2RGB).reshape(-1, 3)
    out_of = ~_fits(lab)
    if out_of.any():
        far = lab[out_of]
        lo, hi = np.zeros(len(far)), np.ones(len(far))

        def greyed(share):  # the colours with this share of their chroma
            scale = np.ones(far.shape, np.float32)
            scale[..., 1:] = share[:, None, None]
            return far * scale

        for _ in range(12):  # bisection on the chroma's share
            mid = (lo + hi) / 2
            fits = _fits(greyed(mid))
            lo, hi = np.where(fits, mid, lo), np.where(fits, hi, mid)
        out[out_of] = cv2.cvtColor(greyed(lo), cv2.COLOR_Lab2RGB).reshape(-1, 3)
    return out


_WHITE = cv2.cvtColor(np.ones((1, 1, 3), np.float32), cv2.COLOR_RGB2XYZ).ravel()  # sRGB's white, CIE XYZ


def _fits(lab: np.ndarray) -> np.ndarray:
    """Whether each CIELAB colour of ``lab`` (n, 1, 3) lies inside sRGB. Judged on its linear
    RGB, unclipped: OpenCV's CIELAB to RGB conversion clips each channel to 0..1."""
    fy = (lab[..., 0] + 16) / 116
    f = np.stack([fy + lab[..., 1] / 500, fy, fy - lab[..., 2] / 200], axis=-1)
    edge = 6 / 29  # CIELAB's cube root gives way to a line below this
    xyz = np.where(f > edge, f ** 3, 3 * edge ** 2 * (f - 4 / 29)) * _WHITE
    rgb = cv2.cvtColor(xyz.astype(np.float32), cv2.COLOR_XYZ2RGB).reshape(-1, 3)
    return (rgb.min(axis=1) >= -1e-4) & (rgb.max(axis=1) <= 1 + 1e-4)


class Targets:
    """The colours to paint at any brush size (:meth:`at`): the photo seen at that size,
    adjusted by the annotations. Only the blurs are whole images; the adjustments are worked
    out at the pixels a layer looks at (its strokes' starts and the nodes they grow through),
    a few per cent of the image.

    Value: ``painted_value`` seen at that size. Chroma: times ``chroma_scale``, raised
    in the core by ``core_emphasis`` (``colour.core_chroma``), at most ``colour.most_chroma``
    times the photo's; hue pushed along the
    warm-cool axis by ``temperature`` (``colour.temperature_shift``), the part of it that
    greys the pixel's own colour taking off at most ``colour.shift_reach`` of its chroma
    (:func:`shifted`). ``borrowed_colour``
    moves a* and b* towards ``borrow`` (the clothing's colour, else the background's) by
    ``colour.borrowing``: shadows on planes turning down, their chroma raised to at most
    ``colour.pulled_chroma`` times their own. ``background_treatment`` then
    moves the hue and chroma towards ``broad`` (:func:`broad_colours`, its chroma times
    ``background.broad_chroma``) by ``background.merge``: the background recedes, in the value the plan gave it. On the
    ``skin`` (a 0..1 map), a colour keeps at least ``colour.skin_chroma`` times the photo's
    chroma, or of the lit skin's (its median where ``light`` holds) if that is less, its
    hue kept: a shadow is greyed, not dirtied, and no stronger than the light. On the
    features to be drawn (``feature``, a 0..1 map) the share is at least ``colour.feature_chroma``
    of the photo's own chroma, whatever the lit skin's: a lid's colour is drawn, not greyed.
    On the ``hair`` (a 0..1 map) the share is ``colour.hair_chroma`` of the photo's own
    chroma: the hair's shadow is greyed, its colour kept. On the ``teeth`` (a 0..1 map) the
    photo and the painted value are those seen over the teeth alone within
    ``colour.teeth_mass`` of the long side: they are painted as one light shape.
    """

    def __init__(self, rgb: np.ndarray, ann: Mapping[str, np.ndarray], b: Brush, borrow: np.ndarray | None,
                 broad: _Blurred, skin: np.ndarray | None = None, light: np.ndarray | None = None,
                 feature: np.ndarray | None = None, hair: np.ndarray | None = None,
                 teeth: np.ndarray | None = None):
        self.rgb, self.ann, self.b, self.broad = rgb, ann, b, broad
        self.value = np.ascontiguousarray(ann["painted_value"], np.float32)
        self.borrow = None if borrow is None else np.asarray(borrow, np.float32)
        # the least chroma: a share of the photo's (a map), where it is of the photo's own
        # chroma (the features, the hair), and the lit skin's chroma that caps it elsewhere
        self.least = None
        none = np.zeros(rgb.shape[:2], bool)
        on = none if skin is None else np.asarray(skin) > IN_MASK
        drawn = on & (np.asarray(feature) > IN_MASK) if feature is not None and b.feature_chroma > 0 else none
        on_hair = (np.asarray(hair) > IN_MASK) & ~on if hair is not None and b.hair_chroma > 0 else none
        share = np.where(drawn, max(b.feature_chroma, b.skin_chroma), b.skin_chroma * on)
        share = np.where(on_hair, b.hair_chroma, share).astype(np.float32)
        if share.any():
            lit = on & (np.asarray(light) > IN_MASK) if light is not None else on
            lab = _lab_at(rgb, *np.nonzero(lit if lit.any() else on))
            capped = float(np.median(np.hypot(lab[:, 1], lab[:, 2]))) if len(lab) else np.inf
            self.least = (share, drawn | on_hair, capped)
        self._last: tuple[float, _Blurred, np.ndarray] | None = None
        # the teeth as one shape: the photo and the painted value seen over the teeth alone
        self.teeth = None
        on_teeth = none if teeth is None or b.teeth_mass <= 0 else np.asarray(teeth) > IN_MASK
        if on_teeth.any():
            s = b.teeth_mass * max(rgb.shape[:2])
            self.teeth = (on_teeth, blur_within(rgb, on_teeth, s), blur_within(self.value, on_teeth, s))

    def at(self, sigma: float, *, borrowing: bool = True) -> "Colours":
        """The CIELAB colours to paint with a brush that sees the photo blurred by ``sigma``
        pixels (:func:`~kbpaint.engine.filters.blur`: a wide blur is taken on a reduced copy, so
        its cost stays linear in pixels), as :class:`Colours` (taken at the pixels asked
        for); ``borrowing`` False leaves out the colour borrowed from below (drawn features,
        highlights)."""
        return Colours(self, *self._seen(max(SHARPEST, sigma)), borrowing)

    def photo_lightness(self, sigma: float, iy, ix) -> np.ndarray:
        """CIE L* of the photo itself, unadjusted, at pixels ``iy``, ``ix``, as a brush that sees
        it blurred by ``sigma`` pixels sees it."""
        return self._seen(max(SHARPEST, sigma))[0][iy, ix][:, 0]

    def paint_at(self, iy, ix, photo: np.ndarray, value: np.ndarray, borrowing: bool) -> np.ndarray:
        """CIELAB (n, 3) to paint at pixels ``iy``, ``ix``, the photo there seen as ``photo``
        (CIELAB, n x 3) and the painted value seen as ``value`` (0..1)."""
        b, ann = self.b, self.ann
        chroma = np.minimum(ann["chroma_scale"][iy, ix] * (1 + b.core_chroma * ann["core_emphasis"][iy, ix]),
                            b.most_chroma)
        own = _lab_at(self.rgb, iy, ix)
        if self.teeth is not None:  # on the teeth, their shape's colour and value, not each tooth's
            on, rgb, value_seen = self.teeth
            at = on[iy, ix]
            if at.any():
                photo, value = np.array(photo, np.float32), np.array(value, np.float32)
                photo[at] = own[at] = _lab_at(rgb, iy[at], ix[at])
                value[at] = value_seen[iy[at], ix[at]]
        own = own[:, 1:] * chroma[:, None]  # the bound is judged on each pixel's own colour
        shift = shifted(own, b.temperature_shift * ann["temperature"][iy, ix][:, None] * WARM_AXIS, b.shift_reach) - own
        lab = np.array(photo, np.float32)
        lab[:, 0] = value * 100
        ab = [lab[:, c] * chroma + shift[:, c - 1] for c in (1, 2)]
        if borrowing and self.borrow is not None:
            most = b.pulled_chroma * np.hypot(*ab)
            t = b.borrowing * np.asarray(ann["borrowed_colour"][iy, ix], np.float32)
            ab = [(1 - t) * ab[i] + t * self.borrow[i] for i in (0, 1)]
            kept = _kept_below(*ab, most)
            ab = [x * kept for x in ab]
        seen = np.hypot(lab[:, 1], lab[:, 2]) if self.least is not None else None  # the photo's chroma, this size
        t = b.merge * np.asarray(ann["background_treatment"][iy, ix], np.float32)
        broad = self.broad[iy, ix][:, 1:] * b.broad_chroma
        for c in (1, 2):
            lab[:, c] = (1 - t) * ab[c - 1] + t * broad[:, c - 1]
        if seen is not None:  # the skin keeps its flesh, the hair its colour
            share, of_own, lit = self.least  # a drawn feature and the hair keep their share of the photo's own chroma
            least = share[iy, ix] * np.where(of_own[iy, ix], seen, np.minimum(seen, lit))
            raised = np.maximum(1, least / np.maximum(np.hypot(lab[:, 1], lab[:, 2]), 1e-3))
            lab[:, 1] *= raised
            lab[:, 2] *= raised
        return lab

    def _seen(self, s: float) -> tuple["_Blurred", np.ndarray]:
        """The photo and the painted value blurred by ``s`` pixels; the last pair is kept, for
        a layer asks for its brush's view twice (:meth:`at`, :meth:`photo_lightness`)."""
        if self._last is None or self._last[0] != s:
            self._last = (s, _Blurred(blur(self.rgb, s)), blur(self.value, s))
        return self._last[1:]


def _lab_at(rgb: np.ndarray, iy, ix) -> np.ndarray:
    """CIELAB (n, 3) of float sRGB ``rgb`` at pixel rows ``iy`` and columns ``ix``."""
    picked = rgb[np.atleast_1d(iy), np.atleast_1d(ix)]
    return to_lab(picked[:, None])[:, 0] if len(picked) else np.zeros((0, 3), np.float32)


class _Blurred:
    """A blurred photo (float sRGB): ``[iy, ix]`` is its CIELAB (n, 3) at those pixels."""

    def __init__(self, rgb: np.ndarray):
        self.rgb = rgb

    def __getitem__(self, where) -> np.ndarray:
        return _lab_at(self.rgb, *where)


class Colours:
    """The colours to paint with one brush (:meth:`Targets.at`), worked out only at the
    pixels asked for: ``colours[iy, ix]`` is CIELAB (n, 3) at pixel rows ``iy`` and columns
    ``ix`` (integer arrays). :meth:`capped` caps the lightness at some pixels."""

    def __init__(self, targets: Targets, photo: _Blurred, value: np.ndarray, borrowing: bool,
                 caps: tuple[np.ndarray, np.ndarray] | None = None):
        self.targets, self.photo, self.value, self.borrowing, self.caps = targets, photo, value, borrowing, caps

    def __getitem__(self, where) -> np.ndarray:
        iy, ix = (np.atleast_1d(np.asarray(i, np.intp)) for i in where)
        lab = self.targets.paint_at(iy, ix, self.photo[iy, ix], self.value[iy, ix], self.borrowing)
        if self.caps is not None:
            flat, most = self.caps
            at = np.minimum(np.searchsorted(flat, iy * self.value.shape[1] + ix), len(flat) - 1)
            hit = flat[at] == iy * self.value.shape[1] + ix
            lab[hit, 0] = np.minimum(lab[hit, 0], most[at[hit]])
        return lab

    def capped(self, iy, ix, lightness) -> "Colours":
        """These colours (uncapped) with L* at most ``lightness`` at pixels ``iy``, ``ix``."""
        flat, first = np.unique(np.asarray(iy, np.intp) * self.value.shape[1] + np.asarray(ix, np.intp),
                                return_index=True)
        return Colours(self.targets, self.photo, self.value, self.borrowing,
                       (flat, np.asarray(lightness, np.float32)[first]) if flat.size else None)


def _kept_below(a: np.ndarray, b: np.ndarray, most: np.ndarray) -> np.ndarray:
    """The factor that brings the colours of CIELAB ``a``, ``b`` to at most chroma ``most``."""
    return np.minimum(1, most / np.maximum(np.hypot(a, b), 1e-6))


def shifted(ab: np.ndarray, shift: np.ndarray, reach: float) -> np.ndarray:
    """CIELAB a*, b* moved by ``shift``, its part against the colour's own hue (the part that
    greys it) at most ``reach`` times the colour's chroma: a greyed flesh shadow is cooled
    towards violet or green and stays flesh, rather than being pushed through grey to blue.
    The rest of the shift (across the hue, or with it) is kept whole."""
    chroma = np.linalg.norm(ab, axis=-1, keepdims=True)
    hue = ab / np.maximum(chroma, 1e-6)
    along = (shift * hue).sum(axis=-1, keepdims=True)
    kept = np.maximum(along, -reach * chroma)
    return (ab + shift + (kept - along) * hue).astype(ab.dtype)


def broad_colours(rgb: np.ndarray, b: Brush) -> _Blurred:
    """The photo seen at ``background.merge_sees`` radii of the largest brush: what a receding
    background merges into, its hue and chroma (:class:`Targets` reduces the chroma to
    ``background.broad_chroma``). Its value stays the plan's: the background greys and
    simplifies, the one dominant value holds."""
    s = max(SHARPEST, b.radius(0, max(rgb.shape[:2])) * b.merge_sees)
    return _Blurred(blur(rgb, s))


def palette_colours(lab: np.ndarray, choices: np.ndarray, pull: float, window: float,
                    reach: float, most: float = np.inf) -> tuple[np.ndarray, np.ndarray]:
    """Strokes' colours (n, 3, CIELAB) from a palette (``choices``), value first: for each,
    among the palette colours within ``window`` L* of its value (else all), the one nearest in
    hue and chroma; the stroke keeps its value and moves towards that colour's a*, b* by
    ``pull`` times exp(-(distance / reach)^2), so that a palette colour far from what the
    photo shows (a purple for a grey) barely pulls; its chroma ends at most ``most`` times
    its own (``colour.pulled_chroma``: the pull does not saturate what the rules greyed).
    Returns the colours and the indices of the palette colours chosen (-1 for an empty
    palette)."""
    out = np.array(lab, np.float32).reshape(-1, 3)
    if len(choices) == 0:
        return out, np.full(len(out), -1)
    near = np.abs(choices[None, :, 0] - out[:, None, 0]) <= window
    pool = near | ~near.any(axis=1, keepdims=True)
    dist = np.where(pool, np.linalg.norm(choices[None, :, 1:] - out[:, None, 1:], axis=2), np.inf)
    k = np.argmin(dist, axis=1)
    nearest = dist[np.arange(len(k)), k]
    w = pull * np.exp(-(nearest / reach) ** 2).astype(np.float64)
    own = np.hypot(out[:, 1], out[:, 2])
    out[:, 1:] = (1 - w).astype(np.float32)[:, None] * out[:, 1:] + w.astype(np.float32)[:, None] * choices[k, 1:]
    if np.isfinite(most):
        out[:, 1:] *= _kept_below(out[:, 1], out[:, 2], most * own)[:, None]
    return out, k


def palette_lab(colours) -> np.ndarray:
    pal = np.asarray(list(colours or []), np.float32).reshape(-1, 3)
    return to_lab(pal.reshape(-1, 1, 3)).reshape(-1, 3) if len(pal) else np.zeros((0, 3), np.float32)
