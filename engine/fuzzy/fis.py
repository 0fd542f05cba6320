"""The knowledge in MATLAB's FIS format (Fuzzy Logic Toolbox, also Octave's
fuzzy-logic-toolkit), out and back in.

A FIS is one Mamdani system: one set of operators, one defuzzifier, and rules that are a
flat ``and`` or a flat ``or`` of conditions, each variable at most once. :func:`to_fis`
therefore writes each rule in disjunctive normal form, one FIS rule per conjunction (the
same consequents and weight; exact under ``max`` aggregation, since min and product
implications grow with the activation). What a FIS cannot say is named in the notes and,
where a rule cannot be written at all (a hedge, a variable twice in one conjunction), the
rule is left out and named. MATLAB has no output default: with no rule firing it answers
the middle of the range. Comment lines (``%``, which MATLAB's reader skips) keep each rule's
id and each output's kbpaint default and resolution, and :func:`from_fis` reads them back, joining a rule
written as several conjunctions into one again.
"""
from __future__ import annotations

import re

from ..errors import KbpaintError, Location, Problem
from .fll import conditions_inward, number_text
from .rule_text import Is, Or

#: kbpaint's parameter order -> MATLAB's, for the functions whose orders differ.
ORDER = {"gaussmf": (1, 0), "gauss2mf": (1, 0, 3, 2), "sigmf": (1, 0), "dsigmf": (1, 0, 3, 2),
         "psigmf": (1, 0, 3, 2)}
FUNCTIONS = {"trimf", "trapmf", "gaussmf", "gauss2mf", "gbellmf", "sigmf", "dsigmf", "psigmf", "pimf", "smf", "zmf"}
DEFUZZ = {"sampled_centroid": "centroid", "centroid": "centroid", "bisector": "bisector", "mom": "mom",
          "som": "som", "lom": "lom"}
OPS = {"and": {"min": "min", "product": "prod"}, "or": {"max": "max", "probor": "probor"},
       "implication": {"min": "min", "product": "prod"}, "aggregation": {"max": "max", "sum": "sum",
                                                                         "probor": "probor"}}


def _dnf(expr) -> list[list[Is]]:
    """The antecedent as an ``or`` of ``and``-lists of conditions (negations already on conditions)."""
    if isinstance(expr, Is):
        return [[expr]]
    if isinstance(expr, Or):
        return [c for item in expr.items for c in _dnf(item)]
    out = [[]]
    for item in expr.items:
        out = [a + b for a in out for b in _dnf(item)]
    return out


def to_fis(kb, name: str = "kbpaint") -> tuple[str, list[str]]:
    """The knowledge base as FIS text, and notes on what FIS could not say exactly."""
    k = kb.knowledge
    notes: set[str] = set()
    inputs, outputs = kb.inputs, kb.outputs
    blocks = [b for b in k.blocks.values() if any(r.enabled for r in b.rules)]
    plans = kb.compiled.outputs
    system = dict(blocks[0].operators) if blocks else {"and": "min", "or": "max", "implication": "min"}
    for b in blocks[1:]:
        for op in ("and", "or", "implication"):
            if b.operators[op] != system[op]:
                notes.add(f"block '{b.name}': {op} {b.operators[op]} differs from the system's {system[op]}; "
                          "a FIS has one")
    aggregations = {p.aggregation for p in plans.values()}
    system["aggregation"] = sorted(aggregations)[0] if aggregations else "max"
    if len(aggregations) > 1:
        notes.add(f"outputs aggregate by {', '.join(sorted(aggregations))}; a FIS has one ({system['aggregation']})")
    methods = {(v.defuzzify or plans[v.name].method) for v in outputs}
    method = sorted(methods)[0] if methods else "sampled_centroid"
    if len(methods) > 1:
        notes.add(f"outputs defuzzify by {', '.join(sorted(methods))}; a FIS has one ({method})")
    if method == "centroid":
        notes.add("the exact centroid becomes MATLAB's centroid on its sampled range")
    resolutions = {v.resolution or 101 for v in outputs}
    if resolutions != {101}:
        notes.add(f"output resolutions {sorted(resolutions)}: MATLAB's evalfis samples 101 points unless told")
    index = {v.name: i for i, v in enumerate(inputs)}
    oindex = {v.name: i for i, v in enumerate(outputs)}
    terms = {v.name: list(v.terms) for v in [*inputs, *outputs]}
    lines: list[str] = []
    for b in blocks:
        for r in (r for r in b.rules if r.enabled):
            if any(c.hedges for c in r.consequents):
                notes.add(f"rule '{r.id}' is left out: a FIS has no hedges")
                continue
            then = [0] * len(outputs)
            for c in r.consequents:
                then[oindex[c.variable.text]] = terms[c.variable.text].index(c.term.text) + 1
            conjunctions = _dnf(conditions_inward(r, b.operators, notes))
            rows = []
            for conj in conjunctions:
                cells = [0] * len(inputs)
                for c in conj:
                    i = index[c.variable.text]
                    if c.hedges or cells[i]:
                        break
                    t = terms[c.variable.text].index(c.term.text) + 1
                    cells[i] = -t if c.negated else t
                else:
                    rows.append(cells)
                    continue
                rows = None
                break
            if rows is None:
                notes.add(f"rule '{r.id}' is left out: a hedge, or one variable twice in a conjunction")
                continue
            if len(rows) > 1 and system["aggregation"] != "max":
                notes.add(f"rule '{r.id}': its {len(rows)} conjunctions as separate rules are exact only "
                          "under max aggregation")
            connection = 1
            if len(rows) > 1 and all(sum(1 for c in row if c) == 1 for row in rows) and \
                    len({next(i for i, c in enumerate(row) if c) for row in rows}) == len(rows):
                merged = [0] * len(inputs)   # a flat 'or' of conditions on different variables: one OR rule
                for row in rows:
                    for i, c in enumerate(row):
                        merged[i] = merged[i] or c
                rows, connection = [merged], 2
            for row in rows:
                lines.append(f"% rule {r.id}")
                lines.append(f"{' '.join(map(str, row))}, {' '.join(map(str, then))} ({number_text(r.weight)}) : {connection}")
    out = [f"% {name}: kbpaint knowledge in MATLAB's FIS; '% rule' and '% default' comments are kbpaint's own",
           "[System]", f"Name='{name}'", "Type='mamdani'", "Version=2.0", f"NumInputs={len(inputs)}",
           f"NumOutputs={len(outputs)}", f"NumRules={sum(1 for ln in lines if not ln.startswith('%'))}",
           f"AndMethod='{OPS['and'][system['and']]}'", f"OrMethod='{OPS['or'][system['or']]}'",
           f"ImpMethod='{OPS['implication'][system['implication']]}'",
           f"AggMethod='{OPS['aggregation'][system['aggregation']]}'", f"DefuzzMethod='{DEFUZZ[method]}'"]
    for kind, variables in (("Input", inputs), ("Output", outputs)):
        for i, v in enumerate(variables, 1):
            out += ["", f"[{kind}{i}]", f"Name='{v.name}'", f"Range=[{number_text(v.range[0])} {number_text(v.range[1])}]",
                    f"NumMFs={len(v.terms)}"]
            if kind == "Output":
                out.insert(len(out) - 3, f"% default {number_text(v.default)} resolution {v.resolution or 101}")
                if v.default != (v.range[0] + v.range[1]) / 2:
                    notes.add("MATLAB answers the middle of an output's range where no rule fires, not "
                              "kbpaint's default (kept in a comment)")
            for j, t in enumerate(v.terms.values(), 1):
                order = ORDER.get(t.function, range(len(t.params)))
                out.append(f"MF{j}='{t.name}':'{t.function}',[{' '.join(number_text(t.params[p]) for p in order)}]")
    out += ["", "[Rules]", *lines]
    if k.parameters:
        notes.add(f"{len(k.parameters)} parameters are not in FIS: their values are written into the numbers")
    return "\n".join(out) + "\n", sorted(notes)


_KEY = re.compile(r"^(?P<key>\w+)\s*=\s*(?P<value>.*)$")
_MF = re.compile(r"^'(?P<name>[^']*)'\s*:\s*'(?P<fn>[^']*)'\s*,\s*\[(?P<params>[^\]]*)\]$")
_RULE = re.compile(r"^(?P<ante>[-\d\s.]+),(?P<cons>[-\d\s.]+)\((?P<weight>[\d.eE+-]+)\)\s*:\s*(?P<conn>[12])\s*$")
FROM_OPS = {"and": {"min": "min", "prod": "product"}, "or": {"max": "max", "probor": "probor"},
            "implication": {"min": "min", "prod": "product"},
            "aggregation": {"max": "max", "sum": "sum", "probor": "probor"}}
FROM_DEFUZZ = {"centroid": "sampled_centroid", "bisector": "bisector", "mom": "mom", "som": "som", "lom": "lom"}


def from_fis(text: str, file: str) -> tuple[dict, list[str]]:
    """A Mamdani FIS as a kbpaint knowledge file (a dict to write as YAML), and notes.
    Raises :class:`KbpaintError` with every problem at file:line:column."""
    problems: list[Problem] = []
    notes: list[str] = []
    system: dict[str, str] = {}
    sections: list[tuple[str, dict]] = []
    rules: list[tuple[int, str, list[int], list[int], float, int]] = []
    rule_id = None
    where = "prelude"
    for no, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("%"):
            rule = re.match(r"%\s*rule\s+(\S+)\s*$", line)
            kept = re.match(r"%\s*default\s+(\S+)\s+resolution\s+(\d+)\s*$", line)
            if rule:
                rule_id = rule[1]
            elif kept and sections:
                sections[-1][1]["default"], sections[-1][1]["resolution"] = float(kept[1]), int(kept[2])
            continue
        if line.startswith("["):
            where = line.strip("[]")
            if where.startswith(("Input", "Output")):
                sections.append((where, {"terms": {}, "line": no, "default": None}))
            continue
        col = raw.index(line[0]) + 1
        if where == "Rules":
            m = _RULE.match(line)
            if not m:
                problems.append(Problem(f"rule '{line}': expected 'in1 in2 ..., out1 ... (weight) : 1|2'",
                                        Location(file, no, col)))
                continue
            rules.append((no, rule_id, [int(float(v)) for v in m["ante"].split()],
                          [int(float(v)) for v in m["cons"].split()], float(m["weight"]), int(m["conn"])))
            rule_id = None
            continue
        m = _KEY.match(line)
        if not m:
            problems.append(Problem(f"'{line}': expected Key=value", Location(file, no, col)))
            continue
        key, value = m["key"], m["value"].strip()
        vcol = raw.index(value) + 1 if value else col
        if where == "System":
            system[key] = value.strip("'")
            if key == "Type" and system[key] != "mamdani":
                problems.append(Problem(f"Type '{system[key]}': kbpaint reads Mamdani systems only",
                                        Location(file, no, vcol)))
        elif sections:
            sec = sections[-1][1]
            if key == "Name":
                sec["name"] = value.strip("'")
            elif key == "Range":
                try:
                    sec["range"] = [float(v) for v in value.strip("[]").split()]
                except ValueError:
                    problems.append(Problem(f"Range {value}: expected [low high]", Location(file, no, vcol)))
            elif key.startswith("MF"):
                mf = _MF.match(value)
                if not mf or mf["fn"] not in FUNCTIONS:
                    problems.append(Problem(f"membership function {value}: kbpaint has no "
                                            f"{mf['fn'] if mf else 'such'} function", Location(file, no, vcol),
                                            f"kbpaint's: {', '.join(sorted(FUNCTIONS))}"))
                    continue
                params = [float(v) for v in mf["params"].replace(",", " ").split()]
                order = ORDER.get(mf["fn"])
                if order:
                    back = [0.0] * len(params)
                    for i, j in enumerate(order):
                        back[j] = params[i]
                    params = back
                sec["terms"][mf["name"]] = {mf["fn"]: params}
    if problems:
        raise KbpaintError(problems)
    ops = {}
    for word, key in (("and", "AndMethod"), ("or", "OrMethod"), ("implication", "ImpMethod"),
                      ("aggregation", "AggMethod")):
        value = system.get(key, {"and": "min", "or": "max", "implication": "min", "aggregation": "max"}[word])
        if value not in FROM_OPS[word]:
            raise KbpaintError(f"{file}: {key} '{value}' has no kbpaint equivalent",
                               hint=f"one of {', '.join(FROM_OPS[word])}")
        ops[word] = FROM_OPS[word][value]
    defuzz = system.get("DefuzzMethod", "centroid")
    if defuzz not in FROM_DEFUZZ:
        raise KbpaintError(f"{file}: DefuzzMethod '{defuzz}' has no kbpaint equivalent")
    inputs = [s for n, s in sections if n.startswith("Input")]
    outputs = [s for n, s in sections if n.startswith("Output")]
    variables = {}
    for kind, group in (("input", inputs), ("output", outputs)):
        for s in group:
            v = {"kind": kind, "range": s.get("range", [0, 1])}
            if kind == "output":
                v["defuzzify"] = FROM_DEFUZZ[defuzz]
                mid = (v["range"][0] + v["range"][1]) / 2
                v["default"] = s["default"] if s["default"] is not None else mid
                if s.get("resolution"):
                    v["resolution"] = s["resolution"]
            v["terms"] = s["terms"]
            variables[s["name"]] = v
    names = [list(s["terms"]) for s in inputs]
    onames = [list(s["terms"]) for s in outputs]
    out_rules, seen = [], {}
    for no, rid, ante, cons, weight, conn in rules:
        if len(ante) != len(inputs) or len(cons) != len(outputs):
            problems.append(Problem(f"rule has {len(ante)} inputs and {len(cons)} outputs; the system "
                                    f"{len(inputs)} and {len(outputs)}", Location(file, no, 1)))
            continue
        try:
            conds = [f"{inputs[i]['name']} is {'not ' if c < 0 else ''}{names[i][abs(c) - 1]}"
                     for i, c in enumerate(ante) if c]
            then = [f"{outputs[i]['name']} is {onames[i][abs(c) - 1]}" for i, c in enumerate(cons) if c]
        except IndexError:
            problems.append(Problem("rule names a membership function the variable does not have",
                                    Location(file, no, 1)))
            continue
        if any(c < 0 for c in cons):
            notes.append(f"line {no}: a negated consequent has no kbpaint meaning; it is read as the term")
        text = f"if {(' and ' if conn == 1 else ' or ').join(conds)} then {' and '.join(then)}"
        rid = rid or f"rule-{len(out_rules) + 1}"
        if rid in seen:  # one kbpaint rule written as several conjunctions: joined back with 'or'
            prev = seen[rid]
            if prev["rule"].split(" then ", 1)[1] == text.split(" then ", 1)[1]:
                a, b = prev["rule"].split(" then ", 1)[0][3:], text.split(" then ", 1)[0][3:]
                prev["rule"] = f"if ({a}) or ({b}) then {text.split(' then ', 1)[1]}"
                continue
            rid = f"{rid}-{len(out_rules) + 1}"
        entry = {"id": rid, "rule": text}
        if weight != 1:
            entry["weight"] = weight
        seen[rid] = entry
        out_rules.append(entry)
    if problems:
        raise KbpaintError(problems)
    block = {"name": system.get("Name", "fis"), "operators": ops, "rules": out_rules}
    return {"variables": variables, "blocks": [block]}, notes
