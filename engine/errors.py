"""The one error type for problems a user can cause, and the located problems it carries.

A rule file, a photo, a mask, a percept file or an option can be wrong. Each such
problem is a :class:`Problem` that knows where it is (file, line, column, 1-based)
and, where one helps, a hint. :class:`KbpaintError` carries one or more problems;
the CLI prints them and exits with status 2. Tracebacks are for bugs only.
"""
from __future__ import annotations

import difflib
import linecache
from dataclasses import dataclass, field
from typing import Iterable, Sequence


@dataclass(frozen=True)
class Location:
    """A place in a user's file: path and 1-based line and column (0 = unknown)."""

    file: str
    line: int = 0
    column: int = 0

    def __str__(self) -> str:
        if self.line:
            return f"{self.file}:{self.line}:{self.column}"
        return self.file

    def shifted(self, columns: int) -> "Location":
        """The same line, ``columns`` further right (for positions inside a scalar)."""
        if not self.line:
            return self
        return Location(self.file, self.line, self.column + columns)


#: The most characters of an offending line an error shows.
SHOWN = 100


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a user's input."""

    message: str
    location: Location | None = None
    hint: str | None = None
    severity: str = "error"

    def format(self, *, source_line: str | None = None) -> str:
        """``file:line:col: error: message``, then the offending line with a caret, then the hint."""
        head = f"{self.location}: " if self.location else ""
        lines = [f"{head}{self.severity}: {self.message}"]
        if source_line is None and self.location and self.location.line:
            source_line = linecache.getline(self.location.file, self.location.line) or None
        if source_line is not None and self.location and self.location.column:
            text, col = source_line.rstrip(), self.location.column - 1
            if len(text) > SHOWN:  # a window of the line around the column
                start = max(0, min(col - SHOWN // 2, len(text) - SHOWN))
                text, col = ("…" if start else "") + text[start:start + SHOWN] + "…", col - start + (1 if start else 0)
            lines.append(f"    {text}")
            lines.append("    " + " " * col + "^")
        if self.hint:
            lines.append(f"    hint: {self.hint}")
        return "\n".join(lines)


class KbpaintError(Exception):
    """A user-caused problem (or several), reported without a traceback, exit status 2."""

    def __init__(self, problems: Problem | str | Sequence[Problem], *, hint: str | None = None):
        if isinstance(problems, str):
            problems = [Problem(problems, hint=hint)]
        elif isinstance(problems, Problem):
            problems = [problems]
        self.problems: list[Problem] = list(problems)
        super().__init__("\n".join(f"{p.location}: {p.message}" if p.location else p.message
                                   for p in self.problems))

    @property
    def errors(self) -> list[Problem]:
        return [p for p in self.problems if p.severity == "error"]


@dataclass
class ProblemLog:
    """Collects every problem found in one pass, so a user sees them all at once."""

    problems: list[Problem] = field(default_factory=list)

    def error(self, message: str, location: Location | None = None, hint: str | None = None) -> None:
        self.problems.append(Problem(message, location, hint, "error"))

    def warning(self, message: str, location: Location | None = None, hint: str | None = None) -> None:
        self.problems.append(Problem(message, location, hint, "warning"))

    @property
    def has_errors(self) -> bool:
        return any(p.severity == "error" for p in self.problems)

    def raise_if_errors(self) -> None:
        if self.has_errors:
            raise KbpaintError(self.problems)


def did_you_mean(word: str, choices: Iterable[str]) -> str | None:
    """A hint naming the closest of ``choices`` to ``word``, or listing them when few."""
    choices = sorted(set(choices))
    close = difflib.get_close_matches(word, choices, n=1, cutoff=0.6)
    if close:
        return f"did you mean '{close[0]}'?"
    if not choices:
        return None
    if len(choices) <= 12:
        return "expected one of: " + ", ".join(choices)
    return None


def require_parameters(values, names: Iterable[str], *, reader: str, keep: str) -> None:
    """A :class:`KbpaintError` naming those of the parameters ``names`` that a knowledge base's
    ``values`` do not define (a knowledge tree of its own, or an older one): ``reader`` reads
    them, ``keep`` is the shipped file that defines them."""
    missing = [p for p in names if p not in values]
    if missing:
        more = f" and {len(missing) - 4} more" if len(missing) > 4 else ""
        raise KbpaintError(f"the knowledge defines no parameter(s) {', '.join(missing[:4])}{more}",
                           hint=f"{reader} reads them: keep {keep} among the knowledge")
