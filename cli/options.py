"""Parsing of option values shared by commands; bad values raise argparse errors (exit 2)."""
from __future__ import annotations

import argparse
from pathlib import Path

from kbpaint.engine import shipped_knowledge


def setting(text: str) -> tuple[str, float]:
    """``NAME=VALUE`` for ``--set``."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got '{text}'")
    try:
        return name.strip(), float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"'{value}' is not a number (in '{text}')") from None


def point(text: str) -> tuple[int, int]:
    """``X,Y`` in pixels."""
    parts = text.split(",")
    try:
        x, y = (int(p) for p in parts)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected X,Y in whole pixels, got '{text}'") from None
    return x, y


def add_knowledge_options(p: argparse.ArgumentParser) -> None:
    g = p.add_argument_group("knowledge")
    g.add_argument("--knowledge", metavar="PATH", action="append", type=Path,
                   help="knowledge file or directory to use instead of the shipped one (repeatable)")
    g.add_argument("--extend", metavar="PATH", action="append", type=Path,
                   help="knowledge file or directory to load after the shipped one (repeatable)")
    g.add_argument("--style", help="style name (see the knowledge's styles/ folder) or a style file")
    g.add_argument("--set", metavar="NAME=VALUE", action="append", type=setting, default=[],
                   help="set a parameter, e.g. --set value_plan.shadow_darkening=0.5 (repeatable)")


def knowledge_paths(args) -> list[Path]:
    base = list(args.knowledge) if args.knowledge else [shipped_knowledge()]
    return base + list(args.extend or [])
