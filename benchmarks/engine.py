"""Engine throughput: kbpaint against scikit-fuzzy's ControlSystemSimulation, same inputs, same run.

(a) 3 inputs x 3 triangular terms, 1 output x 5 terms, 9 rules, min/max, 101 points:
    samples/s with the sampled and the exact centroid, and scikit-fuzzy on a subset;
(b) one megapixel through the shipped knowledge base: seconds.
Also the peak resident memory of the process.

Run: python benchmarks/engine.py [--megapixels 1] [--skfuzzy-samples 3000]
"""
from __future__ import annotations

import argparse
import resource
import tempfile
import time
from pathlib import Path

import numpy as np

from kbpaint.engine import load_knowledge, shipped_knowledge

SYSTEM_A = """
variables:
{inputs}
  out:
    kind: output
    range: [0, 1]
    resolution: 101
    defuzzify: {method}
    default: 0.5
    terms:
      vlow:  {{trimf: [0, 0, 0.25]}}
      low:   {{trimf: [0, 0.25, 0.5]}}
      mid:   {{trimf: [0.25, 0.5, 0.75]}}
      high:  {{trimf: [0.5, 0.75, 1]}}
      vhigh: {{trimf: [0.75, 1, 1]}}
blocks:
  - name: a
    operators: {{and: min, or: max, implication: min, aggregation: max}}
    rules:
{rules}
"""
INPUT = """  {name}:
    kind: input
    range: [0, 1]
    terms:
      lo: {{trimf: [0, 0, 0.5]}}
      md: {{trimf: [0, 0.5, 1]}}
      hi: {{trimf: [0.5, 1, 1]}}
"""
RULES = [
    ("x is lo and y is lo", "vlow"), ("x is lo and y is md", "low"), ("x is md and y is lo", "low"),
    ("x is md and y is md", "mid"), ("x is hi and z is lo", "mid"), ("x is md and z is hi", "high"),
    ("y is hi and z is md", "high"), ("x is hi and y is hi", "vhigh"), ("z is hi or y is hi", "vhigh"),
]


def system_a(method: str) -> str:
    inputs = "".join(INPUT.format(name=n) for n in "xyz")
    rules = "".join(f"      - {{id: r{i}, if: '{c}', then: out is {t}}}\n" for i, (c, t) in enumerate(RULES))
    return SYSTEM_A.format(inputs=inputs, rules=rules, method=method)


def skfuzzy_a():
    import skfuzzy as fuzz
    from skfuzzy import control as ctrl

    u = np.linspace(0, 1, 101)
    ants = {}
    for n in "xyz":
        a = ctrl.Antecedent(u, n)
        a["lo"], a["md"], a["hi"] = (fuzz.trimf(u, p) for p in ([0, 0, .5], [0, .5, 1], [.5, 1, 1]))
        ants[n] = a
    out = ctrl.Consequent(u, "out")
    for t, p in zip(["vlow", "low", "mid", "high", "vhigh"],
                    ([0, 0, .25], [0, .25, .5], [.25, .5, .75], [.5, .75, 1], [.75, 1, 1])):
        out[t] = fuzz.trimf(u, p)

    def cond(text):
        words = text.split()
        a = ants[words[0]][words[2]]
        b = ants[words[4]][words[6]]
        return (a & b) if words[3] == "and" else (a | b)

    rules = [ctrl.Rule(cond(c), out[t]) for c, t in RULES]
    return ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules))


def rate(fn, n: int, repeat: int = 3) -> float:
    best = float("inf")
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return n / best


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--megapixels", type=float, default=1.0)
    ap.add_argument("--skfuzzy-samples", type=int, default=3000)
    args = ap.parse_args()
    n = int(args.megapixels * 1_000_000)
    rng = np.random.default_rng(0)
    lines = []
    # (b) first, in a lean process: large inferences fork their workers, and forking costs
    # grow with the memory the process already holds
    shipped = load_knowledge([shipped_knowledge()])
    shape = (1000, int(n / 1000))
    percepts = {v.name: rng.uniform(*v.range, size=shape) for v in shipped.inputs}
    dt = shape[0] * shape[1] / rate(lambda: shipped.infer(percepts), shape[0] * shape[1])  # best of 3, as (a)
    lines.append(f"(b) shipped knowledge base: {len(shipped.rules)} rules, {len(shipped.inputs)} inputs, "
                 f"{len(shipped.outputs)} outputs: {shape[0] * shape[1] / 1e6:.1f} MP in {dt:.2f} s "
                 f"({shape[0] * shape[1] / dt:,.0f} samples/s)")
    del percepts, shipped
    data = {k: rng.random(n) for k in "xyz"}

    tmp = Path(tempfile.mkdtemp())
    results = {}
    for method in ("sampled_centroid", "centroid"):
        (tmp / f"{method}.yaml").write_text(system_a(method))
        kb = load_knowledge([tmp / f"{method}.yaml"])
        results[method] = rate(lambda: kb.infer(data), n)
    sim = skfuzzy_a()
    m = args.skfuzzy_samples
    sub = {k: v[:m] for k, v in data.items()}

    def run_sk():
        for k, v in sub.items():
            sim.input[k] = v
        sim.compute()

    sk = rate(run_sk, m, repeat=1)
    kb = load_knowledge([tmp / "centroid.yaml"])
    agree = float(np.max(np.abs(kb.infer(sub).outputs["out"] - sim.output["out"])))
    print(f"(a) 3 inputs x 3 terms, 9 rules, 5 output terms, 101 points, {n:,} samples")
    print(f"    scikit-fuzzy ControlSystem  {sk:>14,.0f} samples/s  ({m:,} samples)")
    for method, r in results.items():
        print(f"    kbpaint {method:<19} {r:>14,.0f} samples/s  {r / sk:8.0f}x scikit-fuzzy")
    print(f"    max |kbpaint centroid - scikit-fuzzy| = {agree:.2e}")
    print("\n".join(lines))

    print(f"peak RSS {resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024:.0f} MB")


if __name__ == "__main__":
    main()
