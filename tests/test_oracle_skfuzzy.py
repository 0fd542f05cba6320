"""scikit-fuzzy's ControlSystem is the reference: random rule bases agree with it to 1e-6.

Covered: min/max and product/probor antecedents, ``not``, parentheses, rule weights,
min implication, max aggregation, and each of scikit-fuzzy's five defuzzifiers.
Input terms are piecewise linear with breakpoints on scikit-fuzzy's sample points
(it interpolates input terms on its universe, exact for those). mom/som/lom compare
sets of exactly equal maxima, so their inputs lie on the universe's sample points,
where both compute bit-identical memberships; centroid and bisector also take
arbitrary inputs. Samples where no rule fires are left out (scikit-fuzzy raises or
returns a universe statistic there; kbpaint returns the default, tested elsewhere).

scikit-fuzzy 0.5's ``bisector`` is wrong in two cases: it loses the running area
when the segment holding the bisector follows a zero-area segment (it then answers
outside that segment), and its formula cancels catastrophically on a segment whose
two ends differ by rounding only. So for the bisector the reference is scikit-fuzzy's
aggregated set (captured as it is defuzzified) with the half-area point found by
plain bisection search, independently of both implementations.
"""
from __future__ import annotations

import numpy as np
import pytest

from kbpaint.engine import load_knowledge
from kbpaint.engine.errors import KbpaintError

from fuzzy_oracle import random_system, skfuzzy_simulation, system_yaml

SEEDS = range(24)


def _kbpaint(sysd, tmp_path):
    path = tmp_path / "k.yaml"
    path.write_text(system_yaml(sysd))
    try:
        return load_knowledge([path])
    except KbpaintError as exc:
        # random rule bases may hold a rule that can never fire: that check is correct, skip the seed
        assert all("can never fire" in p.message for p in exc.problems), exc
        return None


def _half_area_point(x, mfx) -> float:
    """The point splitting the polyline's area in half, by bisection search on its integral."""
    area = 0.5 * np.diff(x) * (mfx[:-1] + mfx[1:])
    cum = np.concatenate([[0.0], np.cumsum(area)])
    half = cum[-1] / 2
    k = int(np.searchsorted(cum, half, "left")) - 1
    k = min(max(k, 0), len(x) - 2)
    lo, hi = x[k], x[k + 1]
    for _ in range(200):
        mid = (lo + hi) / 2
        y = mfx[k] + (mfx[k + 1] - mfx[k]) * (mid - x[k]) / (x[k + 1] - x[k])
        if cum[k] + 0.5 * (mid - x[k]) * (mfx[k] + y) < half:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def _compare(sysd, kb, inputs, monkeypatch):
    import skfuzzy.control.controlsystem as cs

    seen = {}
    real = cs.defuzz

    def spy(x, mfx, mode):
        seen["x"], seen["mfx"] = x, mfx
        return real(x, mfx, mode)

    monkeypatch.setattr(cs, "defuzz", spy)
    inf = kb.infer(inputs)
    fired = np.zeros(len(next(iter(inputs.values()))), bool)
    for rid in inf.firing:
        fired |= inf.firing[rid] > 0
    sim = skfuzzy_simulation(sysd)
    ours = inf.outputs["out"]
    worst, compared = 0.0, 0
    for i in np.flatnonzero(fired):
        for name in kb.compiled.inputs:
            sim.input[name] = inputs[name][i]
        sim.compute()
        ref = _half_area_point(seen["x"], seen["mfx"]) if sysd["method"] == "bisector" else sim.output["out"]
        worst = max(worst, abs(ref - ours[i]))
        compared += 1
    return worst, compared


CASES = [(m, "sample points") for m in ("centroid", "bisector", "mom", "som", "lom")] + \
        [(m, "anywhere") for m in ("centroid", "bisector")]


@pytest.mark.parametrize("method,where", CASES)
@pytest.mark.parametrize("seed", SEEDS)
def test_agrees_with_skfuzzy(method, where, seed, tmp_path, monkeypatch):
    sysd = random_system(seed, method)
    kb = _kbpaint(sysd, tmp_path)
    if kb is None:
        pytest.skip("random rule base has a rule that can never fire")
    rng = np.random.default_rng((1000 if where == "sample points" else 2000) + seed)
    if where == "sample points":
        inputs = {n: v["universe"][rng.integers(0, len(v["universe"]), 40)] for n, v in sysd["inputs"].items()}
    else:
        inputs = {n: rng.uniform(*v["range"], 40) for n, v in sysd["inputs"].items()}
    worst, compared = _compare(sysd, kb, inputs, monkeypatch)
    assert compared > 0 or not kb.rules
    assert worst < 1e-6


def test_the_oracle_runs_enough_cases(tmp_path):
    """Guard against a generator that skips everything: most seeds load and compare samples."""
    loaded = sum(_kbpaint(random_system(s), tmp_path) is not None for s in SEEDS)
    assert loaded >= 0.75 * len(SEEDS)


def test_smooth_input_terms_within_the_sampling_bound(tmp_path):
    """scikit-fuzzy interpolates a Gaussian input term on its universe; kbpaint evaluates it exactly.

    Linear interpolation of a function f with spacing h errs by at most h^2 max|f''| / 8;
    for a Gaussian max|f''| = 1 / sigma^2. Min/max are 1-Lipschitz, so rule activations
    differ by at most that bound too.
    """
    import skfuzzy as fuzz

    from kbpaint.engine.fuzzy.membership import gaussmf

    u = np.linspace(0, 1, 21)
    h, sigma = u[1] - u[0], 0.12
    bound = h * h / (8 * sigma * sigma)
    x = np.random.default_rng(3).uniform(0, 1, 5000)
    sampled = fuzz.interp_membership(u, fuzz.gaussmf(u, 0.4, sigma), x)
    err = np.abs(gaussmf(x, 0.4, sigma) - sampled)
    assert err.max() <= bound
    assert err.max() > bound / 10  # the bound is tight enough to mean something
