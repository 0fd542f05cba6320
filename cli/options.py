"""Parsing of option values shared by commands; bad values raise argparse errors (exit 2)."""
from __future__ import annotations

import argparse
import os
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from pathlib import Path

from kbpaint.engine.errors import KbpaintError


def setting(text: str) -> tuple[str, float]:
    """``NAME=VALUE`` for ``--set``."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got '{text}'")
    try:
        number = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{value}' is not a number (in '{text}')") from None
    if number != number or number in (float("inf"), float("-inf")):
        raise argparse.ArgumentTypeError(f"'{value}' is not a finite number (in '{text}')")
    return name.strip(), number


def point(text: str) -> tuple[int, int]:
    """``X,Y`` in pixels."""
    parts = text.split(",")
    try:
        x, y = (int(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y in whole pixels, got '{text}'") from None
    return x, y


def whole(lo: int, hi: int | None = None):
    """An option value that is a whole number in lo..hi, checked when the options are parsed."""
    def parse(text: str) -> int:
        try:
            n = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number, got '{text}'") from None
        if n < lo or (hi is not None and n > hi):
            raise argparse.ArgumentTypeError(f"{n} must lie in {lo}..{hi}" if hi is not None else
                                             f"{n} must be at least {lo}")
        return n
    return parse


def fraction(text: str) -> float:
    """A finite number in [0, 1]."""
    try:
        v = float(text)
    except ValueError:
        v = float("nan")
    if not 0 <= v <= 1:  # also refuses nan
        raise argparse.ArgumentTypeError(f"expected a number in [0, 1], got '{text}'")
    return v


positive_int = whole(1)


def add_knowledge_options(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("knowledge")
    g.add_argument("--knowledge", metavar="PATH", action="append", type=Path,
                   help="knowledge file or directory to use instead of the shipped one (repeatable)")
    g.add_argument("--extend", metavar="PATH", action="append", type=Path,
                   help="knowledge file or directory to load after the shipped one (repeatable)")
    g.add_argument("--style", help="style name (see the knowledge's styles/ folder) or a style file")
    g.add_argument("--set", metavar="NAME=VALUE", action="append", type=setting, default=[],
                   help="set a parameter, e.g. --set value_plan.shadow_darkening=0.5 (repeatable; "
                        "'kbpaint rules show --parameters' lists them)")


def add_workers_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--workers", type=positive_int, metavar="N",
                   help=f"processes or threads to use (default: the machine's cores, {os.cpu_count() or 1} here)")


def workers(args) -> int:
    return args.workers or os.cpu_count() or 1


def knowledge_paths(args) -> list[Path]:
    from kbpaint.engine.fuzzy.knowledge_base import shipped_knowledge

    base = list(args.knowledge) if args.knowledge else [shipped_knowledge()]
    return base + list(args.extend or [])


def settings(args) -> dict[str, float]:
    """``--set`` values, after the shortcut options that stand for parameters (``--set`` wins)."""
    out = {name: getattr(args, dest) for dest, name in SHORTCUTS.items() if getattr(args, dest, None) is not None}
    out.update(dict(args.set))
    return out


def load_kb(args):
    from kbpaint.engine.fuzzy.knowledge_base import load_knowledge

    return load_knowledge(knowledge_paths(args), style=args.style, params=settings(args))


class Loading:
    """A knowledge base loading in a thread: calling it waits for the knowledge base and
    returns it (raising the loading's error, if any); :meth:`parameters` its parameter
    values, for :func:`.perceive.perceive`."""

    def __init__(self, future):
        self._future = future

    def __call__(self):
        return self._future.result()

    def parameters(self) -> dict[str, float]:
        return self().parameters


@contextmanager
def loading_kb(args, *, infer: bool = True):
    """:func:`load_kb` in a thread (for a command that will ``infer``, the inference's
    compiled code warming up after it) while the caller goes on with work that runs mostly
    outside the interpreter (reading the photo, OpenCV's faces and GrabCut); yields a
    :class:`Loading`."""
    def load():
        kb = load_kb(args)
        if infer:
            kb.warm_up()
        return kb

    with ThreadPoolExecutor(1, thread_name_prefix="kbpaint-knowledge") as pool:
        yield Loading(pool.submit(load))


#: Options that are shortcuts for knowledge parameters: option dest -> parameter.
SHORTCUTS = {"mass_size": "perception.mass_size", "clumping": "perception.clumping",
             "detail_side": "perception.detail_in_lights"}


def refuse(args, options: dict[str, str], reason: str) -> None:
    """Exit 2 naming each option of ``options`` (dest -> flag) that was given, with ``reason``."""
    given = [flag for dest, flag in options.items()
             if (v := getattr(args, dest, None)) is not None and v is not False and v != []]
    if given:
        raise KbpaintError(f"{', '.join(given)}: {reason}")


def stage_file(path: Path, name: str) -> Path:
    """A stage's file, given itself or the folder ``kbpaint analyze`` wrote it into."""
    return path / name if path.is_dir() else path
