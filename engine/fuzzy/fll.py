"""The knowledge in fuzzylite's FLL format, out and back in.

:func:`to_fll` writes a compiled knowledge base as an FLL engine: one ``InputVariable``
per input the rules read, one ``OutputVariable`` per output (aggregation, defuzzifier,
default), one ``RuleBlock`` per block with its operators, every rule with its weight
(``with W``). Parameters are resolved first, so their values stand in the terms and
weights. FLL cannot say a rule's id, source or reason: they go into a comment line
before each rule, which :func:`from_fll` reads back.

What FLL cannot say exactly is named in the returned notes:
- ``centroid`` (kbpaint's exact one) becomes fuzzylite's ``Centroid``, which samples;
- fuzzylite's ``Centroid`` samples the midpoints of ``resolution`` intervals where
  kbpaint's ``sampled_centroid`` samples ``resolution`` points from end to end (a
  difference of a fraction of one sample spacing);
- ``extremely`` (m³ here) has no FLL hedge;
- ``not (...)`` over a parenthesised condition is written by De Morgan's law with the
  block's own dual operators (exact for min/max and product/probor).

:func:`from_fll` turns an FLL engine (Mamdani, the terms above) into a kbpaint knowledge
file; what has no kbpaint meaning (Takagi-Sugeno terms and defuzzifiers, other hedges,
other activation methods) is an error at its line and column.
"""
from __future__ import annotations

import re

from ..errors import KbpaintError, Location, Problem
from .rule_text import negates_compound, negations_inward, to_text

#: kbpaint membership function -> (FLL term, order of kbpaint's parameters in FLL's).
TERMS = {
    "trimf": ("Triangle", (0, 1, 2)),
    "trapmf": ("Trapezoid", (0, 1, 2, 3)),
    "gaussmf": ("Gaussian", (0, 1)),
    "gauss2mf": ("GaussianProduct", (0, 1, 2, 3)),
    "gbellmf": ("Bell", (2, 0, 1)),             # centre, width, slope
    "sigmf": ("Sigmoid", (0, 1)),               # inflection, slope
    "dsigmf": ("SigmoidDifference", (0, 1, 3, 2)),   # left, rising, falling, right
    "psigmf": ("SigmoidProduct", (0, 1, 3, 2)),
    "pimf": ("PiShape", (0, 1, 2, 3)),
    "smf": ("SShape", (0, 1)),
    "zmf": ("ZShape", (0, 1)),
}
AND = {"min": "Minimum", "product": "AlgebraicProduct"}
OR = {"max": "Maximum", "probor": "AlgebraicSum"}
IMPLICATION = {"min": "Minimum", "product": "AlgebraicProduct"}
AGGREGATION = {"max": "Maximum", "sum": "BoundedSum", "probor": "AlgebraicSum"}
DEFUZZIFY = {"sampled_centroid": "Centroid", "centroid": "Centroid", "bisector": "Bisector",
             "mom": "MeanOfMaximum", "som": "SmallestOfMaximum", "lom": "LargestOfMaximum"}
HEDGES = {"very", "somewhat"}
DUAL = {"min": "max", "max": "min", "product": "probor", "probor": "product"}


def number_text(v: float) -> str:
    """The shortest text that reads back as the same float."""
    text = repr(float(v))
    return text[:-2] if text.endswith(".0") else text


def conditions_inward(rule, ops: dict, notes: set):
    """``rule``'s condition with its negations on the conditions (De Morgan), noting when the
    block's operators are not duals and the rewrite is approximate."""
    if negates_compound(rule.antecedent) and DUAL.get(ops["and"]) != ops["or"]:
        notes.add(f"rule '{rule.id}': not (...) by De Morgan's law is approximate with and: {ops['and']}, "
                  f"or: {ops['or']}")
    return negations_inward(rule.antecedent)


def _comment(text: str | None) -> str:
    return " ".join((text or "").split())


def to_fll(kb, name: str = "kbpaint") -> tuple[str, list[str]]:
    """The knowledge base as FLL text, and notes on what FLL could not say exactly."""
    k = kb.knowledge
    notes: set[str] = set()
    out = [f"# {name}: kbpaint knowledge in fuzzylite's FLL. Parameters are resolved into the numbers;",
           "# the '# rule', '# source' and '# why' comments before each rule are read back by 'kbpaint rules import'.",
           f"Engine: {name}"]
    for var in kb.inputs:
        out += [f"InputVariable: {var.name}"]
        if var.doc:
            out.append(f"  description: {_comment(var.doc)}")
        out += ["  enabled: true", f"  range: {number_text(var.range[0])} {number_text(var.range[1])}", "  lock-range: true"]
        out += [_term(t) for t in var.terms.values()]
    for plan in kb.compiled.outputs.values():
        var = plan.variable
        out += [f"OutputVariable: {var.name}"]
        if var.doc:
            out.append(f"  description: {_comment(var.doc)}")
        method = var.defuzzify or plan.method
        if method == "centroid":
            notes.add("the exact centroid becomes fuzzylite's sampled Centroid")
        resolution = f" {var.resolution or 101}" if DEFUZZIFY[method] in ("Centroid", "Bisector") else ""
        out += ["  enabled: true", f"  range: {number_text(var.range[0])} {number_text(var.range[1])}", "  lock-range: false",
                f"  aggregation: {AGGREGATION[plan.aggregation]}", f"  defuzzifier: {DEFUZZIFY[method]}{resolution}",
                f"  default: {number_text(var.default)}", "  lock-previous: false"]
        out += [_term(t) for t in var.terms.values()]
    for block in k.blocks.values():
        rules = [r for r in block.rules if r.enabled]
        if not rules:
            continue
        ops = block.operators
        out += [f"RuleBlock: {block.name}"]
        if block.doc:
            out.append(f"  description: {_comment(block.doc)}")
        out += ["  enabled: true", f"  conjunction: {AND[ops['and']]}", f"  disjunction: {OR[ops['or']]}",
                f"  implication: {IMPLICATION[ops['implication']]}", "  activation: General"]
        for r in rules:
            for h in _hedges(r):
                if h not in HEDGES:
                    notes.add(f"rule '{r.id}': the hedge '{h}' has no FLL equivalent; written as it is, "
                              "fuzzylite reads it as its own")
            out.append(f"  # rule {r.id}")
            out += [f"  # {key}: {_comment(v)}" for key, v in (("source", r.source), ("why", r.why)) if v]
            then = " and ".join(f"{c.variable.text} is {' '.join([h.text for h in c.hedges] + [c.term.text])}"
                                for c in r.consequents)
            weight = f" with {number_text(r.weight)}" if r.weight != 1 else ""
            out.append(f"  rule: if {to_text(conditions_inward(r, ops, notes))} then {then}{weight}")
    if k.parameters:
        notes.add(f"{len(k.parameters)} parameters are not in FLL: their values are written into the terms, "
                  "weights and defaults")
    return "\n".join(out) + "\n", sorted(notes)


def _hedges(rule) -> list[str]:
    from .rule_text import names_in

    return [h.text for c in names_in(rule.antecedent) for h in c.hedges] + \
        [h.text for c in rule.consequents for h in c.hedges]


def _term(t) -> str:
    fll, order = TERMS[t.function]
    return f"  term: {t.name} {fll} " + " ".join(number_text(t.params[i]) for i in order)


# -- FLL -> kbpaint -----------------------------------------------------------------------
FROM_TERMS = {fll: (fn, order) for fn, (fll, order) in TERMS.items()}
FROM_AND = {v: k for k, v in AND.items()}
FROM_OR = {v: k for k, v in OR.items()}
FROM_IMPLICATION = {v: k for k, v in IMPLICATION.items()}
FROM_AGGREGATION = {v: k for k, v in AGGREGATION.items()}
FROM_DEFUZZIFY = {"Centroid": "sampled_centroid", "Bisector": "bisector", "MeanOfMaximum": "mom",
                  "SmallestOfMaximum": "som", "LargestOfMaximum": "lom"}
_RULE_COMMENT = re.compile(r"#\s*rule\s+(?P<id>[A-Za-z0-9_.-]+)\s*$")
_META_COMMENT = re.compile(r"#\s*(?P<key>source|why):\s*(?P<text>.*)$")


def from_fll(text: str, file: str) -> tuple[dict, list[str]]:
    """An FLL engine as a kbpaint knowledge file (a dict to write as YAML), and notes on
    what was left out. Raises :class:`KbpaintError` with every problem at file:line:column."""
    problems: list[Problem] = []
    notes: list[str] = []
    variables: dict[str, dict] = {}
    blocks: list[dict] = []
    current: dict | None = None
    pending: dict = {}

    def bad(line: int, column: int, message: str, hint: str | None = None):
        problems.append(Problem(message, Location(file, line, column), hint))

    for no, raw in enumerate(text.splitlines(), 1):
        line = raw.strip()
        if not line:
            continue
        if line.startswith("#"):
            m = _RULE_COMMENT.match(line) or _META_COMMENT.match(line)
            if m and "id" in m.groupdict():
                pending = {"id": m["id"]}
            elif m and pending:
                pending[m["key"]] = m["text"]
            continue
        line = line.split("#", 1)[0].strip()
        key, _, value = line.partition(":")
        value = value.strip()
        col = raw.index(key[:1]) + 1 if key else 1
        vcol = raw.find(value) + 1 if value else col
        if key == "Engine":
            current = None
        elif key in ("InputVariable", "OutputVariable"):
            current = variables[value] = {"kind": "input" if key == "InputVariable" else "output", "terms": {}}
        elif key == "RuleBlock":
            current = {"name": value or f"block{len(blocks) + 1}", "operators": {}, "rules": []}
            blocks.append(current)
        elif current is None:
            if key not in ("description",):
                bad(no, col, f"'{key}' outside a variable or rule block")
        elif key in ("enabled", "lock-range", "lock-previous"):
            if key == "enabled" and value == "false":
                notes.append(f"line {no}: a disabled item is imported enabled")
        elif key == "description":
            current["doc"] = value
        elif key == "range":
            try:
                lo, hi = (float(v) for v in value.split())
                current["range"] = [lo, hi]
            except ValueError:
                bad(no, vcol, f"range '{value}': expected two numbers")
        elif key == "term":
            parts = value.split()
            if len(parts) < 2 or parts[1] not in FROM_TERMS:
                bad(no, vcol + len(parts[0]) + 1 if parts else vcol,
                    f"term '{value}': kbpaint has no {parts[1] if len(parts) > 1 else 'such'} term",
                    f"kbpaint's terms: {', '.join(FROM_TERMS)}")
                continue
            fn, order = FROM_TERMS[parts[1]]
            try:
                fll_params = [float(v) for v in parts[2:]]
                params = [0.0] * len(order)
                for i, j in enumerate(order):
                    params[j] = fll_params[i]
                if len(fll_params) != len(order):
                    raise ValueError
            except (ValueError, IndexError):
                bad(no, vcol, f"term '{value}': {parts[1]} takes {len(order)} numbers")
                continue
            current["terms"][parts[0]] = {fn: params}
        elif key == "aggregation":
            _pick(current, "aggregation", value, FROM_AGGREGATION, bad, no, vcol)
        elif key == "defuzzifier":
            parts = value.split()
            if not parts or parts[0] not in FROM_DEFUZZIFY:
                bad(no, vcol, f"defuzzifier '{value}' has no kbpaint equivalent (Mamdani defuzzifiers only)",
                    f"one of {', '.join(FROM_DEFUZZIFY)}")
            else:
                current["defuzzify"] = FROM_DEFUZZIFY[parts[0]]
                if len(parts) > 1:
                    current["resolution"] = int(float(parts[1]))
        elif key == "default":
            if value.lower() != "nan":
                current["default"] = float(value)
        elif key in ("conjunction", "disjunction", "implication"):
            table = {"conjunction": FROM_AND, "disjunction": FROM_OR, "implication": FROM_IMPLICATION}[key]
            word = {"conjunction": "and", "disjunction": "or", "implication": "implication"}[key]
            if value not in ("none", ""):
                _pick(current["operators"], word, value, table, bad, no, vcol)
        elif key == "activation":
            if value.split()[0] != "General":
                bad(no, vcol, f"activation '{value}': kbpaint fires every rule (General)")
        elif key == "rule":
            rule, weight = value, 1.0
            m = re.search(r"\swith\s+(\S+)\s*$", value)
            if m:
                rule, weight = value[:m.start()], float(m[1])
            rid = pending.pop("id", None) or f"{current['name']}-{len(current['rules']) + 1}"
            entry = {"id": rid, "rule": rule.strip()}
            if weight != 1:
                entry["weight"] = weight
            entry.update({k: v for k, v in pending.items() if k in ("source", "why")})
            current["rules"].append(entry)
            pending = {}
        else:
            bad(no, col, f"'{key}' is not an FLL property kbpaint reads")
    if problems:
        raise KbpaintError(problems)
    for name, v in variables.items():
        if "range" not in v:
            problems.append(Problem(f"variable '{name}' has no range", Location(file)))
    if problems:
        raise KbpaintError(problems)
    for b in blocks:  # FLL aggregates per output, kbpaint per block: each block takes its outputs'
        concluded = {c.split()[0] for r in b["rules"] for c in r["rule"].split(" then ", 1)[-1].split(" and ")}
        methods = {variables[o]["aggregation"] for o in concluded if o in variables and "aggregation" in variables[o]}
        if len(methods) > 1:
            problems.append(Problem(f"rule block '{b['name']}' concludes outputs aggregated differently "
                                    f"({', '.join(sorted(methods))}); kbpaint aggregates per block", Location(file)))
        elif methods:
            b["operators"]["aggregation"] = methods.pop()
    if problems:
        raise KbpaintError(problems)
    data = {"variables": {n: {k: v[k] for k in ("kind", "range", "doc", "resolution", "defuzzify", "default", "terms")
                              if k in v} for n, v in variables.items()},
            "blocks": [{k: b[k] for k in ("name", "doc", "operators", "rules") if k in b and b[k] != {}}
                       for b in blocks]}
    for v in data["variables"].values():
        if v["kind"] == "output":
            v.setdefault("default", (v["range"][0] + v["range"][1]) / 2)
    return data, notes


def _pick(target: dict, key: str, value: str, table: dict, bad, line: int, column: int) -> None:
    if value in table:
        target[key] = table[value]
    else:
        bad(line, column, f"{key} '{value}' has no kbpaint equivalent", f"one of {', '.join(table)}")
