"""kbpaint's membership functions give scikit-fuzzy's values."""
from __future__ import annotations

import numpy as np
import pytest
import skfuzzy as fuzz

from kbpaint.engine.fuzzy.membership import MEMBERSHIP, parameter_problems

X = np.linspace(-0.5, 1.5, 2001)


def _params(name, rng):
    if name in ("trimf", "trapmf", "pimf", "smf", "zmf"):
        n = MEMBERSHIP[name].arity
        p = np.sort(rng.uniform(0, 1, n))
        if name in ("pimf", "smf", "zmf"):
            p = p + np.arange(n) * 0.01
        return list(p)
    if name == "gaussmf":
        return [rng.uniform(0, 1), rng.uniform(0.05, 0.4)]
    if name == "gauss2mf":
        m = np.sort(rng.uniform(0, 1, 2))
        return [m[0], rng.uniform(0.05, 0.3), m[1], rng.uniform(0.05, 0.3)]
    if name == "gbellmf":
        return [rng.uniform(0.05, 0.5), rng.uniform(0.5, 4), rng.uniform(0, 1)]
    if name == "sigmf":
        return [rng.uniform(0, 1), rng.uniform(-20, 20)]
    return [rng.uniform(0, 0.5), rng.uniform(2, 20), rng.uniform(0.5, 1), rng.uniform(2, 20)]


def _skfuzzy(name, p):
    fn = getattr(fuzz, name)
    return fn(X, p) if name in ("trimf", "trapmf") else fn(X, *p)


@pytest.mark.parametrize("name", sorted(MEMBERSHIP))
def test_same_values_as_skfuzzy(name):
    rng = np.random.default_rng(abs(hash(name)) % 2**32)
    for _ in range(20):
        p = _params(name, rng)
        ours = MEMBERSHIP[name].function(X, *p)
        assert np.allclose(ours, _skfuzzy(name, p), atol=1e-12, rtol=0), (name, p)


def test_shoulders_and_degenerate_triangles():
    f = MEMBERSHIP["trapmf"].function
    assert np.allclose(f(np.array([0.0, 0.1, 0.5, 1.0]), 0, 0, 0.2, 0.6), [1.0, 1.0, 0.25, 0.0], atol=1e-15)
    g = MEMBERSHIP["trimf"].function
    assert g(np.array([0.0, 0.5, 1.0]), 0.5, 0.5, 0.5).tolist() == [0.0, 1.0, 0.0]


def test_parameter_problems():
    assert parameter_problems("trimf", [0, 0.5, 1], 0, 1) == []
    msgs = [m for _, m in parameter_problems("trimf", [0.6, 0.5, 1.2], 0, 1)]
    assert any("off the range" in m for m in msgs) and any("out of order" in m for m in msgs)
    assert "must be > 0" in parameter_problems("gaussmf", [0.5, 0], 0, 1)[0][1]
    assert parameter_problems("smf", [0.3, 0.3], 0, 1)[0][1].startswith("smf parameters out of order: need a < b")
