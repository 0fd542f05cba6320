"""Why the engine concluded what it did: a summary over all samples, or a trace of one.

A rule *fired* at a sample when its activation exceeds :data:`FIRED` (default 0.1);
its share, mean and location are taken over those samples. An output rests on *weak
support* at a sample when some rule concluding it fires there but the strongest fires
below the knowledge's ``explain.weak_support``: a centroid's value does not shrink with
the firing, so a rule at 0.002 can set a strong value. Both functions return plain dicts
(ready for JSON, numbers without float noise); :func:`summary_text` and
:func:`trace_text` print them.
Whoever ran the inference may add sections of its own to a summary under ``context``
(a list of ``{"name", "lines", ...}``), printed after the rules and outputs.
"""
from __future__ import annotations

import numpy as np

from .compiled import membership
from .defuzzify import reduce_contributions
from .knowledge_base import Inference, dominant_rules

FIRED = 0.1
#: ``explain.weak_support`` for a knowledge base that does not define it (the shipped one does).
WEAK_SUPPORT = 0.05


def clean(v: float) -> float:
    """A number without float noise: 9 decimals at most, and no -0 (``-9.1e-18`` is 0)."""
    return round(float(v), 9) + 0.0


def weak_support(kb) -> float:
    return float(kb.parameters.get("explain.weak_support", WEAK_SUPPORT))


def _disabled(kb) -> list[dict]:
    return [{"id": r.id, "block": r.block, "text": r.text} for r in kb.knowledge.rules if not r.enabled]


def summary(inf: Inference, *, threshold: float = FIRED, each=None) -> dict:
    """Per rule: share fired, mean (where fired) and max activation, centroid, bounding box,
    and the box of the middle 90% of its fired samples (a few stray pixels make the
    bounding box the whole image); per output its distribution and where it rests on weak
    support. Each rule's activation is computed once, and given to ``each(rule_id, activation)``
    when a caller wants it too (the report's maps)."""
    kb = inf.knowledge_base
    comp = kb.compiled
    n = int(np.prod(inf.shape)) if inf.shape else 1
    rules = []
    weak = weak_support(kb)
    concludes: dict[str, set[str]] = {}
    for name, plan in comp.outputs.items():
        for r, _, _ in plan.contributions:
            concludes.setdefault(comp.rules[r].id, set()).add(name)
    top = {name: np.zeros(inf.shape, np.float32) for name in comp.outputs}  # each output's strongest rule
    for rule in kb.rules:
        a = np.asarray(inf.firing[rule.id])
        if each is not None:
            each(rule.id, a)
        for name in concludes.get(rule.id, ()):
            np.maximum(top[name], a.reshape(inf.shape), out=top[name])
        on = a > threshold
        count = int(np.count_nonzero(on))
        entry = {"id": rule.id, "block": rule.block, "text": rule.text, "source": rule.source,
                 "share": clean(count / n), "mean": clean(a[on].mean()) if count else 0.0, "max": clean(a.max())}
        if count and len(inf.shape) == 2:
            ys, xs = np.nonzero(on)
            w = a[on]
            entry["centroid"] = [clean((xs * w).sum() / w.sum()), clean((ys * w).sum() / w.sum())]
            entry["bbox"] = [int(xs.min()), int(ys.min()), int(xs.max()), int(ys.max())]
            # where most of it is: the box holding the middle 90% of its fired samples on each axis
            qx, qy = np.percentile(xs, [5, 95]), np.percentile(ys, [5, 95])
            entry["core_box"] = [int(qx[0]), int(qy[0]), int(qx[1]), int(qy[1])]
        rules.append(entry)
    outputs = []
    for var in kb.outputs:
        v = inf.outputs[var.name]
        q = np.percentile(v, [0, 10, 50, 90, 100])
        hist, edges = np.histogram(v, bins=10, range=var.range)
        thin = (top[var.name] > 0) & (top[var.name] < weak)
        outputs.append({"name": var.name, "range": list(var.range), "mean": clean(v.mean()),
                        "min": clean(q[0]), "p10": clean(q[1]), "median": clean(q[2]), "p90": clean(q[3]),
                        "max": clean(q[4]), "histogram": hist.tolist(), "bin_edges": [clean(e) for e in edges],
                        "default_samples": inf.unfired[var.name], "default": clean(var.default),
                        "weak_samples": int(np.count_nonzero(thin)),
                        "weak_mean": clean(np.asarray(v).reshape(inf.shape)[thin].mean()) if thin.any() else None})
    clipped = [{"name": c.name, "below": c.clipped_low, "above": c.clipped_high} for c in inf.clipped
               if c.clipped_low or c.clipped_high]
    return {"samples": n, "shape": list(inf.shape), "threshold": threshold, "weak_support": weak, "rules": rules,
            "disabled": _disabled(kb), "outputs": outputs, "clipped_inputs": clipped}


def trace(inf: Inference, index: tuple[int, ...], *, all_rules: bool = True) -> dict:
    """Everything that happened at one sample (``index`` into the percepts' shape, (row, column) in 2-D):
    inputs and their memberships, each rule's activation, each output's term levels,
    crisp value and the rule with the highest activation among those concluding it, and
    whether it rests on weak support. Rules that do not fire there are left out unless
    ``all_rules`` (their count is ``rules_not_firing``)."""
    kb = inf.knowledge_base
    comp = kb.compiled
    flat = int(np.ravel_multi_index(index, inf.shape)) if inf.shape else 0
    x = {k: v[flat:flat + 1] for k, v in inf.inputs.items()}
    inputs = []
    for var in kb.inputs:
        value = float(x[var.name][0])
        memberships = {t: clean(membership(var, t, x[var.name])[0]) for t in var.terms}
        best = max(memberships, key=memberships.get, default=None)
        inputs.append({"name": var.name, "value": clean(value), "memberships": memberships,
                       "term": best if best is not None and memberships[best] >= 0.5 else None})
    acts = [float(comp.strength(i, x)[0]) for i in range(len(comp.rules))]
    top = dominant_rules(comp, lambda r: np.array([acts[r]]))
    rules = [{"id": r.id, "block": r.block, "text": r.text, "source": r.source, "weight": r.weight,
              "activation": clean(acts[i]), "why": r.why} for i, r in enumerate(comp.rules)
             if all_rules or clean(acts[i]) > 0]
    weak = weak_support(kb)
    outputs = []
    for name, plan in comp.outputs.items():
        contrib = [(comp.rules[r].id, plan.shapes[s].label, acts[r]) for r, s, _ in plan.contributions]
        entries = reduce_contributions(plan, [np.array([a]) for _, _, a in contrib])
        levels = {}
        for act, s, _ in entries:
            levels[plan.shapes[s].label] = clean(max(levels.get(plan.shapes[s].label, 0.0), float(act[0])))
        strongest = clean(max((a for _, _, a in contrib), default=0.0))
        outputs.append({"name": name, "value": clean(inf.outputs[name].ravel()[flat]),
                        "defuzzify": plan.method, "aggregation": plan.aggregation, "term_levels": levels,
                        "fired": strongest > 0, "support": strongest, "weak_support": 0 < strongest < weak,
                        "dominating_rule": top[name].at(0) if name in top else None})
    at = {"x": int(index[1]), "y": int(index[0])} if len(index) == 2 else {"index": [int(i) for i in index]}
    return {"at": at, "inputs": inputs, "rules": rules, "rules_not_firing": len(comp.rules) - len(rules)
            if not all_rules else 0, "disabled": _disabled(kb), "weak_support": weak, "outputs": outputs}


def _bar(share: float, width: int = 20) -> str:
    full = int(round(share * width))
    return "#" * full + "." * (width - full)


def summary_text(s: dict) -> str:
    width = max([4] + [len(r["id"]) for r in s["rules"]])
    lines = [f"{s['samples']:,} samples {tuple(s['shape'])}; a rule fired where its activation > {s['threshold']:g}", "",
             f"{'rule':<{width}} {'fired':>7} {'':20} {'mean':>5} {'max':>5}  where (x, y)"]
    for r in sorted(s["rules"], key=lambda r: -r["share"]):
        where = ""
        if "centroid" in r:
            cx, cy = r["centroid"]
            x0, y0, x1, y1 = r["bbox"]
            where = f"centre ({cx:.0f}, {cy:.0f}) box ({x0}, {y0})-({x1}, {y1})"
            if "core_box" in r and r["core_box"] != r["bbox"]:
                a0, b0, a1, b1 = r["core_box"]
                where += f", 90% in ({a0}, {b0})-({a1}, {b1})"
        lines.append(f"{r['id']:<{width}} {100 * r['share']:6.1f}% {_bar(r['share'])} {r['mean']:5.2f} "
                     f"{r['max']:5.2f}  {where}")
    for r in s.get("disabled", []):
        lines.append(f"{r['id']:<{width}} disabled")
    lines.append("")
    for o in s["outputs"]:
        lines.append(f"{o['name']} in [{o['range'][0]:g}, {o['range'][1]:g}]: mean {o['mean']:.3f}, "
                     f"p10 {o['p10']:.3f}, median {o['median']:.3f}, p90 {o['p90']:.3f} "
                     f"(min {o['min']:.3f}, max {o['max']:.3f}); default used at {o['default_samples']:,} samples")
        if o.get("weak_samples"):
            lines.append(f"  warning: weak support at {o['weak_samples']:,} samples "
                         f"({100 * o['weak_samples'] / s['samples']:.1f}%): its strongest rule fires below "
                         f"{s['weak_support']:g} there, yet its mean there is {o['weak_mean']:.3f} "
                         f"(default {o['default']:g})")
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
        term = f" ({i['term']})" if i.get("term") else ""
        lines.append(f"  {i['name']} = {i['value']:.4g}{term}   ({ms})")
    lines += ["", "rules (activation = condition x weight):"]
    for r in sorted(t["rules"], key=lambda r: -r["activation"]):
        src = f"  [{r['source']}]" if r["source"] else ""
        lines.append(f"  {r['activation']:.3f}  {r['id']}: {r['text']}{src}")
    if t.get("rules_not_firing"):
        lines.append(f"  ({t['rules_not_firing']} rules do not fire here; --all lists them)")
    for r in t.get("disabled", []):
        lines.append(f"  disabled  {r['id']}: {r['text']}")
    lines += ["", "outputs:"]
    for o in t["outputs"]:
        levels = ", ".join(f"{k} {v:.3f}" for k, v in o["term_levels"].items())
        state = f"dominated by {o['dominating_rule']}" if o["fired"] else "no rule fired: default"
        lines.append(f"  {o['name']} = {o['value']:.4g}  ({o['defuzzify']}; {state})")
        lines.append(f"      aggregated ({o['aggregation']}) term levels: {levels}")
        if o.get("weak_support"):
            lines.append(f"      warning: weak support: its strongest rule fires at {o['support']:.3g}, below "
                         f"{t['weak_support']:g}, yet it sets the value")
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
