"""The readable rule language: ``if A is x and (B is very y or not C is z) then D is w``.

Grammar (keywords are lower case)::

    rule        := 'if' antecedent 'then' consequents
    antecedent  := conj ('or' conj)*
    conj        := neg ('and' neg)*
    neg         := 'not' neg | '(' antecedent ')' | NAME 'is' ['not'] HEDGE* TERM
    consequents := clause ('and' clause)*
    clause      := NAME 'is' HEDGE* TERM

The parser only builds the tree, recording the character offset of every name so
that later checks (unknown variable, term or hedge) can point at the column.
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Union

KEYWORDS = {"if", "then", "is", "not", "and", "or"}
_TOKEN = re.compile(r"\s*(?:(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<punct>[()])|(?P<bad>\S))")


@dataclass(frozen=True)
class Name:
    text: str
    offset: int


@dataclass(frozen=True)
class Is:
    """``variable is [not] hedge* term``."""

    variable: Name
    term: Name
    hedges: tuple[Name, ...] = ()
    negated: bool = False


@dataclass(frozen=True)
class And:
    items: tuple["Expr", ...]


@dataclass(frozen=True)
class Or:
    items: tuple["Expr", ...]


@dataclass(frozen=True)
class Not:
    item: "Expr"


Expr = Union[Is, And, Or, Not]


@dataclass(frozen=True)
class Clause:
    """A consequent: ``variable is hedge* term``."""

    variable: Name
    term: Name
    hedges: tuple[Name, ...] = ()


class RuleSyntaxError(Exception):
    def __init__(self, message: str, offset: int, hint: str | None = None):
        super().__init__(message)
        self.message, self.offset, self.hint = message, offset, hint


def _tokens(text: str) -> list[tuple[str, str, int]]:
    out = []
    pos = 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            break
        if m.group("bad"):
            raise RuleSyntaxError(f"unexpected character '{m.group('bad')}'", m.start("bad"),
                                  "names are letters, digits and '_'; group with ( )")
        kind = "name" if m.group("name") else "punct"
        start = m.start(kind)
        tok = m.group(kind)
        out.append(("kw" if kind == "name" and tok in KEYWORDS else kind, tok, start))
        pos = m.end()
    return out


class _Parser:
    def __init__(self, text: str):
        self.text = text
        self.toks = _tokens(text)
        self.i = 0

    def peek(self):
        return self.toks[self.i] if self.i < len(self.toks) else ("end", "", len(self.text.rstrip()))

    def take(self):
        tok = self.peek()
        self.i += 1
        return tok

    def expect_kw(self, word: str, hint: str | None = None):
        kind, tok, off = self.peek()
        if kind != "kw" or tok != word:
            got = f"'{tok}'" if tok else "the end of the text"
            raise RuleSyntaxError(f"expected '{word}', found {got}", off, hint)
        self.take()

    def name(self, what: str) -> Name:
        kind, tok, off = self.peek()
        if kind != "name":
            got = f"'{tok}'" if tok else "the end of the text"
            raise RuleSyntaxError(f"expected {what}, found {got}", off)
        self.take()
        return Name(tok, off)

    def antecedent(self) -> Expr:
        items = [self.conj()]
        while self.peek()[:2] == ("kw", "or"):
            self.take()
            items.append(self.conj())
        return items[0] if len(items) == 1 else Or(tuple(items))

    def conj(self) -> Expr:
        items = [self.neg()]
        while self.peek()[:2] == ("kw", "and"):
            self.take()
            items.append(self.neg())
        return items[0] if len(items) == 1 else And(tuple(items))

    def neg(self) -> Expr:
        kind, tok, off = self.peek()
        if (kind, tok) == ("kw", "not"):
            self.take()
            return Not(self.neg())
        if (kind, tok) == ("punct", "("):
            self.take()
            inner = self.antecedent()
            kind, tok, off2 = self.peek()
            if (kind, tok) != ("punct", ")"):
                raise RuleSyntaxError("missing ')'", off2, f"to close the '(' at character {off + 1} of the rule")
            self.take()
            return inner
        var = self.name("a variable name")
        self.expect_kw("is", "a condition reads 'VARIABLE is [not] [hedge ...] TERM'")
        negated = False
        if self.peek()[:2] == ("kw", "not"):
            self.take()
            negated = True
        hedges, term = self.hedged_term()
        return Is(var, term, hedges, negated)

    def hedged_term(self) -> tuple[tuple[Name, ...], Name]:
        words = [self.name("a term name")]
        while self.peek()[0] == "name":
            words.append(self.name("a term name"))
        return tuple(words[:-1]), words[-1]

    def consequents(self) -> list[Clause]:
        out = [self.clause()]
        while self.peek()[:2] == ("kw", "and"):
            self.take()
            out.append(self.clause())
        return out

    def clause(self) -> Clause:
        var = self.name("an output variable name")
        self.expect_kw("is", "a consequent reads 'VARIABLE is [hedge ...] TERM'")
        if self.peek()[:2] == ("kw", "not"):
            raise RuleSyntaxError("'not' is not allowed in a consequent", self.peek()[2],
                                  "conclude the complementary term instead")
        hedges, term = self.hedged_term()
        return Clause(var, term, hedges)

    def end(self):
        kind, tok, off = self.peek()
        if kind != "end":
            hint = "join conditions with 'and' / 'or'" if kind == "name" else None
            raise RuleSyntaxError(f"unexpected '{tok}'", off, hint)


def parse_antecedent(text: str) -> Expr:
    p = _Parser(text)
    if p.peek()[:2] == ("kw", "if"):
        p.take()
    expr = p.antecedent()
    p.end()
    return expr


def parse_consequents(text: str) -> list[Clause]:
    p = _Parser(text)
    out = p.consequents()
    p.end()
    return out


def parse_rule(text: str) -> tuple[Expr, list[Clause], int]:
    """Parse ``if ... then ...``; returns the antecedent, consequents and the offset of 'then'."""
    p = _Parser(text)
    p.expect_kw("if", "a rule reads 'if CONDITION then CONSEQUENT'")
    expr = p.antecedent()
    then_off = p.peek()[2]
    p.expect_kw("then", "join conditions with 'and' / 'or', and end them with 'then'")
    out = p.consequents()
    p.end()
    return expr, out, then_off


def names_in(expr: Expr):
    """Every :class:`Is` condition of an antecedent, left to right."""
    if isinstance(expr, Is):
        yield expr
    elif isinstance(expr, Not):
        yield from names_in(expr.item)
    else:
        for item in expr.items:
            yield from names_in(item)


def to_text(expr: Expr, top: bool = True) -> str:
    """Print an antecedent back as rule text, with parentheses where they are needed."""
    if isinstance(expr, Is):
        words = [expr.variable.text, "is"] + (["not"] if expr.negated else [])
        return " ".join(words + [h.text for h in expr.hedges] + [expr.term.text])
    if isinstance(expr, Not):
        return "not " + to_text(expr.item, False)
    joiner = " and " if isinstance(expr, And) else " or "
    text = joiner.join(to_text(i, False) for i in expr.items)
    return text if top else f"({text})"


def negations_inward(expr: Expr, negate: bool = False) -> Expr:
    """The same condition with every ``not (...)`` moved onto its conditions by De Morgan's law
    (``not (a and b)`` is ``a is not ... or b is not ...``): exact when the block's ``or`` is
    its ``and``'s dual (max for min, probor for product). Formats whose rules negate only
    conditions (fuzzylite's, MATLAB's) need it."""
    if isinstance(expr, Is):
        return Is(expr.variable, expr.term, expr.hedges, expr.negated != negate)
    if isinstance(expr, Not):
        return negations_inward(expr.item, not negate)
    items = tuple(negations_inward(i, negate) for i in expr.items)
    return (Or if isinstance(expr, And) == negate else And)(items)


def negates_compound(expr: Expr) -> bool:
    """Whether ``not`` stands before a parenthesised condition somewhere in ``expr``."""
    if isinstance(expr, Is):
        return False
    if isinstance(expr, Not):
        return not isinstance(expr.item, Is) or negates_compound(expr.item)
    return any(negates_compound(i) for i in expr.items)
