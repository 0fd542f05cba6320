"""Random rule bases written both as kbpaint YAML and as scikit-fuzzy ControlSystems."""
from __future__ import annotations

import numpy as np
import yaml

OPS_AND = {"min": np.fmin, "product": np.multiply}
OPS_OR = {"max": np.fmax, "probor": lambda a, b: a + b - a * b}


def random_terms(rng, universe, count):
    """trimf / trapmf terms whose breakpoints lie on the universe's sample points.

    Breakpoints are distinct except for shoulders at the ends of the range: a step
    inside the range is not piecewise linear, and interpolating it is not exact.
    """
    terms = {}
    last = len(universe) - 1
    for k in range(count):
        kind = str(rng.choice(["trimf", "trapmf"]))
        n = 3 if kind == "trimf" else 4
        idx = np.sort(rng.choice(len(universe), size=n, replace=False))
        shoulder = rng.random()
        if shoulder < 0.2:
            idx[:2] = 0
        elif shoulder < 0.4:
            idx[-2:] = last
        terms[f"t{k}"] = (kind, [float(universe[i]) for i in idx])
    return terms


def random_condition(rng, inputs, depth=0):
    r = rng.random()
    if depth < 2 and r < 0.35:
        op = str(rng.choice(["and", "or"]))
        parts = [random_condition(rng, inputs, depth + 1) for _ in range(rng.integers(2, 4))]
        return (op, parts)
    if depth < 2 and r < 0.45:
        return ("not", random_condition(rng, inputs, depth + 1))
    name = str(rng.choice(list(inputs)))
    term = str(rng.choice(list(inputs[name]["terms"])))
    return ("is", name, term, bool(rng.random() < 0.2))


def to_text(c, top=True):
    if c[0] == "is":
        return f"{c[1]} is {'not ' if c[3] else ''}{c[2]}"
    if c[0] == "not":
        return f"not ({to_text(c[1], False)})" if c[1][0] != "is" else f"not {to_text(c[1], False)}"
    text = f" {c[0]} ".join(to_text(p, False) for p in c[1])
    return text if top else f"({text})"


def to_skfuzzy(c, ants):
    if c[0] == "is":
        t = ants[c[1]][c[2]]
        return ~t if c[3] else t
    if c[0] == "not":
        return ~to_skfuzzy(c[1], ants)
    parts = [to_skfuzzy(p, ants) for p in c[1]]
    acc = parts[0]
    for p in parts[1:]:
        acc = (acc & p) if c[0] == "and" else (acc | p)
    return acc


def random_system(seed, method="centroid"):
    rng = np.random.default_rng(seed)
    inputs = {}
    for i in range(rng.integers(1, 4)):
        lo = float(rng.choice([0.0, -1.0, 2.0]))
        hi = lo + float(rng.choice([1.0, 2.5, 10.0]))
        u = np.linspace(lo, hi, int(rng.integers(11, 42)))
        inputs[f"in{i}"] = {"range": [lo, hi], "universe": u, "terms": random_terms(rng, u, int(rng.integers(2, 5)))}
    lo = float(rng.choice([0.0, -3.0]))
    hi = lo + float(rng.choice([1.0, 7.0]))
    res = int(rng.integers(21, 102))
    ou = np.linspace(lo, hi, res)
    out_terms = random_terms(rng, ou, int(rng.integers(2, 6)))
    ops = {"and": str(rng.choice(["min", "product"])), "or": str(rng.choice(["max", "probor"]))}
    rules = []
    for r in range(int(rng.integers(1, 9))):
        rules.append({"cond": random_condition(rng, inputs), "term": str(rng.choice(list(out_terms))),
                      "weight": float(np.round(rng.uniform(0.2, 1.0), 3)) if rng.random() < 0.5 else 1.0})
    return {"inputs": inputs, "out": {"range": [lo, hi], "universe": ou, "terms": out_terms, "res": res},
            "ops": ops, "rules": rules, "method": method}


def system_yaml(sysd) -> str:
    variables = {}
    for name, v in sysd["inputs"].items():
        variables[name] = {"kind": "input", "range": v["range"],
                           "terms": {t: {k: p} for t, (k, p) in v["terms"].items()}}
    o = sysd["out"]
    variables["out"] = {"kind": "output", "range": o["range"], "resolution": o["res"], "defuzzify": sysd["method"],
                        "default": o["range"][0], "terms": {t: {k: p} for t, (k, p) in o["terms"].items()}}
    rules = []
    for i, r in enumerate(sysd["rules"]):
        rule = {"id": f"r{i}", "if": to_text(r["cond"]), "then": f"out is {r['term']}"}
        if r["weight"] != 1.0:
            rule["weight"] = r["weight"]
        rules.append(rule)
    doc = {"variables": variables,
           "blocks": [{"name": "b", "operators": dict(sysd["ops"], implication="min", aggregation="max"),
                       "rules": rules}]}
    return yaml.safe_dump(doc, sort_keys=False)


def skfuzzy_simulation(sysd):
    import skfuzzy as fuzz
    from skfuzzy import control as ctrl

    ants = {}
    for name, v in sysd["inputs"].items():
        a = ctrl.Antecedent(v["universe"], name)
        for t, (k, p) in v["terms"].items():
            a[t] = getattr(fuzz, k)(a.universe, p)
        ants[name] = a
    o = sysd["out"]
    out = ctrl.Consequent(o["universe"], "out", defuzzify_method=sysd["method"])
    for t, (k, p) in o["terms"].items():
        out[t] = getattr(fuzz, k)(out.universe, p)
    rules = []
    for r in sysd["rules"]:
        cons = out[r["term"]] % r["weight"] if r["weight"] != 1.0 else out[r["term"]]
        rules.append(ctrl.Rule(to_skfuzzy(r["cond"], ants), cons,
                               and_func=OPS_AND[sysd["ops"]["and"]], or_func=OPS_OR[sysd["ops"]["or"]]))
    return ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules), cache=False, lenient=True)
