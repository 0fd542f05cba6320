"""Why the engine concluded what it did: a summary over all samples, or a trace of one.

A rule *fired* at a sample when its activation exceeds :data:`FIRED` (default 0.1);
its share, mean and location are taken over those samples. Both functions return
plain dicts (ready for JSON); :func:`summary_text` and :func:`trace_text` print them.
Whoever ran the inference may add sections of its own to a summary under ``context``
(a list of ``{"name", "lines", ...}``), printed after the rules and outputs.
"""
from __future__ import annotations

import numpy as np

from .compiled import membership
from .defuzzify import reduce_contributions
from .knowledge_base import Inference, dominant_rules

FIRED = 0.1


def summary(inf: Inference, *, threshold: float = FIRED) -> dict:
    """Per rule: share fired, mean (where fired) and max activation, centroid and bounding box."""
    kb = inf.knowledge_base
    n = int(np.prod(inf.shape)) if inf.shape else 1
    rules = []
    for rule in kb.rules:
        a = inf.firing[rule.id]
        on = a > threshold
        count = int(np.count_nonzero(on))
        entry = {"id": rule.id, "block": rule.block, "text": rule.text, "source": rule.source,
                 "share": count / n, "mean": float(a[on].mean()) if count else 0.0, "max": float(a.max())}
        if count and len(inf.shape) == 2:
            ys, xs = np.nonzero(on)
            w = a[on]
            entry["centroid"] = [float((xs * w).sum() / w.sum()), float((ys * w).sum() / w.sum())]
            entry["bbox"] = [int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())]
        rules.append(entry)
    outputs = []
    for var in kb.outputs:
        v = inf.outputs[var.name]
        q = np.percentile(v, [0, 10, 50, 90, 100])
        hist, edges = np.histogram(v, bins=10, range=var.range)
        outputs.append({"name": var.name, "range": list(var.range), "mean": float(v.mean()),
                        "min": q[0], "p10": q[1], "median": q[2], "p90": q[3], "max": q[4],
                        "histogram": hist.tolist(), "bin_edges": edges.tolist(),
                        "default_samples": inf.unfired[var.name]})
    clipped = [{"name": c.name, "below": c.clipped_low, "above": c.clipped_high} for c in inf.clipped
               if c.clipped_low or c.clipped_high]
    return {"samples": n, "shape": list(inf.shape), "threshold": threshold, "rules": rules,
            "outputs": outputs, "clipped_inputs": clipped}


def trace(inf: Inference, index: tuple[int, ...]) -> dict:
    """Everything that happened at one sample (``index`` into the percepts' shape, (row, column) in 2-D):
    inputs and their memberships, each rule's activation, each output's term levels,
    crisp value and the rule with the highest activation among those concluding it."""
    kb = inf.knowledge_base
    comp = kb.compiled
    flat = int(np.ravel_multi_index(index, inf.shape)) if inf.shape else 0
    x = {k: v[flat:flat + 1] for k, v in inf.inputs.items()}
    inputs = []
    for var in kb.inputs:
        value = float(x[var.name][0])
        inputs.append({"name": var.name, "value": value,
                       "memberships": {t: float(membership(var, t, x[var.name])[0]) for t in var.terms}})
    acts = [float(comp.strength(i, x)[0]) for i in range(len(comp.rules))]
    top = dominant_rules(comp, lambda r: np.array([acts[r]]))
    rules = [{"id": r.id, "block": r.block, "text": r.text, "source": r.source, "weight": r.weight,
              "activation": acts[i], "why": r.why} for i, r in enumerate(comp.rules)]
    outputs = []
    for name, plan in comp.outputs.items():
        contrib = [(comp.rules[r].id, plan.shapes[s].label, acts[r]) for r, s, _ in plan.contributions]
        entries = reduce_contributions(plan, [np.array([a]) for _, _, a in contrib])
        levels = {}
        for act, s, _ in entries:
            levels[plan.shapes[s].label] = max(levels.get(plan.shapes[s].label, 0.0), float(act[0]))
        outputs.append({"name": name, "value": float(inf.outputs[name].ravel()[flat]),
                        "defuzzify": plan.method, "aggregation": plan.aggregation, "term_levels": levels,
                        "fired": any(a > 0 for _, _, a in contrib),
                        "dominating_rule": top[name].at(0) if name in top else None})
    at = {"x": int(index[1]), "y": int(index[0])} if len(index) == 2 else {"index": [int(i) for i in index]}
    return {"at": at, "inputs": inputs, "rules": rules, "outputs": outputs}


def _bar(share: float, width: int = 20) -> str:
    full = int(round(share * width))
    return "#" * full + "." * (width - full)


def summary_text(s: dict) -> str:
    lines = [f"{s['samples']:,} samples {tuple(s['shape'])}; a rule fired where its activation > {s['threshold']:g}", "",
             f"{'rule':<28} {'fired':>7} {'':20} {'mean':>5} {'max':>5}  where (x, y)"]
    for r in sorted(s["rules"], key=lambda r: -r["share"]):
        where = ""
        if "centroid" in r:
            cx, cy = r["centroid"]
            x0, y0, x1, y1 = r["bbox"]
            where = f"centre ({cx:.0f}, {cy:.0f}) box ({x0}, {y0})-({x1}, {y1})"
        lines.append(f"{r['id']:<28} {100 * r['share']:6.1f}% {_bar(r['share'])} {r['mean']:5.2f} {r['max']:5.2f}  {where}")
    lines.append("")
    for o in s["outputs"]:
        lines.append(f"{o['name']} in [{o['range'][0]:g}, {o['range'][1]:g}]: mean {o['mean']:.3f}, "
                     f"p10 {o['p10']:.3f}, median {o['median']:.3f}, p90 {o['p90']:.3f} "
                     f"(min {o['min']:.3f}, max {o['max']:.3f}); default used at {o['default_samples']:,} samples")
        peak = max(o["histogram"]) or 1
        for count, lo, hi in zip(o["histogram"], o["bin_edges"], o["bin_edges"][1:]):
            lines.append(f"    {lo:7.3f} .. {hi:7.3f} {'#' * int(round(30 * count / peak)):<30} {count:,}")
    for c in s["clipped_inputs"]:
        lines.append(f"input {c['name']}: {c['below']:,} samples clipped up to its range, {c['above']:,} down")
    for section in s.get("context", []):
        lines += [""] + section["lines"]
    return "\n".join(lines)


def trace_text(t: dict) -> str:
    at = t["at"]
    lines = [f"at x={at['x']}, y={at['y']}" if "x" in at else f"at index {tuple(at['index'])}", "", "inputs:"]
    for i in t["inputs"]:
        ms = ", ".join(f"{k} {v:.3f}" for k, v in i["memberships"].items())
        lines.append(f"  {i['name']} = {i['value']:.4g}   ({ms})")
    lines += ["", "rules (activation = condition x weight):"]
    for r in sorted(t["rules"], key=lambda r: -r["activation"]):
        src = f"  [{r['source']}]" if r["source"] else ""
        lines.append(f"  {r['activation']:.3f}  {r['id']}: {r['text']}{src}")
    lines += ["", "outputs:"]
    for o in t["outputs"]:
        levels = ", ".join(f"{k} {v:.3f}" for k, v in o["term_levels"].items())
        state = f"dominated by {o['dominating_rule']}" if o["fired"] else "no rule fired: default"
        lines.append(f"  {o['name']} = {o['value']:.4g}  ({o['defuzzify']}; {state})")
        lines.append(f"      aggregated ({o['aggregation']}) term levels: {levels}")
    return "\n".join(lines)


def activation_maps(inf: Inference) -> dict[str, np.ndarray]:
    """Greyscale maps in [0, 1], one per rule (``rule-ID``) and per output (``output-NAME``).

    Rule maps show activation; output maps show the value scaled over the output's range.
    Only for two-dimensional percepts.
    """
    if len(inf.shape) != 2:
        return {}
    out = {f"rule-{rid}": np.asarray(inf.firing[rid]) for rid in inf.firing}
    for var in inf.knowledge_base.outputs:
        lo, hi = var.range
        out[f"output-{var.name}"] = (inf.outputs[var.name] - lo) / (hi - lo)
    return out
