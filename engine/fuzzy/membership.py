"""Membership functions, by the names scikit-fuzzy and MATLAB's toolbox give them.

Each is a pure, vectorised function of an array ``x`` and its parameters, giving the
same values as ``skfuzzy.membership`` (tested). :data:`MEMBERSHIP` describes each one's
parameters, so that a knowledge file can be checked before anything is evaluated:
which parameters are positions on the variable's range (they must lie on it, in
order) and which are widths or slopes.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import numpy as np


def _rise(x, a, b):
    """0 before a, linear to 1 at b (a step at b when a == b)."""
    if a == b:
        return (x >= b).astype(np.float64)
    return (x - a) / (b - a)


def _fall(x, c, d):
    if c == d:
        return (x <= c).astype(np.float64)
    return (d - x) / (d - c)


def trimf(x, a, b, c):
    y = np.minimum(_rise(x, a, b), _fall(x, b, c))
    return np.clip(y, 0.0, 1.0, out=y)


def trapmf(x, a, b, c, d):
    y = np.minimum(_rise(x, a, b), _fall(x, c, d))
    return np.clip(y, 0.0, 1.0, out=y)


def gaussmf(x, mean, sigma):
    return np.exp(-((x - mean) ** 2) / (2.0 * sigma**2))


def gauss2mf(x, mean1, sigma1, mean2, sigma2):
    return np.where(x <= mean1, gaussmf(x, mean1, sigma1),
                    np.where(x > mean2, gaussmf(x, mean2, sigma2), 1.0))


def gbellmf(x, a, b, c):
    return 1.0 / (1.0 + np.abs((x - c) / a) ** (2.0 * b))


def sigmf(x, b, c):
    return 1.0 / (1.0 + np.exp(-c * (x - b)))


def dsigmf(x, b1, c1, b2, c2):
    return sigmf(x, b1, c1) - sigmf(x, b2, c2)


def psigmf(x, b1, c1, b2, c2):
    return sigmf(x, b1, c1) * sigmf(x, b2, c2)


def smf(x, a, b):
    t = np.clip((x - a) / (b - a), 0.0, 1.0)
    return np.where(t <= 0.5, 2.0 * t * t, 1.0 - 2.0 * (1.0 - t) ** 2)


def zmf(x, a, b):
    t = np.clip((x - a) / (b - a), 0.0, 1.0)
    return np.where(t < 0.5, 1.0 - 2.0 * t * t, 2.0 * (1.0 - t) ** 2)


def pimf(x, a, b, c, d):
    return np.minimum(smf(x, a, b), zmf(x, c, d))


@dataclass(frozen=True)
class MembershipSpec:
    """What a membership function's parameters mean, for validation and display."""

    function: Callable
    params: tuple[str, ...]
    positions: tuple[int, ...]      # indices of parameters that are points on the range
    ordered: tuple[int, ...]        # positions that must be non-decreasing, in this order
    strict: bool = False            # ``ordered`` must increase strictly
    positive: tuple[int, ...] = ()  # widths that must be > 0
    nonzero: tuple[int, ...] = ()   # slopes that must be != 0

    @property
    def arity(self) -> int:
        return len(self.params)


MEMBERSHIP: dict[str, MembershipSpec] = {
    "trimf": MembershipSpec(trimf, ("a", "b", "c"), (0, 1, 2), (0, 1, 2)),
    "trapmf": MembershipSpec(trapmf, ("a", "b", "c", "d"), (0, 1, 2, 3), (0, 1, 2, 3)),
    "gaussmf": MembershipSpec(gaussmf, ("mean", "sigma"), (0,), (), positive=(1,)),
    "gauss2mf": MembershipSpec(gauss2mf, ("mean1", "sigma1", "mean2", "sigma2"), (0, 2), (0, 2),
                               positive=(1, 3)),
    "gbellmf": MembershipSpec(gbellmf, ("width", "slope", "centre"), (2,), (), positive=(0, 1)),
    "sigmf": MembershipSpec(sigmf, ("centre", "slope"), (0,), (), nonzero=(1,)),
    "dsigmf": MembershipSpec(dsigmf, ("centre1", "slope1", "centre2", "slope2"), (0, 2), (),
                             nonzero=(1, 3)),
    "psigmf": MembershipSpec(psigmf, ("centre1", "slope1", "centre2", "slope2"), (0, 2), (),
                             nonzero=(1, 3)),
    "pimf": MembershipSpec(pimf, ("a", "b", "c", "d"), (0, 1, 2, 3), (0, 1, 2, 3), strict=True),
    "smf": MembershipSpec(smf, ("a", "b"), (0, 1), (0, 1), strict=True),
    "zmf": MembershipSpec(zmf, ("a", "b"), (0, 1), (0, 1), strict=True),
}


def parameter_problems(name: str, params: list[float], lo: float, hi: float) -> list[tuple[int, str]]:
    """Problems with a term's parameters, as (parameter index, message) pairs."""
    spec = MEMBERSHIP[name]
    out: list[tuple[int, str]] = []
    for i in spec.positions:
        if not lo <= params[i] <= hi:
            out.append((i, f"{name} parameter {spec.params[i]}={params[i]:g} lies off the range [{lo:g}, {hi:g}]"))
    for i, j in zip(spec.ordered, spec.ordered[1:]):
        if params[j] < params[i] or (spec.strict and params[j] == params[i]):
            rel = " < " if spec.strict else " <= "
            need = rel.join(spec.params[k] for k in spec.ordered)
            out.append((j, f"{name} parameters out of order: need {need}, "
                           f"got {spec.params[i]}={params[i]:g}, {spec.params[j]}={params[j]:g}"))
    for i in spec.positive:
        if not params[i] > 0:
            out.append((i, f"{name} parameter {spec.params[i]} must be > 0, got {params[i]:g}"))
    for i in spec.nonzero:
        if params[i] == 0:
            out.append((i, f"{name} parameter {spec.params[i]} must not be 0"))
    return out
