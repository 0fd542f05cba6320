"""The knowledge base as data: variables, terms, parameters, rule blocks and rules.

These are what the loader builds from YAML and what the compiler turns into arrays.
Every item keeps a :class:`Src` (its file's source map and its path in that file) so
that any later check can point at file:line:column.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Union

from ..errors import Location
from .expressions import Expression
from .rule_text import Clause, Expr, to_text
from .yaml_source import SourceMap

DEFAULT_OPERATORS = {"and": "min", "or": "max", "implication": "min", "aggregation": "max"}


@dataclass(frozen=True)
class Src:
    """Where an item was written: a file's source map and a path into that file's data."""

    smap: SourceMap
    path: tuple

    def at(self, *sub, key: bool = False) -> Location:
        return self.smap.at(self.path + tuple(sub), key=key)

    def inside(self, *sub, offset: int = 0) -> Location:
        return self.smap.inside(self.path + tuple(sub), offset)

    def line(self, location: Location) -> str | None:
        return self.smap.line(location)


Number = Union[float, Expression]


@dataclass
class Term:
    name: str
    function: str
    raw: list[Number]
    src: Src = field(repr=False)
    doc: str | None = None
    params: tuple[float, ...] = ()


@dataclass
class Variable:
    name: str
    kind: str
    range: tuple[float, float]
    terms: dict[str, Term]
    src: Src = field(repr=False)
    resolution: int | None = None
    defuzzify: str | None = None
    raw_default: Number | None = None
    doc: str | None = None
    default: float = 0.0

    @property
    def is_output(self) -> bool:
        return self.kind == "output"


@dataclass
class Parameter:
    name: str
    default: float
    src: Src = field(repr=False)
    range: tuple[float, float] | None = None
    combines: dict[str, float] = field(default_factory=dict)
    doc: str | None = None
    unit: str | None = None

    @property
    def group(self) -> str:
        """The part of the name before its last dot (``brush`` of ``brush.largest``), or '' for a top-level one."""
        return self.name.rpartition(".")[0]


@dataclass
class Rule:
    id: str
    block: str
    antecedent: Expr
    consequents: list[Clause]
    src: Src = field(repr=False)
    text_key: str              # 'rule' or 'if' (where the antecedent text is)
    then_key: str              # 'rule' or 'then' (where the consequent text is)
    raw_weight: Number = 1.0
    source: str | None = None
    why: str | None = None
    weight: float = 1.0
    enabled: bool = True

    @property
    def text(self) -> str:
        then = " and ".join(f"{c.variable.text} is {' '.join([h.text for h in c.hedges] + [c.term.text])}"
                            for c in self.consequents)
        return f"if {to_text(self.antecedent)} then {then}"


@dataclass
class Block:
    name: str
    operators: dict[str, str]
    rules: list[Rule]
    src: Src = field(repr=False)
    doc: str | None = None


@dataclass
class Fact:
    """A domain fact (docs/painter-knowledge.md), with the rules that encode it or the reason none does."""

    id: str
    section: str
    text: str
    rules: list[str]
    reason: str | None
    src: Src = field(repr=False)


@dataclass
class Setting:
    """A parameter value set by a file, a style or the caller."""

    name: str
    value: float
    location: Location | None


@dataclass
class Knowledge:
    """Everything the loader read, before parameters are resolved."""

    variables: dict[str, Variable] = field(default_factory=dict)
    parameters: dict[str, Parameter] = field(default_factory=dict)
    blocks: dict[str, Block] = field(default_factory=dict)
    settings: list[Setting] = field(default_factory=list)
    facts: dict[str, Fact] = field(default_factory=dict)
    disabled: list[tuple[str, Location]] = field(default_factory=list)
    operator_overrides: list[tuple[str, dict, Location]] = field(default_factory=list)
    files: list[str] = field(default_factory=list)
    style: str | None = None
    broken_variables: set[str] = field(default_factory=set)        # not read: problems reported
    broken_terms: set[tuple[str, str]] = field(default_factory=set)
    failed_rules: int = 0
    values: dict[str, float] = field(default_factory=dict)

    def __repr__(self) -> str:
        return (f"<Knowledge: {len(self.files)} files, {len(self.variables)} variables, {len(self.rules)} rules, "
                f"{len(self.parameters)} parameters>")

    @property
    def rules(self) -> list[Rule]:
        return [r for b in self.blocks.values() for r in b.rules]

    def inputs(self) -> list[Variable]:
        return [v for v in self.variables.values() if not v.is_output]

    def outputs(self) -> list[Variable]:
        return [v for v in self.variables.values() if v.is_output]
