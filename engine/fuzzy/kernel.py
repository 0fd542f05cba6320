"""The sampled centroid compiled (numba), for every output of a chunk at once.

:func:`defuzzify.grid_membership` builds each output's aggregated set as an (R, n) array
and reduces it: a dozen passes over memory per output, each with a temporary. Here the
samples go in blocks of :data:`BLOCK`, a contribution is applied only where it fires in
the block and only on its consequent's support, and a point that only one contribution
of the output reaches (most of them) goes straight into the centroid's sums; only the
points several reach keep an aggregated set, in a buffer that stays in the CPU's cache.
The numbers are the numpy path's to rounding (summed in another order; a test holds the
two within 1e-12) and do not depend on the block or chunk a sample falls in. A maximum
is written ``(c > z) * c + (c <= z) * z``, exact for finite numbers, because that form
lets the compiler use vector instructions.

Numba and the kernel's cached machine code take about 0.4 s to load, so they are loaded
on first use (:func:`kernel`), or beforehand in a background thread (:func:`warm_up`)
while the caller prepares the inputs.
"""
from __future__ import annotations

import numpy as np

from ..jit import LoadedOnce

#: Codes of the implication and aggregation operators, as the kernel reads them.
IMPLICATION = {"min": 0, "product": 1}
AGGREGATION = {"max": 0, "sum": 1, "probor": 2}
#: Samples per block: 51 points x 64 samples x 8 bytes = 26 kB, within a first-level cache.
BLOCK = 64


def _sampled_centroids(acts, entry_output, entry_shape, entry_imp, shared, shared_points, shared_start, tables,
                      lo, hi, x, aggregation, defaults, out, fired):  # pragma: no cover - compiled
    """``acts`` (E, n): the activation of each entry (a contribution, or several merged);
    entry ``e`` implies shape ``entry_shape[e]`` (a row of ``tables``, non-zero on
    ``lo..hi``) of output ``entry_output[e]`` with implication ``entry_imp[e]``; entries
    are grouped by output, in order. ``shared[e, j]`` says whether another entry of the
    output is non-zero at point ``j`` too; output ``o``'s shared points are
    ``shared_points[shared_start[o]:shared_start[o + 1]]``. Writes ``out`` (O, n) and adds
    to ``fired`` (O,) the number of samples where some entry of the output is active."""
    n_entries, n = acts.shape
    width = x.shape[1]
    mu = np.zeros((width, BLOCK))
    act = np.zeros(BLOCK)
    num = np.zeros(BLOCK)
    den = np.zeros(BLOCK)
    active = np.zeros(BLOCK, np.bool_)
    for start in range(0, n, BLOCK):
        m = min(BLOCK, n - start)
        e = 0
        for o in range(defaults.shape[0]):
            agg = aggregation[o]
            for k in range(m):
                active[k] = False
                num[k] = 0.0
                den[k] = 0.0
            for p in range(shared_start[o], shared_start[o + 1]):
                for k in range(m):
                    mu[shared_points[p], k] = 0.0
            while e < n_entries and entry_output[e] == o:
                s = entry_shape[e]
                fires = False
                for k in range(m):
                    act[k] = acts[e, start + k]
                    if act[k] > 0.0:
                        fires = True
                        active[k] = True
                if fires:
                    imp = entry_imp[e]
                    for j in range(lo[s], hi[s]):
                        t = tables[s, j]
                        xj = x[o, j]
                        if not shared[e, j]:  # only this entry reaches point j: its set is the output's
                            if imp == 0:
                                for k in range(m):
                                    c = min(act[k], t)
                                    num[k] += xj * c
                                    den[k] += c
                            elif agg == 1:  # merged by sum, an activation may pass 1: the set is capped at 1
                                for k in range(m):
                                    c = min(act[k] * t, 1.0)
                                    num[k] += xj * c
                                    den[k] += c
                            else:
                                for k in range(m):
                                    c = act[k] * t
                                    num[k] += xj * c
                                    den[k] += c
                        elif imp == 0 and agg == 0:
                            for k in range(m):
                                c = min(act[k], t)
                                z = mu[j, k]
                                mu[j, k] = (c > z) * c + (c <= z) * z
                        else:
                            for k in range(m):
                                c = min(act[k], t) if imp == 0 else act[k] * t
                                if agg == 0:
                                    mu[j, k] = max(mu[j, k], c)
                                elif agg == 1:
                                    mu[j, k] += c
                                else:
                                    mu[j, k] += c * (1.0 - mu[j, k])
                e += 1
            for p in range(shared_start[o], shared_start[o + 1]):
                j = shared_points[p]
                xj = x[o, j]
                if agg == 1:
                    for k in range(m):
                        v = min(mu[j, k], 1.0)
                        num[k] += xj * v
                        den[k] += v
                else:
                    for k in range(m):
                        num[k] += xj * mu[j, k]
                        den[k] += mu[j, k]
            for k in range(m):
                if active[k]:
                    out[o, start + k] = num[k] / den[k]
                    fired[o] += 1
                else:
                    out[o, start + k] = defaults[o]
    return out


def _example() -> tuple:
    i1, f1 = np.zeros(1, np.int64), np.zeros(1)
    return (np.zeros((0, 1)), i1[:0], i1[:0], i1[:0], np.zeros((0, 1), np.bool_), i1[:0], np.zeros(2, np.int64),
            np.zeros((1, 1)), i1, i1, np.zeros((1, 1)), i1, f1, np.zeros((1, 1)), i1.copy())


#: The compiled :func:`_sampled_centroids`: ``kernel()`` loads it on first use (see
#: :class:`~kbpaint.engine.jit.LoadedOnce`), ``warm_up()`` beforehand in a thread.
kernel = LoadedOnce(_sampled_centroids, _example, "kbpaint-kernel", nogil=True, error_model="numpy",
                    fastmath={"nnan", "ninf", "nsz"})
warm_up = kernel.warm_up


class SampledCentroids:
    """The tables of every output defuzzified by ``sampled_centroid``, laid out for the kernel."""

    def __init__(self, plans):
        self.plans = list(plans)
        self.names = [p.name for p in self.plans]
        width = max((p.x.size for p in self.plans), default=1)
        self.offset = np.cumsum([0] + [len(p.shapes) for p in self.plans])
        n_shapes = int(self.offset[-1])
        self.tables = np.zeros((n_shapes, width))
        self.lo = np.zeros(n_shapes, np.int64)
        self.hi = np.zeros(n_shapes, np.int64)
        self.x = np.zeros((len(self.plans), width))
        for o, plan in enumerate(self.plans):
            self.x[o, :plan.x.size] = plan.x
            for k, shape in enumerate(plan.shapes):
                s = self.offset[o] + k
                self.tables[s, :plan.x.size] = shape.table
                self.lo[s], self.hi[s] = shape.support.start, shape.support.stop
        self.aggregation = np.array([AGGREGATION[p.aggregation] for p in self.plans], np.int64)
        self.defaults = np.array([p.variable.default for p in self.plans], np.float64)

    @staticmethod
    def load() -> None:
        """Load (or compile) the kernel's machine code in this process, e.g. before forking
        workers, which would otherwise each load it again."""
        kernel()

    def __call__(self, entries: list[list[tuple[np.ndarray, int, str]]], n: int):
        """``entries[o]``: the (activation, shape, implication) entries of output ``o``.
        Returns {name: values (n,)} and {name: how many samples fired}."""
        flat = [(o, a, self.offset[o] + s, imp) for o, es in enumerate(entries) for a, s, imp in es]
        acts = np.empty((len(flat), n))
        for k, (_, a, _, _) in enumerate(flat):
            acts[k] = a
        entry_output = np.array([f[0] for f in flat], np.int64)
        entry_shape = np.array([f[2] for f in flat], np.int64)
        reach = self.tables[entry_shape] > 0                      # (E, width)
        count = np.zeros((len(self.plans), self.x.shape[1]), np.int64)
        np.add.at(count, entry_output, reach)
        shared = count[entry_output] > 1
        points = [np.flatnonzero(row > 1) for row in count]
        shared_start = np.cumsum([0] + [len(p) for p in points]).astype(np.int64)
        shared_points = np.concatenate(points + [np.zeros(0, np.int64)]).astype(np.int64)
        out = np.empty((len(self.plans), n))
        fired = np.zeros(len(self.plans), np.int64)
        kernel()(acts, entry_output, entry_shape, np.array([IMPLICATION[f[3]] for f in flat], np.int64),
                 shared, shared_points, shared_start, self.tables, self.lo, self.hi, self.x,
                 self.aggregation, self.defaults, out, fired)
        return dict(zip(self.names, out)), dict(zip(self.names, fired.tolist()))
