"""Entry point of the ``kbpaint`` command: parse, dispatch, and turn user errors into exit 2."""
from __future__ import annotations

import argparse
import sys

from kbpaint.engine.errors import KbpaintError

from . import analyze, batch, compare, critique, infer, knowledge, paint, report, rules, strokes


class _Parser(argparse.ArgumentParser):
    """Reports a bad option in two lines (the error and where to find help), exit status 2."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: error: {message}\n(see '{self.prog} --help')\n")


class _Version(argparse.Action):
    """``--version``: the installed package's version, looked up only when asked for (the
    package metadata's import costs every other command a few hundredths of a second)."""

    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS, help=None):
        super().__init__(option_strings, dest=dest, default=default, nargs=0,
                         help=help or "show the version and exit")

    def __call__(self, parser, namespace, values, option_string=None):
        from importlib.metadata import PackageNotFoundError, version

        try:
            v = version("kbpaint")
        except PackageNotFoundError:
            v = "unknown"
        print(f"kbpaint {v}")
        parser.exit()


def parser() -> argparse.ArgumentParser:
    p = _Parser(prog="kbpaint", description="Knowledge-based painterly portraits.")
    p.add_argument("--version", action=_Version)
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    rules.register(sub)
    analyze.register(sub)
    infer.register(sub)
    paint.register(sub)
    batch.register(sub)
    critique.register(sub)
    report.register(sub)
    compare.register(sub)
    knowledge.register(sub)
    strokes.register(sub)
    return p


def _terminate(signum, frame):
    raise KeyboardInterrupt  # like Ctrl-C: outputs not yet committed are removed on the way out


def main(argv: list[str] | None = None) -> int:
    import signal
    import warnings

    args = parser().parse_args(argv)
    previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # libraries' warnings are not the user's errors
            return args.func(args)
    except KbpaintError as exc:
        for problem in exc.problems:
            print(problem.format(), file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 0
    finally:
        signal.signal(signal.SIGTERM, previous)


def entry() -> None:
    """The ``kbpaint`` command: :func:`main`'s exit status, the interpreter's teardown left
    out. By then every output is written and closed and every worker process joined;
    freeing a painting's arrays and modules one object at a time would only add a tenth of
    a second to what the user waits for."""
    import os

    status = main()
    try:
        sys.stdout.flush()
        sys.stderr.flush()
    except BrokenPipeError:
        pass
    os._exit(status)


if __name__ == "__main__":
    entry()
