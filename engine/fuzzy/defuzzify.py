"""Aggregating the implied fuzzy sets of an output and turning them into numbers, vectorised.

An output's fuzzy set for each sample is ``AGG_r IMP(a_r, T_r(x))`` over its sample
points ``x``: ``a_r`` the activation of a contribution, ``T_r`` its consequent shape.

Defuzzifiers (per sample):

``sampled_centroid``
    ``Σ μ(x_j) x_j / Σ μ(x_j)`` over the sample points (the MATLAB / fuzzylite
    convention). It differs from ``centroid`` by the trapezoid rule's end effects and,
    with min implication, by the clip corners that fall between sample points: at most
    about one sample spacing, typically a few hundredths of it.
``centroid``
    The exact centroid of the piecewise-linear function through the sample points and
    through the points where a clipped term meets its clip level (scikit-fuzzy's
    convention, to which it agrees to 1e-6).
``bisector``, ``mom``, ``som``, ``lom``
    Bisector of area, mean / smallest / largest of the maximising points, on the same
    upsampled points as ``centroid``.
"""
from __future__ import annotations

import numpy as np

from .compiled import OutputPlan

EPS = np.finfo(float).eps
METHODS = ("centroid", "sampled_centroid", "bisector", "mom", "som", "lom")


def reduce_contributions(plan: OutputPlan, acts: list[np.ndarray]) -> list[tuple[np.ndarray, int, str]]:
    """Merge contributions that aggregation lets us merge before sampling.

    ``acts[k]`` is the activation of ``plan.contributions[k]``. With max aggregation,
    contributions of one shape and implication merge by max; with sum aggregation and
    product implication, by sum (``Σ a_r T(x) = (Σ a_r) T(x)``).
    """
    merge = {"max": np.maximum, "sum": np.add}.get(plan.aggregation)
    if merge is None or (plan.aggregation == "sum" and any(c[2] != "product" for c in plan.contributions)):
        return [(a, s, imp) for a, (_, s, imp) in zip(acts, plan.contributions)]
    merged: dict[tuple[int, str], np.ndarray] = {}
    for a, (_, s, imp) in zip(acts, plan.contributions):
        key = (s, imp)
        merged[key] = a.copy() if key not in merged else merge(merged[key], a, out=merged[key])
    return [(a, s, imp) for (s, imp), a in merged.items()]


def _dot(w: np.ndarray, M: np.ndarray) -> np.ndarray:
    """``w @ M`` summed in a fixed order per column, so a sample's value never depends on
    which other samples share its chunk (BLAS kernels vary with the column count)."""
    return np.einsum("i,ij->j", w, M, optimize=False)


def _combine(acc: np.ndarray, c: np.ndarray, aggregation: str) -> None:
    if aggregation == "max":
        np.maximum(acc, c, out=acc)
    elif aggregation == "sum":
        acc += c
    else:  # probor: acc + c - acc c
        acc += c * (1.0 - acc)


def grid_membership(plan: OutputPlan, entries, n: int) -> np.ndarray:
    """The aggregated set on the sample points, shape (R, n): one contiguous row per point."""
    M = np.zeros((plan.x.size, n))
    for act, s, imp in entries:
        shape = plan.shapes[s]
        T = shape.table[shape.support, None]
        if T.size == 0:
            continue
        c = np.minimum(act, T) if imp == "min" else act * T
        _combine(M[shape.support], c, plan.aggregation)
    if plan.aggregation == "sum":
        np.minimum(M, 1.0, out=M)
    return M


def point_membership(plan: OutputPlan, entries, P: np.ndarray) -> np.ndarray:
    """The aggregated set at points ``P`` (n, C) on the range, terms interpolated linearly.

    Interpolation follows ``numpy.interp`` operation for operation (slope times offset
    plus left value), so that values at clip points are bit-identical to scikit-fuzzy's.
    """
    x = plan.x
    j = np.clip(np.searchsorted(x, P, "right") - 1, 0, x.size - 2)
    off = P - x[j]
    at_end = P >= x[-1]
    Y = np.zeros_like(P)
    for act, s, imp in entries:
        shape = plan.shapes[s]
        T = np.where(at_end, shape.table[-1], shape.slopes[j] * off + shape.table[j])
        a = act[:, None]
        _combine(Y, np.minimum(a, T) if imp == "min" else a * T, plan.aggregation)
    if plan.aggregation == "sum":
        np.minimum(Y, 1.0, out=Y)
    return Y


def clip_points(plan: OutputPlan, entries) -> np.ndarray:
    """Where each min-implied (clipped) shape meets its clip level: (n, C), NaN where none.

    Within a monotone run of the sampled term the crossing is found by binary search
    and placed by linear interpolation, as scikit-fuzzy's universe upsampling does.
    """
    x = plan.x
    cols = []
    for act, s, imp in entries:
        if imp != "min":
            continue
        T = plan.shapes[s].table
        zero = act == 0
        for a, b, rising in plan.shapes[s].runs:
            if b == a:
                continue
            seg = T[a:b + 1]
            if rising:
                i = np.where(zero, np.searchsorted(seg, 0.0, "right"), np.searchsorted(seg, act, "left"))
                ok = (i > 0) & (i <= b - a)
                j = a + np.clip(i - 1, 0, b - a - 1)
            else:
                k = np.where(zero, np.searchsorted(-seg, 0.0, "left"), np.searchsorted(-seg, -act, "right"))
                ok = (k >= 1) & (k <= b - a)
                j = a + np.clip(k - 1, 0, b - a - 1)
            with np.errstate(divide="ignore", invalid="ignore"):
                p = x[j] + (act - T[j]) * (x[j + 1] - x[j]) / (T[j + 1] - T[j])
            cols.append(np.where(ok, p, np.nan))
    if not cols:
        return np.empty((entries[0][0].shape[0] if entries else 0, 0))
    return np.stack(cols, axis=1)


def _piece(xl, yl, xr, yr):
    """Area and first moment of the linear piece from (xl, yl) to (xr, yr)."""
    w = xr - xl
    return 0.5 * w * (yl + yr), w / 6.0 * (yl * (2 * xl + xr) + yr * (xl + 2 * xr))


def exact_centroid(plan: OutputPlan, entries, M: np.ndarray) -> np.ndarray:
    """Centroid of the polyline through the sample points and the clip points.

    The integral over the sample points is two dot products; each segment that holds
    clip points then swaps its chord for the polyline through them.
    """
    x = plan.x
    area = _dot(plan.area_weights, M)
    moment = _dot(plan.moment_weights, M)
    P = clip_points(plan, entries)
    if P.shape[1]:
        P = np.sort(P, axis=1)
        valid = ~np.isnan(P)
        P = np.where(valid, P, x[0])
        Y = point_membership(plan, entries, P)
        seg = np.clip(np.searchsorted(x, P, "right") - 1, 0, x.size - 2)
        cols = np.arange(M.shape[1])[:, None]
        x0, x1, y0, y1 = x[seg], x[seg + 1], M[seg, cols], M[seg + 1, cols]
        same_prev = np.zeros_like(valid)
        same_prev[:, 1:] = valid[:, :-1] & (seg[:, :-1] == seg[:, 1:])
        last = np.ones_like(valid)
        last[:, :-1] = ~(valid[:, 1:] & (seg[:, 1:] == seg[:, :-1]))
        xl = np.where(same_prev, np.roll(P, 1, axis=1), x0)
        yl = np.where(same_prev, np.roll(Y, 1, axis=1), y0)
        a, m = _piece(xl, yl, P, Y)
        a2, m2 = _piece(P, Y, x1, y1)
        a3, m3 = _piece(x0, y0, x1, y1)
        close = last & valid
        area += np.where(valid, a, 0).sum(axis=1) + np.where(close, a2 - a3, 0).sum(axis=1)
        moment += np.where(valid, m, 0).sum(axis=1) + np.where(close, m2 - m3, 0).sum(axis=1)
    return moment / np.fmax(area, EPS)


def upsampled(plan: OutputPlan, entries, M: np.ndarray):
    """Sample points plus clip points, sorted per row, with the set's values and a first-occurrence mask."""
    R, n = M.shape
    P = clip_points(plan, entries)
    P = np.where(np.isnan(P), plan.x[0], P)
    U = np.concatenate([np.broadcast_to(plan.x, (n, R)), P], axis=1)
    Y = np.concatenate([M.T, point_membership(plan, entries, P)], axis=1)
    order = np.argsort(U, axis=1, kind="stable")
    U = np.take_along_axis(U, order, 1)
    Y = np.take_along_axis(Y, order, 1)
    first = np.ones_like(U, dtype=bool)
    first[:, 1:] = U[:, 1:] != U[:, :-1]
    return U, Y, first


def of_maximum(U, Y, first, method: str) -> np.ndarray:
    top = Y.max(axis=1, keepdims=True)
    sel = (Y == top) & first
    if method == "mom":
        return (U * sel).sum(axis=1) / sel.sum(axis=1)
    if method == "som":
        return np.where(sel, U, np.inf).min(axis=1)
    return np.where(sel, U, -np.inf).max(axis=1)


def bisector(U, Y) -> np.ndarray:
    w = np.diff(U, axis=1)
    y1, y2 = Y[:, :-1], Y[:, 1:]
    areas = 0.5 * w * (y1 + y2)
    cum = np.cumsum(areas, axis=1)
    half = cum[:, -1:] / 2
    idx = np.argmax(cum >= half, axis=1)[:, None]
    before = np.where(idx > 0, np.take_along_axis(cum, np.maximum(idx - 1, 0), 1), 0.0)
    sub = (half - before)[:, 0]
    x1 = np.take_along_axis(U, idx, 1)[:, 0]
    x2 = np.take_along_axis(U, idx + 1, 1)[:, 0]
    a = np.take_along_axis(Y, idx, 1)[:, 0]
    b = np.take_along_axis(Y, idx + 1, 1)[:, 0]
    slope = (b - a) / (x2 - x1)
    # solve a*t + slope*t^2/2 = sub for t in the rationalised form, stable for any slope
    root = np.sqrt(np.maximum(a * a + 2.0 * slope * sub, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.where(a + root > 0, 2.0 * sub / (a + root), 0.0)
    return x1 + t


def defuzzify(plan: OutputPlan, entries, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Crisp values (n,) and the mask of samples where some contribution is active."""
    entries = [e for e in entries if e[0].any()]  # a contribution that is 0 throughout adds nothing
    fired = np.zeros(n, dtype=bool)
    for act, _, _ in entries:
        fired |= act > 0
    out = np.full(n, plan.variable.default, dtype=np.float64)
    if not fired.any():
        return out, fired
    mostly = fired.mean() > 0.8  # compute everywhere and mask after, rather than copy the samples out
    if not mostly:
        entries = [(a[fired], s, imp) for a, s, imp in entries]
    m = n if mostly else int(fired.sum())
    M = grid_membership(plan, entries, m)
    if plan.method == "sampled_centroid":
        with np.errstate(invalid="ignore", divide="ignore"):
            value = _dot(plan.x, M) / M.sum(axis=0)
    elif plan.method == "centroid":
        value = exact_centroid(plan, entries, M)
    else:
        U, Y, first = upsampled(plan, entries, M)
        value = bisector(U, Y) if plan.method == "bisector" else of_maximum(U, Y, first, plan.method)
    if mostly:
        np.copyto(out, value, where=fired)
    else:
        out[fired] = value
    return out, fired
