"""The knowledge base compiled into arrays, and its evaluation on arrays of percepts.

Conditions are evaluated term by term on whole arrays (each membership once per
chunk). Each output's rules become *contributions*: (activation, consequent shape,
implication), where a shape is a term with its hedges, tabulated on the output's
sample points. With max aggregation the contributions of one shape reduce to their
maximum before anything is evaluated on the sample points, because min and product
implication are monotone in the activation.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .kernel import SampledCentroids
from .operators import AND, HEDGES, OR
from .membership import MEMBERSHIP
from .model import Knowledge, Rule, Variable
from .rule_text import And, Expr, Is, Not, names_in


@dataclass
class Shape:
    """A consequent term with its hedges, sampled on the output's points."""

    label: str
    table: np.ndarray
    slopes: np.ndarray                     # per segment, as numpy.interp computes them
    support: slice                         # sample indices where the table is > 0 (padded by one)
    runs: list[tuple[int, int, bool]]      # monotone runs (first, last point, rising)


@dataclass
class OutputPlan:
    variable: Variable
    x: np.ndarray
    method: str
    aggregation: str
    shapes: list[Shape] = field(default_factory=list)
    contributions: list[tuple[int, int, str]] = field(default_factory=list)  # (rule, shape, implication)

    def __post_init__(self):
        dx = np.diff(self.x)
        self.area_weights = np.zeros_like(self.x)       # trapezoid rule: area = w . mu
        self.area_weights[:-1] += dx / 2
        self.area_weights[1:] += dx / 2
        self.moment_weights = np.zeros_like(self.x)     # and first moment = w . mu
        self.moment_weights[:-1] += dx / 6 * (2 * self.x[:-1] + self.x[1:])
        self.moment_weights[1:] += dx / 6 * (self.x[:-1] + 2 * self.x[1:])

    @property
    def name(self) -> str:
        return self.variable.name


def monotone_runs(table: np.ndarray) -> list[tuple[int, int, bool]]:
    """Split a sampled function into maximal non-decreasing / non-increasing runs of points."""
    runs: list[tuple[int, int, bool]] = []
    start, direction = 0, 0
    for i, d in enumerate(np.sign(np.diff(table))):
        if d != 0 and direction != 0 and d != direction:
            runs.append((start, i, direction > 0))
            start = i
        if d != 0:
            direction = d
    runs.append((start, len(table) - 1, direction >= 0))
    return runs


def membership(var: Variable, term: str, x: np.ndarray) -> np.ndarray:
    t = var.terms[term]
    return MEMBERSHIP[t.function].function(x, *t.params)


def apply_hedges(m: np.ndarray, hedges) -> np.ndarray:
    for h in reversed(hedges):  # the hedge next to the term applies first
        m = HEDGES[h.text](m)
    return m


class Compiled:
    """Arrays and plans for evaluating one resolved :class:`Knowledge` on percepts."""

    def __init__(self, kb: Knowledge):
        self.kb = kb
        self.rules: list[Rule] = [r for r in kb.rules if r.enabled]
        self.rule_index = {r.id: i for i, r in enumerate(self.rules)}
        self.operators = [kb.blocks[r.block].operators for r in self.rules]
        self.inputs = sorted({c.variable.text for r in self.rules for c in names_in(r.antecedent)})
        self.outputs: dict[str, OutputPlan] = {}
        for var in kb.outputs():
            x = np.linspace(var.range[0], var.range[1], var.resolution or 101)
            self.outputs[var.name] = OutputPlan(var, x, var.defuzzify or "centroid", "max")
        shape_ids: dict[tuple, int] = {}
        for i, rule in enumerate(self.rules):
            ops = self.operators[i]
            for clause in rule.consequents:
                plan = self.outputs[clause.variable.text]
                plan.aggregation = ops["aggregation"]
                key = (plan.name, clause.term.text, tuple(h.text for h in clause.hedges))
                if key not in shape_ids:
                    table = apply_hedges(membership(plan.variable, clause.term.text, plan.x), clause.hedges)
                    nz = np.flatnonzero(table > 0)
                    lo, hi = (max(nz[0] - 1, 0), min(nz[-1] + 2, len(table))) if nz.size else (0, 0)
                    label = " ".join([h.text for h in clause.hedges] + [clause.term.text])
                    shape_ids[key] = len(plan.shapes)
                    slopes = np.diff(table) / np.diff(plan.x)
                    plan.shapes.append(Shape(label, table, slopes, slice(lo, hi), monotone_runs(table)))
                plan.contributions.append((i, shape_ids[key], ops["implication"]))
        self.sampled = SampledCentroids(p for p in self.outputs.values() if p.method == "sampled_centroid")

    # -- conditions ----------------------------------------------------------
    def strength(self, i: int, x: dict[str, np.ndarray], memo: dict | None = None) -> np.ndarray:
        """Activation of rule ``i`` (condition strength times weight) on input arrays ``x``
        (every rule reads at least one of them: the grammar requires a condition)."""
        rule = self.rules[i]
        s = self._expr(rule.antecedent, self.operators[i], x, {} if memo is None else memo)
        return s * rule.weight if rule.weight != 1.0 else s

    def _expr(self, e: Expr, ops: dict, x, memo) -> np.ndarray:
        if isinstance(e, Is):
            key = (e.variable.text, e.term.text, tuple(h.text for h in e.hedges), e.negated)
            m = memo.get(key)
            if m is None:
                base = memo.get(key[:2])
                if base is None:
                    base = memo[key[:2]] = membership(self.kb.variables[e.variable.text], e.term.text,
                                                      x[e.variable.text])
                m = apply_hedges(base, e.hedges)
                m = 1.0 - m if e.negated else m
                memo[key] = m
            return m
        if isinstance(e, Not):
            return 1.0 - self._expr(e.item, ops, x, memo)
        fn = AND[ops["and"]] if isinstance(e, And) else OR[ops["or"]]
        acc = self._expr(e.items[0], ops, x, memo)
        for item in e.items[1:]:
            if isinstance(e, And) and not acc.any():  # 0 and anything is 0 (min and product alike)
                return acc
            acc = fn(acc, self._expr(item, ops, x, memo))
        return acc

    def strength_of_rule(self, rule: Rule, x: dict[str, np.ndarray]) -> np.ndarray:
        """Condition strength of any resolved rule (enabled or not), times its weight."""
        ops = self.kb.blocks[rule.block].operators
        s = np.asarray(self._expr(rule.antecedent, ops, x, {}), dtype=np.float64)
        return s * rule.weight
