"""Image-wide steps after the per-pixel rules: the painted value.

The rules scale each region's value (``value_scale``); a painter then checks the whole
picture: one of dark, middle and light must dominate, the other two together covering
less than half of it (docs/painter-knowledge.md §1, unequal dominant value), and the values are laid
in about nine steps, three in each mass (``value_plan.steps``). Pure functions of arrays.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .annotations import IN_MASK
from .errors import require_parameters
from .filters import blur_within
from .perception.objects import CLOTHES, HAIR

GROUPS = ("dark", "middle", "light")

#: The knowledge's parameters the value plan reads (:func:`painted_value_of`).
PARAMETERS = tuple(f"value_plan.{name}" for name in (
    "clothes_reach", "contrast", "dark_centre", "dark_range", "dominance", "drawn_gradation", "feature_reach", "ground_dark_reach",
    "hair_dark_reach", "hair_light_reach", "hair_reach", "importance_cost", "kept_importance", "key_bias",
    "key_dark_shift", "key_fallback", "key_follow", "key_reach", "massing_coherence", "massing_reach",
    "neck_light_reach", "neck_shadow_length", "skin_cost", "skin_reach", "skin_shadow_reach", "steps", "turn",
    "turn_width"))


@dataclass(frozen=True)
class Dominance:
    """What :func:`unequal_dominance` did: the dominant group, the shares before and after."""

    dominant: str
    before: dict[str, float]
    after: dict[str, float]

    def describe(self) -> str:
        pct = lambda d: " / ".join(f"{d[g]:.0%}" for g in GROUPS)  # noqa: E731
        return f"dominant value {self.dominant}: dark / middle / light {pct(self.before)} -> {pct(self.after)}"


def shares(values: np.ndarray, thresholds: tuple[float, float]) -> dict[str, float]:
    """Area share of dark (below t1), middle and light (from t2) values."""
    groups = np.digitize(values.ravel(), thresholds)
    counts = np.bincount(groups, minlength=3)[:3] / max(values.size, 1)
    return dict(zip(GROUPS, map(float, counts)))


def unequal_dominance(values: np.ndarray, thresholds: tuple[float, float], share: float,
                      weight: np.ndarray | None = None, key_bias: float = 0.0,
                      reach: float | np.ndarray = 1.0,
                      regions: np.ndarray | None = None, per_band: int = 3,
                      dark_reach: float | np.ndarray | None = None,
                      fallback: float = 0.0, lifted: np.ndarray | None = None,
                      light_reach: float | np.ndarray | None = None) -> tuple[np.ndarray, Dominance]:
    """Move values into the dominant group until it covers ``share`` of them.

    The dominant group is the one with the largest share plus ``key_bias`` for light and
    minus it for dark (a share): with ``key_bias`` -0.25 a dark group within a quarter of
    the picture of the leader's size dominates (a low key), with +0.25 a light one.

    A painter masses the unimportant areas into the dominant value and leaves the
    modelling of the centre of interest alone: each value outside the dominant band, and
    at most ``reach`` from it, costs its distance to the band times ``weight`` (e.g. higher
    on the face), and the cheapest
    move first. A moved value lands in the band's outer step (one of its ``per_band``
    equal parts, :func:`snap_to_steps`) next to where it came from, nearer ones deeper in,
    so the order among moved values is kept. Whether a value lies
    within ``reach`` is judged on ``regions`` where given (the values seen around each one),
    so that a region is moved or kept whole. Where the dark group dominates, ``dark_reach``
    (where given) takes the place of ``reach``, and where the light does, ``light_reach``:
    what may be darkened to make the dark dominate is not what may be lightened to make
    the light dominate. Where ``lifted`` is
    given (not NaN), whether a value below the band may be moved up into it is judged on
    ``lifted`` instead (the skin on its photographed lightness).

    When the leader is dark or light and, within its reach, can cover less than
    ``fallback`` of the picture, the other end of the scale dominates instead if it can
    cover more (a dark key when the light could only dominate by repainting the sitter).
    """
    if not 0.5 < share < 1:  # the other two together must cover less than half of the dominant one's
        raise ValueError("share must lie in (0.5, 1)")
    t1, t2 = thresholds
    before = shares(values, thresholds)
    dom = max(GROUPS, key=lambda g: before[g] + key_bias * {"dark": -1, "middle": 0, "light": 1}[g])
    bands = {"dark": (0.0, t1), "middle": (t1, t2), "light": (t2, 1.0)}
    seen = values if regions is None else regions
    up = seen if lifted is None else np.where(np.isnan(lifted), seen, lifted)  # what a move up is judged on

    def movable(group):
        """The values outside ``group``'s band within its reach (a dark shirt is not painted light), and their distance."""
        lo, hi = bands[group]
        dist = np.clip(lo - values, 0, None) + (np.clip(values - hi, 0, None) if group != "light" else 0)
        judged = np.clip(lo - up, 0, None) + (np.clip(seen - hi, 0, None) if group != "light" else 0)
        r = {"dark": dark_reach, "light": light_reach}.get(group)
        r = reach if r is None else r
        return (dist > 0) & (judged <= np.asarray(r, np.float32)), dist

    found = {dom: movable(dom)}
    if dom != "middle" and fallback > 0:
        other = "dark" if dom == "light" else "light"
        found[other] = movable(other)
        covers = {g: before[g] + float(np.mean(found[g][0])) for g in found}
        if covers[dom] < fallback and covers[other] > covers[dom]:
            dom = other
    need = int(np.ceil(share * values.size - before[dom] * values.size))
    if need <= 0:
        return values, Dominance(dom, before, before)
    lo, hi = bands[dom]
    within, dist = found[dom]
    below = np.clip(lo - values, 0, None)
    above = dist - below
    cost = dist * (1.0 if weight is None else weight)
    outside = np.flatnonzero(within.ravel())
    order = outside[np.argsort(cost.ravel()[outside], kind="stable")[:need]]
    moved = np.zeros(values.size, bool)
    moved[order] = True
    moved = moved.reshape(values.shape)
    out = values.copy()
    step = (hi - lo) / per_band
    for side, edge, sign in ((below, lo, 1.0), (above, hi - 1e-6, -1.0)):
        sel = moved & (side > 0)
        if sel.any():
            far = float(side[sel].max())
            out[sel] = edge + sign * step * (1 - side[sel] / far * 0.999)
    return out, Dominance(dom, before, shares(out, thresholds))


def step_values(thresholds: tuple[float, float], dark_range: float = 1.0, per_band: int = 3,
                dark_centre: float = 0.5) -> list[float]:
    """The values :func:`snap_to_steps` snaps to, dark to light, ``per_band`` in each band (nine
    at three): the middle of each of the band's equal parts, the dark band's drawn together
    to ``dark_range`` of their spread around the point ``dark_centre`` of the way up the band
    (0 its foot, 0.5 its middle, 1 its top): the shadows' narrower range of values."""
    t1, t2 = thresholds
    out = [lo + (k + 0.5) * (hi - lo) / per_band for lo, hi in ((0.0, t1), (t1, t2), (t2, 1.0))
           for k in range(per_band)]
    centre = dark_centre * t1
    out[:per_band] = [centre + dark_range * (v - centre) for v in out[:per_band]]
    return out


def snap_to_steps(values: np.ndarray, thresholds: tuple[float, float], dark_range: float = 1.0,
                  gradation: np.ndarray | float = 0.0, per_band: int = 3, dark_centre: float = 0.5) -> np.ndarray:
    """Snap values to steps, ``per_band`` in each of the dark, middle and light bands (nine
    at three; each band cut in equal parts, a value snapped to its part's step, :func:`step_values`).
    Where ``gradation`` (0..1, a map or one share) is above 0 a value moves that share of
    the way back from its step to itself: the finer gradations inside a mass, which stay
    in their band (the dark accents, a pupil or a nostril, keep their depth rather than
    being drawn together with the shadows' steps)."""
    t1, t2 = thresholds
    edges = np.array([0.0, t1, t2, 1.0])
    g = np.clip(np.digitize(values, [t1, t2]), 0, 2)
    lo, width = edges[g], (edges[g + 1] - edges[g])
    part = np.clip(np.floor((values - lo) / np.maximum(width, 1e-9) * per_band), 0, per_band - 1).astype(int)
    stepped = np.asarray(step_values(thresholds, dark_range, per_band, dark_centre), np.float64)[per_band * g + part]
    if np.any(np.asarray(gradation) > 0):
        stepped = stepped + np.asarray(gradation) * (values - stepped)
    return stepped.astype(values.dtype)


def painted_value(value: np.ndarray, value_scale: np.ndarray, thresholds: tuple[float, float], *,
                  dominance: float, weight: np.ndarray | None = None, key_bias: float = 0.0,
                  contrast: float = 0.0, reach: float | np.ndarray = 1.0, dark_range: float = 1.0,
                  coherence: float = 0.0, background: np.ndarray | None = None, hair: np.ndarray | None = None,
                  painted_range: tuple[float, float] = (0.0, 1.0),
                  gradation: np.ndarray | float = 0.0, per_band: int = 3,
                  dark_centre: float = 0.5, dark_reach: float | np.ndarray | None = None,
                  lifted: np.ndarray | None = None, fallback: float = 0.0,
                  light_reach: float | np.ndarray | None = None, turning: np.ndarray | None = None,
                  turn: float = 0.0, turn_width: float = 0.0) -> tuple[np.ndarray, Dominance]:
    """The value to paint (0..1): the percept ``value`` times ``value_scale``, spread
    away from the middle of the halftone band by ``contrast`` (0 as seen, 0.3 a third
    wider, negative narrower), with one dominant group (:func:`unequal_dominance`, its reach
    (``dark_reach`` when the dark dominates, ``light_reach`` when the light does; the other
    end of the scale below ``fallback``)
    judged on the ``background`` and the ``hair`` (masks) each seen alone at ``coherence``, a
    fraction of the long side; a lightening move on ``lifted`` where it is given; on ``turning``
    what it left alone moved ``turn`` of the way of its neighbours, seen at ``turn_width`` of the
    long side, :func:`soft_turns`), in ``per_band``
    steps a band keeping ``gradation`` of the values within them, the dark ones drawn
    together around ``dark_centre`` of the way up their band (:func:`snap_to_steps`), on the
    plan's painted range."""
    v = np.asarray(value, np.float32) * np.asarray(value_scale, np.float32)
    middle = (thresholds[0] + thresholds[1]) / 2
    v = np.clip(middle + (v - middle) * (1 + contrast), 0, 1).astype(np.float32)
    regions = None
    for whole in (background, hair):  # the background and the hair are massed whole
        if coherence > 0 and whole is not None and np.any(whole):
            regions = _seen_alone(v if regions is None else regions, whole, coherence * max(v.shape))
    massed, report = unequal_dominance(v, thresholds, dominance, weight, key_bias, reach, regions, per_band,
                                       dark_reach, fallback, lifted, light_reach)
    if turn > 0 and turning is not None and np.any(turning):
        massed = soft_turns(v, massed, turning, thresholds, turn, turn_width * max(v.shape))
    v = massed
    lo, hi = painted_range
    stepped = snap_to_steps(v, thresholds, dark_range, gradation, per_band, dark_centre)
    return (lo + (hi - lo) * stepped).astype(np.float32), report


def soft_turns(before: np.ndarray, after: np.ndarray, turning: np.ndarray, thresholds: tuple[float, float],
               share: float, sigma: float) -> np.ndarray:
    """``after`` (the values once massed, :func:`unequal_dominance`), with the values the
    massing left alone on ``turning`` (a mask: the skin) moved ``share`` of the way their
    neighbours on it were moved, seen at ``sigma`` pixels, and kept inside their own band: a
    halftone beside a light lifted into the dominant light is lifted with it, so the form
    still turns through the halftone's steps rather than stepping from the lifted light
    to the halftone left where it was (a soft turn read as a blotch)."""
    t1, t2 = thresholds
    shift = blur_within(after - before, turning, sigma)
    left = turning & (after == before)
    band = np.digitize(before, [t1, t2])
    lo = np.array([0.0, t1, t2], np.float32)[band]
    hi = np.array([t1, t2, 1.0], np.float32)[band] - 1e-4
    moved = np.clip(before + share * shift, lo, hi)
    return np.where(left, moved, after).astype(np.float32)


def _seen_alone(v: np.ndarray, region: np.ndarray, sigma: float) -> np.ndarray:
    """``v``, with the ``region`` (a mask) seen at ``sigma`` pixels (a Gaussian of the
    region's own values, the rest left out)."""
    return np.where(region, blur_within(v, region, sigma), v).astype(np.float32)


#: The photo's key as a direction on ``value_plan.key_bias``'s scale.
KEY_SIGN = {"low": -1.0, "middle": 0.0, "high": 1.0}


def key_bias(photo_key: str, parameters: dict[str, float]) -> float:
    """The style's ``value_plan.key_bias`` moved towards the photo's own key by
    ``value_plan.key_follow``: a high-key photo is painted in a light key unless the style
    says otherwise (KNOWLEDGE §1: high, middle and low key paintings use different parts of
    the scale); within -1..1."""
    b = parameters["value_plan.key_bias"] + parameters["value_plan.key_follow"] * KEY_SIGN.get(photo_key, 0.0)
    return max(-1.0, min(1.0, b))


def dark_centre(photo_key: str, parameters: dict[str, float]) -> float:
    """``value_plan.dark_centre`` moved up the dark band by ``value_plan.key_dark_shift`` for a
    high-key photo and down by it for a low-key one (KNOWLEDGE §1: high, middle and low key
    paintings use different parts of the scale; a high key's darks are light ones too);
    within 0..1."""
    c = parameters["value_plan.dark_centre"] + parameters["value_plan.key_dark_shift"] * KEY_SIGN.get(photo_key, 0.0)
    return max(0.0, min(1.0, c))


def painted_value_of(percepts: dict[str, np.ndarray], value_scale: np.ndarray, plan: dict,
                     parameters: dict[str, float], photo_value: np.ndarray | None = None) -> tuple[np.ndarray, Dominance]:
    """:func:`painted_value` of a perceived photo: the analysis plan's thresholds and painted
    range, the knowledge's ``value_plan.*`` parameters (``contrast``, ``dominance``, ``key_bias`` with
    ``key_follow`` of the photo's key: :func:`key_bias`). Moving a value into the dominant
    group costs ``1 + value_plan.importance_cost x importance + value_plan.skin_cost x skin``
    times its distance: the centre of interest and the skin keep their modelling longest; a
    value moves at most ``value_plan.massing_reach`` (on the skin and where ``importance``
    exceeds ``value_plan.kept_importance``, ``value_plan.skin_reach``; on the hair and the clothes
    at most ``value_plan.hair_reach`` and ``value_plan.clothes_reach``, on the features to be
    drawn (percept ``feature``) ``value_plan.feature_reach``): the sitter's face, hair, clothes
    and features are not repainted in another key. Where the dark dominates, the skin moves at
    most ``value_plan.skin_shadow_reach`` (0: not at all): light and shadow do not borrow
    values from each other, and the face's halftones are not painted in the dark ground's
    value (its silhouette, the jaw and the ear, kept); the background moves into it from at
    most ``value_plan.ground_dark_reach``: a light ground shows the shape of a dark figure,
    darkened it merges with the figure's dark tones; the hair, from at most
    ``value_plan.hair_dark_reach``: white or fair hair turned from the light is not painted
    in the ground's dark. Where the light dominates, the hair moves
    into it from at most ``value_plan.hair_light_reach``: lifted into a light ground's value,
    the head loses its shape against it; and the skin below the jaw (the plan's face record's
    ``jaw`` row: the chin's underside and the neck) from at most ``value_plan.neck_light_reach``,
    back to its own reach ``value_plan.neck_shadow_length`` face heights down (:func:`_under_jaw`):
    the neck in the shadow under the jaw, lifted into the face's light, loses the jaw's contour,
    and kept whole it would make the massing lift the face's own modelling instead. Whether the
    skin may be lightened into the dominant group is judged on the photo's own lightness
    (``photo_value``, CIE L*/100, where given) rather than on the value as corrected and
    scaled: massing may bring the skin up towards the value photographed, but a dark-skinned
    sitter is not painted lighter to
    make a light wall dominate. When the leading end of the scale can then cover less than
    ``value_plan.key_fallback`` of the picture and the other end more, the other end
    dominates (:func:`unequal_dominance`).
    On the skin off the features, a value the massing left alone moves
    ``value_plan.turn`` of the way its neighbours were moved, seen over
    ``value_plan.turn_width`` of the long side (:func:`soft_turns`): a soft turn beside a
    lifted light keeps its steps.
    The values are laid in ``value_plan.steps`` steps a band (the dark ones drawn together
    to ``value_plan.dark_range`` around :func:`dark_centre` of the photo's key); on the features to be drawn
    (the percept ``feature``) they keep ``value_plan.drawn_gradation`` of their gradations
    within them.
    On the background and on the hair that reach is judged on their own values seen at
    ``value_plan.massing_coherence``: each is massed whole, not with its lightest (or darkest)
    patches left behind as blobs (black hair's sheen goes into a dark mass with it, black hair
    is not painted into a light one); the figure's accents (a white collar) are judged alone."""
    require_parameters(parameters, PARAMETERS, reader="the value plan", keep="knowledge/parameters.yaml")
    vp, key = plan["value_plan"], plan["value_plan"].get("key", "middle")
    skin = np.asarray(percepts.get("skin", 0.0)) > IN_MASK
    kept = skin | (np.asarray(percepts.get("importance", 0.0)) > parameters["value_plan.kept_importance"])
    reach = np.where(kept, parameters["value_plan.skin_reach"], parameters["value_plan.massing_reach"])
    hair = None
    if "object" in percepts:  # the hair and the clothes keep their value: the figure keeps its shape
        obj = np.round(np.asarray(percepts["object"]))
        hair = obj == HAIR
        for code, name in ((HAIR, "value_plan.hair_reach"), (CLOTHES, "value_plan.clothes_reach")):
            reach = np.where(obj == code, np.minimum(reach, parameters[name]), reach)
    drawn = np.asarray(percepts.get("feature", 0.0)) > IN_MASK
    if np.any(drawn):  # the drawn features keep their values: the sitter's likeness
        reach = np.where(drawn, np.minimum(reach, parameters["value_plan.feature_reach"]), reach)
    dark_reach = np.where(skin, np.minimum(reach, parameters["value_plan.skin_shadow_reach"]), reach)
    if hair is not None:  # light hair in half shadow is not painted in a dark ground's value
        dark_reach = np.where(hair, np.minimum(dark_reach, parameters["value_plan.hair_dark_reach"]), dark_reach)
    light_reach = None if hair is None else np.where(
        hair, np.minimum(reach, parameters["value_plan.hair_light_reach"]), reach)
    face = plan.get("face") or {}
    if face.get("jaw") is not None and face.get("height"):  # the shadow under the jaw is not lit by the massing
        light_reach = _under_jaw(skin, reach if light_reach is None else light_reach, face["jaw"], face["height"],
                                 parameters["value_plan.neck_light_reach"], parameters["value_plan.neck_shadow_length"])
    ground = np.asarray(percepts["background"]) > IN_MASK if "background" in percepts else None
    if ground is not None:  # a light ground shows the shape of a dark figure; darkened, it merges with it
        dark_reach = np.where(ground, np.minimum(dark_reach, parameters["value_plan.ground_dark_reach"]), dark_reach)
    weight = (1 + parameters["value_plan.importance_cost"] * np.asarray(percepts.get("importance", 0.0))
              + parameters["value_plan.skin_cost"] * np.asarray(percepts.get("skin", 0.0)))
    return painted_value(percepts["value"], value_scale, tuple(vp["thresholds"]),
                         dominance=parameters["value_plan.dominance"], weight=weight,
                         key_bias=key_bias(key, parameters) * parameters["value_plan.key_reach"],
                         contrast=parameters["value_plan.contrast"], reach=reach,
                         background=ground,
                         hair=hair, coherence=parameters["value_plan.massing_coherence"],
                         dark_range=parameters["value_plan.dark_range"],
                         dark_centre=dark_centre(key, parameters),
                         painted_range=tuple(vp.get("painted_range", (0.0, 1.0))),
                         gradation=parameters["value_plan.drawn_gradation"]
                         * np.asarray(percepts.get("feature", 0.0), np.float32),
                         per_band=steps_per_band(parameters), dark_reach=dark_reach,
                         lifted=None if photo_value is None else np.where(skin, photo_value, np.nan),
                         fallback=parameters["value_plan.key_fallback"], light_reach=light_reach,
                         turning=skin & ~drawn, turn=parameters["value_plan.turn"],
                         turn_width=parameters["value_plan.turn_width"])


def _under_jaw(skin: np.ndarray, reach: np.ndarray, jaw: float, height: float, nearest: float,
               length: float) -> np.ndarray:
    """``reach`` on the ``skin`` below the ``jaw`` row (a fraction of the picture's height; the
    face ``height`` tall, likewise): ``nearest`` at the jaw, back to ``reach`` ``length`` face
    heights below it (the shadow the jaw casts on the neck fades down it)."""
    rows = np.arange(skin.shape[0], dtype=np.float32)[:, None] / max(skin.shape[0] - 1, 1)
    t = np.clip((rows - jaw) / (length * height), 0, 1)
    kept = nearest + t * (reach - nearest)
    return np.where(skin & (rows >= jaw), np.minimum(reach, kept), reach).astype(np.float32)


def steps_per_band(parameters: dict[str, float]) -> int:
    """``value_plan.steps``, the values painted in each of the dark, middle and light bands."""
    return int(round(parameters["value_plan.steps"]))
