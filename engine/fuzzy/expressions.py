"""Arithmetic on parameters, where a knowledge file takes a number.

A number in a term, a weight or a default may instead be a string such as
``"value_plan.shadow_darkening"`` or ``"0.5 - 0.5 * value_plan.shadow_darkening"``:
numbers, dotted parameter names, ``+ - * /``, parentheses and ``min(...)``/``max(...)``.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

_TOKEN = re.compile(r"\s*(?:(?P<num>\d+(?:\.\d*)?(?:[eE][-+]?\d+)?|\.\d+(?:[eE][-+]?\d+)?)"
                    r"|(?P<name>[A-Za-z_][A-Za-z0-9_]*(?:\.[A-Za-z_][A-Za-z0-9_]*)*)"
                    r"|(?P<op>[-+*/(),]))")
FUNCTIONS = {"min": min, "max": max}


class ExpressionError(Exception):
    def __init__(self, message: str, offset: int):
        super().__init__(message)
        self.message, self.offset = message, offset


@dataclass(frozen=True)
class Expression:
    """A parsed expression: a tree of tuples, and the parameter names it reads."""

    text: str
    tree: object
    names: tuple[tuple[str, int], ...]  # (name, offset)

    def evaluate(self, values: dict[str, float]) -> float:
        return _eval(self.tree, values)


def _eval(node, values):
    kind = node[0]
    if kind == "num":
        return node[1]
    if kind == "name":
        return values[node[1]]
    if kind == "neg":
        return -_eval(node[1], values)
    if kind == "call":
        return FUNCTIONS[node[1]](*(_eval(a, values) for a in node[2]))
    a, b = _eval(node[1], values), _eval(node[2], values)
    if kind == "+":
        return a + b
    if kind == "-":
        return a - b
    if kind == "*":
        return a * b
    if b == 0:
        raise ZeroDivisionError("division by zero")
    return a / b


def parse_expression(text: str) -> Expression:
    toks = []
    pos = 0
    while pos < len(text):
        m = _TOKEN.match(text, pos)
        if not m or m.end() == pos:
            if text[pos:].strip():
                bad = pos + len(text[pos:]) - len(text[pos:].lstrip())
                raise ExpressionError(f"unexpected character '{text[bad]}' in expression", bad)
            break
        kind = m.lastgroup
        toks.append((kind, m.group(kind), m.start(kind)))
        pos = m.end()
    names: list[tuple[str, int]] = []
    i = 0

    def peek():
        return toks[i] if i < len(toks) else ("end", "", len(text))

    def take():
        nonlocal i
        i += 1
        return toks[i - 1]

    def expr():
        node = term()
        while peek()[1] in ("+", "-") and peek()[0] == "op":
            op = take()[1]
            node = (op, node, term())
        return node

    def term():
        node = factor()
        while peek()[1] in ("*", "/") and peek()[0] == "op":
            op = take()[1]
            node = (op, node, factor())
        return node

    def factor():
        kind, tok, off = peek()
        if kind == "op" and tok == "-":
            take()
            return ("neg", factor())
        if kind == "op" and tok == "+":
            take()
            return factor()
        if kind == "num":
            take()
            return ("num", float(tok))
        if kind == "op" and tok == "(":
            take()
            node = expr()
            close()
            return node
        if kind == "name":
            take()
            if peek()[1] == "(" and peek()[0] == "op":
                if tok not in FUNCTIONS:
                    raise ExpressionError(f"unknown function '{tok}' (known: min, max)", off)
                take()
                args = [expr()]
                while peek()[1] == ",":
                    take()
                    args.append(expr())
                close()
                return ("call", tok, tuple(args))
            names.append((tok, off))
            return ("name", tok)
        raise ExpressionError(f"expected a number or a parameter name, found '{tok or 'the end'}'", off)

    def close():
        kind, tok, off = peek()
        if tok != ")":
            raise ExpressionError("missing ')'", off)
        take()

    tree = expr()
    if i < len(toks):
        raise ExpressionError(f"unexpected '{toks[i][1]}' in expression", toks[i][2])
    return Expression(text, tree, tuple(names))
