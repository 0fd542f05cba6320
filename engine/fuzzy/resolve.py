"""Resolving parameters and checking what the loader read, reporting every problem.

Parameter values: each starts at its default; ``set`` entries (files in order, then the
style, then the caller) replace it; a higher-level parameter (one that ``combines``
others) moved by d from its default moves each parameter it combines by d times the
coefficient, down to the low-level ones, which are then clipped to their ranges.
Expressions in terms, weights and defaults are then evaluated.
"""
from __future__ import annotations

import numpy as np

from ..errors import ProblemLog, did_you_mean
from .expressions import Expression
from .operators import HEDGES
from .membership import MEMBERSHIP, parameter_problems
from .model import Knowledge, Rule, Setting, Src
from .rule_text import names_in


def resolve(kb: Knowledge, log: ProblemLog, overrides: dict[str, float] | None = None) -> None:
    """Resolve parameters and numbers, then check names and meaning. Mutates ``kb``."""
    settings = list(kb.settings) + [Setting(k, float(v), None) for k, v in (overrides or {}).items()]
    kb.values = parameter_values(kb, settings, log)
    _numbers(kb, log)
    _rule_names(kb, log)
    _switches(kb, log)
    _outputs(kb, log)
    _facts(kb, log)


def parameter_values(kb: Knowledge, settings, log: ProblemLog) -> dict[str, float]:
    params = kb.parameters
    for p in params.values():
        for child in p.combines:
            if child not in params:
                log.error(f"parameter '{p.name}' combines unknown parameter '{child}'",
                          p.src.at("combines", child, key=True), did_you_mean(child, params))
    order = _higher_first(kb, log)
    explicit: dict[str, float] = {}
    for s in settings:
        if s.name not in params:
            log.error(f"unknown parameter '{s.name}'", s.location, did_you_mean(s.name, params))
            continue
        rng = params[s.name].range
        if rng and not rng[0] <= s.value <= rng[1]:
            log.error(f"{s.name} = {s.value:g} lies off its range [{rng[0]:g}, {rng[1]:g}]", s.location)
            continue
        explicit[s.name] = s.value
    incoming = {name: 0.0 for name in params}
    values: dict[str, float] = {}
    for name in order:
        p = params[name]
        value = explicit.get(name, p.default) + incoming[name]
        if p.range and not p.combines:
            value = float(np.clip(value, *p.range))
        values[name] = value
        for child, coef in p.combines.items():
            if child in incoming:
                incoming[child] += coef * (value - p.default)
    return values


def _higher_first(kb: Knowledge, log: ProblemLog) -> list[str]:
    """Parameters ordered so that each comes before those it combines; cycles reported."""
    params = kb.parameters
    state: dict[str, int] = {}
    out: list[str] = []

    def visit(name, chain):
        if state.get(name) == 2:
            return
        if state.get(name) == 1:
            cycle = " -> ".join(chain[chain.index(name):] + [name])
            log.error(f"parameters combine each other in a cycle: {cycle}", params[name].src.at(key=True))
            return
        state[name] = 1
        for child in params[name].combines:
            if child in params:
                visit(child, chain + [name])
        state[name] = 2
        out.append(name)

    for name in params:
        visit(name, [])
    return out[::-1]


def _evaluate(raw, kb: Knowledge, log: ProblemLog, src: Src, *sub) -> float | None:
    if not isinstance(raw, Expression):
        return raw
    ok = True
    for name, off in raw.names:
        if name not in kb.values:
            log.error(f"unknown parameter '{name}'", src.inside(*sub, offset=off), did_you_mean(name, kb.parameters))
            ok = False
    if not ok:
        return None
    try:
        return float(raw.evaluate(kb.values))
    except ZeroDivisionError:
        log.error(f"'{raw.text}' divides by zero", src.inside(*sub))
        return None


def _numbers(kb: Knowledge, log: ProblemLog) -> None:
    for var in kb.variables.values():
        lo, hi = var.range
        for term in list(var.terms.values()):
            values = [_evaluate(r, kb, log, term.src, term.function, i) for i, r in enumerate(term.raw)]
            problems = [] if None in values else parameter_problems(term.function, values, lo, hi)
            for i, msg in problems:
                log.error(f"term '{term.name}' of '{var.name}': {msg}", term.src.at(term.function, i))
            if None in values or problems:
                del var.terms[term.name]
                kb.broken_terms.add((var.name, term.name))
                continue
            term.params = tuple(values)
            x = np.linspace(lo, hi, 1001)
            if not np.nanmax(MEMBERSHIP[term.function].function(x, *values)) > 1e-9:
                log.error(f"term '{term.name}' of '{var.name}' is zero everywhere on the range [{lo:g}, {hi:g}]",
                          term.src.at(), "move its parameters onto the range")
                del var.terms[term.name]
                kb.broken_terms.add((var.name, term.name))
        if var.raw_default is not None:
            value = _evaluate(var.raw_default, kb, log, var.src, "default")
            if value is not None and not lo <= value <= hi:
                log.error(f"default {value:g} of '{var.name}' lies off its range [{lo:g}, {hi:g}]",
                          var.src.at("default"))
            var.default = value if value is not None else lo
    for rule in kb.rules:
        w = _evaluate(rule.raw_weight, kb, log, rule.src, "weight")
        if w is not None and not 0 <= w <= 1:
            log.error(f"rule '{rule.id}': weight {w:g} must lie in [0, 1]", rule.src.at("weight"))
        rule.weight = float(np.clip(w, 0, 1)) if w is not None else 1.0


def _rule_names(kb: Knowledge, log: ProblemLog) -> None:
    for rule in kb.rules:
        ok = True
        for cond in names_in(rule.antecedent):
            ok &= _name_check(kb, log, rule, rule.text_key, cond, want_output=False)
        for clause in rule.consequents:
            ok &= _name_check(kb, log, rule, rule.then_key, clause, want_output=True)
        if not ok:
            rule.enabled = False


def _name_check(kb, log, rule: Rule, key: str, item, *, want_output: bool) -> bool:
    at = lambda name: rule.src.inside(key, offset=name.offset)  # noqa: E731
    vname = item.variable.text
    if vname in kb.broken_variables:
        return False
    var = kb.variables.get(vname)
    if var is None:
        kinds = [v.name for v in kb.variables.values() if v.is_output == want_output]
        log.error(f"rule '{rule.id}': unknown variable '{vname}'", at(item.variable), did_you_mean(vname, kinds))
        return False
    if var.is_output != want_output:
        role = "an output (annotation) and cannot be a condition" if var.is_output else \
            "an input (percept) and cannot be concluded"
        log.error(f"rule '{rule.id}': '{vname}' is {role}", at(item.variable))
        return False
    ok = True
    for h in item.hedges:
        if h.text in var.terms:
            log.error(f"rule '{rule.id}': two terms '{h.text}' and '{item.term.text}' in one condition",
                      at(h), "join conditions with 'and' / 'or'")
            ok = False
        elif h.text not in HEDGES:
            log.error(f"rule '{rule.id}': unknown hedge '{h.text}'", at(h), did_you_mean(h.text, HEDGES))
            ok = False
    if (vname, item.term.text) in kb.broken_terms:
        return False
    if item.term.text not in var.terms:
        if item.term.text in HEDGES:
            log.error(f"rule '{rule.id}': hedge '{item.term.text}' needs a term after it", at(item.term),
                      did_you_mean("", var.terms))
        else:
            log.error(f"rule '{rule.id}': '{vname}' has no term '{item.term.text}'", at(item.term),
                      did_you_mean(item.term.text, var.terms))
        ok = False
    return ok


def _switches(kb: Knowledge, log: ProblemLog) -> None:
    rules = {r.id: r for r in kb.rules}
    for name, where in kb.disabled:
        if name in rules:
            rules[name].enabled = False
        elif name in kb.blocks:
            for r in kb.blocks[name].rules:
                r.enabled = False
        else:
            log.error(f"cannot disable '{name}': no such rule or block", where,
                      did_you_mean(name, list(rules) + list(kb.blocks)))
    for name, ops, where in kb.operator_overrides:
        if name not in kb.blocks:
            log.error(f"operators for unknown block '{name}'", where, did_you_mean(name, kb.blocks))
        else:
            kb.blocks[name].operators.update(ops)


def _facts(kb: Knowledge, log: ProblemLog) -> None:
    ids = {r.id for r in kb.rules}
    for fact in kb.facts.values():
        for i, rid in enumerate(fact.rules):
            if rid not in ids:
                log.error(f"fact '{fact.id}' names unknown rule '{rid}'", fact.src.at("rules", i),
                          did_you_mean(rid, ids))
        if fact.rules and fact.reason:
            log.warning(f"fact '{fact.id}' is both encoded and said not to be", fact.src.at("not_encoded", key=True))


def coverage(kb: Knowledge) -> list[dict]:
    """Each fact with the enabled rules that encode it, or the reason none does."""
    enabled = {r.id for r in kb.rules if r.enabled}
    return [{"id": f.id, "section": f.section, "fact": f.text, "rules": [r for r in f.rules if r in enabled],
             "disabled": [r for r in f.rules if r not in enabled], "not_encoded": f.reason}
            for f in kb.facts.values()]


def _outputs(kb: Knowledge, log: ProblemLog) -> None:
    concluded: dict[str, list[tuple[str, str]]] = {}
    for block in kb.blocks.values():
        for rule in block.rules:
            if rule.enabled:
                for c in rule.consequents:
                    concluded.setdefault(c.variable.text, []).append((block.name, block.operators["aggregation"]))
    for var in kb.outputs():
        if var.name not in concluded:
            if kb.failed_rules or any(not r.enabled for r in kb.rules):
                continue  # its rules may be among those with problems (reported) or disabled
            log.error(f"no rule concludes output '{var.name}'", var.src.at(key=True),
                      "add a rule 'then ... is ...' for it, or remove the variable")
            continue
        aggs = {agg for _, agg in concluded[var.name]}
        if len(aggs) > 1:
            blocks = ", ".join(sorted({f"{b} ({a})" for b, a in concluded[var.name]}))
            log.error(f"output '{var.name}' is concluded in blocks with different aggregation: {blocks}",
                      var.src.at(key=True), "give those blocks one aggregation operator")


def never_firing(kb: Knowledge, strength_of, log: ProblemLog, points: int = 41, budget: int = 200_000) -> None:
    """Report enabled rules whose condition is 0 over a grid of every input it reads.

    ``strength_of(rule, percepts)`` evaluates a rule's condition on arrays.
    """
    for rule in kb.rules:
        if not rule.enabled:
            continue
        if rule.weight == 0:
            if not isinstance(rule.raw_weight, Expression):  # a parameter at 0 switches it off: a style's choice
                log.error(f"rule '{rule.id}' can never fire: its weight is 0", rule.src.at("weight"))
            continue
        names = sorted({c.variable.text for c in names_in(rule.antecedent)})
        full = max(3, min(points, int(budget ** (1 / max(len(names), 1)))))
        for n in sorted({min(5, full), full}):  # a coarse grid first: most rules fire on it, proven at once
            axes = [_axis(kb.variables[v], n) for v in names]
            grids = np.meshgrid(*axes, indexing="ij") if names else []
            fires = np.max(strength_of(rule, {v: g.ravel() for v, g in zip(names, grids)})) > 0
            if fires:
                break
        if not fires:
            log.error(f"rule '{rule.id}' can never fire: its condition is 0 for every input value",
                      rule.src.inside(rule.text_key), "check for contradictory conditions")


def _axis(var, n: int) -> np.ndarray:
    """Sample points of a variable's range, including every term's breakpoints."""
    lo, hi = var.range
    pts = [np.linspace(lo, hi, n)]
    for t in var.terms.values():
        spec = MEMBERSHIP[t.function]
        pts.append(np.array([t.params[i] for i in spec.positions]))
    axis = np.unique(np.concatenate(pts))
    mids = (axis[:-1] + axis[1:]) / 2
    return np.unique(np.concatenate([axis, mids]))

