"""Image-wide steps after the per-pixel rules: the painted value.

The rules scale each region's value (``value_scale``); a painter then checks the whole
picture: one of dark, middle and light must dominate, the other two together covering
less than half of it (docs/painter-knowledge.md §1, unequal dominant value), and the values are laid
in about nine steps, three in each mass. Pure functions of arrays.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

GROUPS = ("dark", "middle", "light")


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
                      weight: np.ndarray | None = None, key_bias: float = 0.0) -> tuple[np.ndarray, Dominance]:
    """Move values into the dominant group until it covers ``share`` of them.

    The dominant group is the one with the largest share plus ``key_bias`` for light and
    minus it for dark (a share): with ``key_bias`` -0.25 a dark group within a quarter of
    the picture of the leader's size dominates (a low key), with +0.25 a light one.

    A painter masses the unimportant areas into the dominant value and leaves the
    modelling of the centre of interest alone: each value outside the dominant band costs
    its distance to the band times ``weight`` (e.g. higher on the face), and the cheapest
    move first. A moved value lands in the band's outer third next to where it came from,
    nearer ones deeper in, so the order among moved values is kept.
    """
    if not 0.5 < share < 1:  # the other two together must cover less than half of the dominant one's
        raise ValueError("share must lie in (0.5, 1)")
    t1, t2 = thresholds
    before = shares(values, thresholds)
    dom = max(GROUPS, key=lambda g: before[g] + key_bias * {"dark": -1, "middle": 0, "light": 1}[g])
    need = int(np.ceil(share * values.size - before[dom] * values.size))
    if need <= 0:
        return values, Dominance(dom, before, before)
    lo, hi = {"dark": (0.0, t1), "middle": (t1, t2), "light": (t2, 1.0)}[dom]
    below = np.clip(lo - values, 0, None)
    above = np.clip(values - hi, 0, None) if dom != "light" else np.zeros_like(values)
    dist = below + above
    cost = dist * (1.0 if weight is None else weight)
    outside = np.flatnonzero(dist.ravel() > 0)
    order = outside[np.argsort(cost.ravel()[outside], kind="stable")[:need]]
    moved = np.zeros(values.size, bool)
    moved[order] = True
    moved = moved.reshape(values.shape)
    out = values.copy()
    third = (hi - lo) / 3
    for side, edge, sign in ((below, lo, 1.0), (above, hi - 1e-6, -1.0)):
        sel = moved & (side > 0)
        if sel.any():
            far = float(side[sel].max())
            out[sel] = edge + sign * third * (1 - side[sel] / far * 0.999)
    return out, Dominance(dom, before, shares(out, thresholds))


def nine_steps(values: np.ndarray, thresholds: tuple[float, float]) -> np.ndarray:
    """Snap values to nine steps, three in each of the dark, middle and light bands
    (each band cut in equal thirds, a value snapped to its third's middle)."""
    t1, t2 = thresholds
    edges = np.array([0.0, t1, t2, 1.0])
    g = np.clip(np.digitize(values, [t1, t2]), 0, 2)
    lo, width = edges[g], (edges[g + 1] - edges[g])
    third = np.clip(np.floor((values - lo) / np.maximum(width, 1e-9) * 3), 0, 2)
    return (lo + (third + 0.5) * width / 3).astype(values.dtype)


def painted_value(value: np.ndarray, value_scale: np.ndarray, thresholds: tuple[float, float], *,
                  dominance: float, weight: np.ndarray | None = None, key_bias: float = 0.0,
                  painted_range: tuple[float, float] = (0.0, 1.0)) -> tuple[np.ndarray, Dominance]:
    """The value to paint (0..1): the percept ``value`` times ``value_scale``, with one
    dominant group (:func:`unequal_dominance`), in nine steps, on the plan's painted range."""
    v = np.clip(np.asarray(value, np.float32) * np.asarray(value_scale, np.float32), 0, 1)
    v, report = unequal_dominance(v, thresholds, dominance, weight, key_bias)
    lo, hi = painted_range
    return (lo + (hi - lo) * nine_steps(v, thresholds)).astype(np.float32), report


def painted_value_of(percepts: dict[str, np.ndarray], value_scale: np.ndarray, plan: dict,
                     parameters: dict[str, float]) -> tuple[np.ndarray, Dominance]:
    """:func:`painted_value` of a perceived photo: the analysis plan's thresholds and painted
    range, the knowledge's ``value_plan.*`` parameters. Moving a value into the dominant
    group costs ``1 + value_plan.importance_cost x importance + value_plan.skin_cost x skin``
    times its distance: the centre of interest and the skin keep their modelling longest."""
    vp = plan["value_plan"]
    weight = (1 + parameters["value_plan.importance_cost"] * np.asarray(percepts.get("importance", 0.0))
              + parameters["value_plan.skin_cost"] * np.asarray(percepts.get("skin", 0.0)))
    return painted_value(percepts["value"], value_scale, tuple(vp["thresholds"]),
                         dominance=parameters["value_plan.dominance"], weight=weight,
                         key_bias=parameters["value_plan.key_bias"] * parameters["value_plan.key_reach"],
                         painted_range=tuple(vp.get("painted_range", (0.0, 1.0))))
