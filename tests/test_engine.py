"""The inference engine: hand-computed cases for what scikit-fuzzy lacks, and its contract."""
from __future__ import annotations

import tracemalloc

import numpy as np
import pytest

from kbpaint.engine import KbpaintError, load_knowledge
from kbpaint.engine.fuzzy import knowledge_base

from conftest import FIXTURES
from fuzzy_oracle import random_system, system_yaml

TWO = """
variables:
  v: {{kind: input, range: [0, 1], terms: {{lo: {{trimf: [0, 0, 1]}}, hi: {{trimf: [0, 1, 1]}}}}}}
  o:
    kind: output
    range: [0, 10]
    resolution: 101
    defuzzify: {method}
    default: 0
    terms:
      left:  {{trimf: [0, 2, 4]}}
      mid:   {{trimf: [3, 5, 7]}}
      right: {{trimf: [6, 8, 10]}}
blocks:
  - name: b
    operators: {{implication: {imp}, aggregation: {agg}}}
    rules:
      - {{id: a, if: v is lo, then: o is left}}
      - {{id: b, if: v is hi, then: o is {second}}}
"""


def _kb(write, method="sampled_centroid", imp="min", agg="max", second="right"):
    return load_knowledge([write("k.yaml", TWO.format(method=method, imp=imp, agg=agg, second=second))])


def test_product_implication_scales_the_terms(write):
    kb = _kb(write, imp="product")
    v = np.array([0.25])
    # activations 0.75 (left, centred at 2) and 0.25 (right, centred at 8); equal areas
    assert kb.infer({"v": v}).outputs["o"][0] == pytest.approx((0.75 * 2 + 0.25 * 8) / 1.0)


@pytest.mark.parametrize("agg", ["sum", "probor", "max"])
@pytest.mark.parametrize("imp", ["min", "product"])
def test_aggregations_on_overlapping_terms_by_hand(write, agg, imp):
    kb = _kb(write, imp=imp, agg=agg, second="mid")
    v = np.linspace(0, 1, 11)
    x = np.linspace(0, 10, 101)
    left = np.clip(np.minimum((x - 0) / 2, (4 - x) / 2), 0, 1)
    mid = np.clip(np.minimum((x - 3) / 2, (7 - x) / 2), 0, 1)
    got = kb.infer({"v": v}).outputs["o"]
    for i, vi in enumerate(v):
        a, b = 1 - vi, vi
        p = np.minimum(a, left) if imp == "min" else a * left
        q = np.minimum(b, mid) if imp == "min" else b * mid
        mu = {"sum": np.minimum(1, p + q), "probor": p + q - p * q, "max": np.maximum(p, q)}[agg]
        assert got[i] == pytest.approx((mu * x).sum() / mu.sum(), abs=1e-9)


def test_sampled_centroid_is_the_weighted_mean_of_sample_points(tmp_path):
    """Σμx/Σμ over the output's sample points, from the rule activations, on random rule bases."""
    checked = 0
    for seed in range(12):
        sysd = random_system(seed, "sampled_centroid")
        path = tmp_path / f"k{seed}.yaml"
        path.write_text(system_yaml(sysd))
        try:
            kb = load_knowledge([path])
        except KbpaintError:
            continue
        rng = np.random.default_rng(seed)
        inputs = {n: rng.uniform(*v["range"], 200) for n, v in sysd["inputs"].items()}
        inf = kb.infer(inputs)
        plan = kb.compiled.outputs["out"]
        mu = np.zeros((200, plan.x.size))
        for r, s, _ in plan.contributions:
            act = inf.firing[kb.compiled.rules[r].id][:, None]
            mu = np.maximum(mu, np.minimum(act, plan.shapes[s].table))
        den = mu.sum(axis=1)
        ok = den > 0
        expect = (mu @ plan.x)[ok] / den[ok]
        assert np.abs(inf.outputs["out"][ok] - expect).max() < 1e-6
        checked += 1
    assert checked >= 8


def test_sampled_and_exact_centroid_differ_by_less_than_a_spacing(write):
    v = np.random.default_rng(0).uniform(0, 1, 2000)
    a = _kb(write, "sampled_centroid", second="mid").infer({"v": v}).outputs["o"]
    b = _kb(write, "centroid", second="mid").infer({"v": v}).outputs["o"]
    spacing = 10 / 100
    assert np.abs(a - b).max() < spacing


def test_hedges_concentrate_and_dilate(write):
    path = write("h.yaml", """
variables:
  v: {kind: input, range: [0, 1], terms: {hi: {trimf: [0, 1, 1]}}}
  o: {kind: output, range: [0, 1], default: 0, terms: {up: {trimf: [0, 1, 1]}}}
blocks:
  - name: b
    rules:
      - {id: plain, if: v is hi, then: o is up}
      - {id: very, if: v is very hi, then: o is up}
      - {id: somewhat, if: v is somewhat hi, then: o is up}
      - {id: extremely, if: v is extremely hi, then: o is up}
      - {id: not-very, if: v is not very hi, then: o is up}
      - {id: very-somewhat, if: v is very somewhat hi, then: o is up}
""")
    f = load_knowledge([path]).infer({"v": np.array([0.5])}).firing
    assert f["plain"][0] == 0.5
    assert f["very"][0] == 0.25 and f["extremely"][0] == 0.125
    assert f["somewhat"][0] == pytest.approx(0.5 ** 0.5)
    assert f["not-very"][0] == 0.75
    assert f["very-somewhat"][0] == pytest.approx(0.5)


def test_any_shape_and_identical_results_across_chunks_and_threads(write, monkeypatch):
    kb = load_knowledge([FIXTURES / "example.yaml"])
    rng = np.random.default_rng(1)
    p = {"value": rng.random((3, 70, 90)), "coi_distance": rng.random((3, 70, 90))}
    whole = kb.infer(p, workers=1)
    assert whole.outputs["edge_hardness"].shape == (3, 70, 90)
    monkeypatch.setattr(knowledge_base, "CHUNK_BYTES", 1)  # the smallest chunks
    pieces = kb.infer(p, workers=2)
    assert np.array_equal(whole.outputs["edge_hardness"], pieces.outputs["edge_hardness"])
    assert whole.firing["sharp-at-centre"].shape == (3, 70, 90)


def test_clipping_is_counted_and_nan_is_an_error():
    kb = load_knowledge([FIXTURES / "example.yaml"])
    res = kb.infer({"value": np.array([-0.5, 0.5, 2.0, 3.0]), "coi_distance": np.array([0.0, 0.0, 0.0, 0.0])})
    rep = {c.name: (c.clipped_low, c.clipped_high) for c in res.clipped}
    assert rep["value"] == (1, 2) and rep["coi_distance"] == (0, 0)
    assert res.outputs["edge_hardness"][2] == res.outputs["edge_hardness"][3]
    with pytest.raises(KbpaintError, match=r"percept 'value' has 1 NaN value\(s\) \(first at flat index 1\)"):
        kb.infer({"value": np.array([0.1, np.nan]), "coi_distance": np.zeros(2)})


def test_missing_or_mismatched_percepts_are_errors():
    kb = load_knowledge([FIXTURES / "example.yaml"])
    with pytest.raises(KbpaintError, match="missing percept"):
        kb.infer({"value": np.zeros(3)})
    with pytest.raises(KbpaintError, match=r"has shape \(4,\), others have \(3,\)"):
        kb.infer({"coi_distance": np.zeros(3), "value": np.zeros(4)})


def test_working_set_stays_bounded():
    """Beyond the inputs and outputs themselves, inference allocates a bounded scratch space."""
    kb = load_knowledge([FIXTURES / "example.yaml"])
    n = 2_000_000
    rng = np.random.default_rng(0)
    p = {"value": rng.random(n), "coi_distance": rng.random(n)}
    tracemalloc.start()
    kb.infer(p, workers=1)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    data = 3 * n * 8  # the clipped float64 inputs and the output
    assert peak - data < 120 * 2**20


def test_forked_workers_give_the_same_numbers(monkeypatch):
    kb = load_knowledge([FIXTURES / "example.yaml"])
    rng = np.random.default_rng(4)
    p = {"value": rng.random(30_000), "coi_distance": rng.random(30_000)}
    one = kb.infer(p, workers=1)
    monkeypatch.setattr(knowledge_base, "FORK_FROM", 1000)
    monkeypatch.setattr(knowledge_base, "CHUNK_BYTES", 1)
    forked = kb.infer(p, workers=2)
    assert np.array_equal(one.outputs["edge_hardness"], forked.outputs["edge_hardness"])
    assert one.unfired == forked.unfired


def test_forked_children_start_with_the_inherited_objects_frozen():
    """A child started by processes.started finds what it inherited frozen out of the
    collector's reach (its collections do not touch, and so copy, the parent's pages);
    the parent's own collector is as it was."""
    import gc
    import multiprocessing as mp

    from kbpaint.engine.processes import started

    queue = mp.get_context("fork").Queue()
    child = mp.get_context("fork").Process(target=lambda: queue.put(gc.get_freeze_count()), daemon=True)
    before = gc.get_freeze_count()
    started([child])
    frozen = queue.get(timeout=30)
    child.join()
    assert frozen > 1000 and gc.get_freeze_count() == before


def test_forked_children_start_with_no_opencv_worker_to_wait_for():
    """A child inherits OpenCV's locks but not its worker threads (a lock a worker held at
    the fork is never released, and the child's next parallel call waits on it for ever):
    processes.started stops the workers for the fork, the child runs OpenCV on its one
    thread, and the parent gets its threads back."""
    import multiprocessing as mp

    import cv2

    from kbpaint.engine.processes import started

    threads = cv2.getNumThreads()
    cv2.setNumThreads(2)
    try:
        image = np.random.default_rng(0).random((600, 600, 3), np.float32)
        cv2.GaussianBlur(image, (0, 0), 3)  # the workers are running
        queue = mp.get_context("fork").Queue()
        child = mp.get_context("fork").Process(daemon=True, target=lambda: queue.put(
            (cv2.getNumThreads(), float(cv2.resize(image, (300, 300)).mean()))))
        started([child])
        seen, mean = queue.get(timeout=30)
        child.join()
        assert seen == 1 and abs(mean - float(image.mean())) < 0.01 and cv2.getNumThreads() == 2
    finally:
        cv2.setNumThreads(threads)


@pytest.mark.parametrize("agg", ["max", "sum", "probor"])
@pytest.mark.parametrize("imp", ["min", "product"])
def test_compiled_sampled_centroid_equals_the_array_path(tmp_path, agg, imp):
    """The compiled kernel gives the numbers of the (R, n) array path (to rounding: it sums
    in another order) for every operator pair, and the same numbers, bit for bit, whatever
    block or chunk a sample falls in."""
    from kbpaint.engine.fuzzy.defuzzify import defuzzify, reduce_contributions

    checked = 0
    for seed in range(10):
        sysd = random_system(seed, "sampled_centroid")
        path = tmp_path / f"k{seed}.yaml"
        path.write_text(system_yaml(sysd).replace("implication: min", f"implication: {imp}")
                        .replace("aggregation: max", f"aggregation: {agg}"))
        try:
            kb = load_knowledge([path])
        except KbpaintError:
            continue
        comp = kb.compiled
        plan = comp.outputs["out"]
        assert (plan.aggregation, plan.contributions[0][2]) == (agg, imp)
        rng = np.random.default_rng(seed)
        n = 1000
        x = {k: rng.uniform(*v["range"], n) for k, v in sysd["inputs"].items()}
        acts = [comp.strength(r, x) for r, _, _ in plan.contributions]
        expect, mask = defuzzify(plan, reduce_contributions(plan, acts), n)
        inf = kb.infer(x, workers=1)
        np.testing.assert_allclose(inf.outputs["out"], expect, rtol=0, atol=1e-12)
        assert inf.unfired["out"] == n - mask.sum()
        shifted = kb.infer({k: v[37:] for k, v in x.items()}, workers=1).outputs["out"]
        assert np.array_equal(shifted, inf.outputs["out"][37:])
        checked += 1
    assert checked >= 6
