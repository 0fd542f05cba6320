"""``kbpaint batch PHOTOS... -o OUT/``: photos x styles x parameter values, painted as a study."""
from __future__ import annotations

import sys
import time
from pathlib import Path

from kbpaint.engine.errors import KbpaintError

from .options import add_workers_option, whole, workers


def _seeds(text: str) -> list[int]:
    import argparse

    try:
        seeds = [int(s) for s in text.split(",")]
    except ValueError:
        seeds = []
    if not seeds or any(s < 0 for s in seeds):
        raise argparse.ArgumentTypeError(f"expected whole numbers >= 0 separated by commas, got '{text}'")
    return list(dict.fromkeys(seeds))


class Progress:
    """Paintings done / total and failures on stderr: a bar redrawn in place on a terminal,
    a line per painting otherwise (a log, a CI run)."""

    def __init__(self, stream=sys.stderr, width: int = 30):
        self.stream, self.width, self.start = stream, width, time.perf_counter()
        self.tty = stream.isatty()

    def __call__(self, done: int, total: int, failed: int, row: dict | None) -> None:
        elapsed = time.perf_counter() - self.start
        if self.tty:
            filled = self.width * done // max(1, total)
            bar = "#" * filled + "." * (self.width - filled)
            self.stream.write(f"\r  [{bar}] {done}/{total} paintings, {failed} failed, {elapsed:.0f} s")
            if done == total:
                self.stream.write("\n")
        elif row is not None:
            what = (f"{row.get('strokes', 0):,} strokes" if row["status"] == "done" else f"FAILED: {row['error']}")
            self.stream.write(f"  [{done}/{total}] {Path(row['photo']).name} · {row['variant']} · seed {row['seed']}: "
                              f"{what}\n")
        self.stream.flush()


def _count(n: int, what: str) -> str:
    return f"{n:,} {what}{'s' * (n != 1)}"


def run(args) -> int:
    from kbpaint.batch import Options, plan_batch, run_batch, summary, sweep, variants, write_results
    from kbpaint.executors import executor

    if args.output.exists() and not args.output.is_dir():
        raise KbpaintError(f"-o {args.output}: exists and is not a folder")
    if not args.output.parent.exists():
        raise KbpaintError(f"-o {args.output}: folder {args.output.parent} does not exist")
    styles = [s.strip() for s in (args.style or "default").split(",")]
    sweeps = [sweep(s) for s in args.set]
    options = Options(long_side=args.long_side, size=args.size, faces=args.faces, face=args.face,
                      require_face=args.require_face, follow_planes=not args.no_planes, strokes=args.strokes)
    batch = plan_batch(args.photos, args.output, variants=variants(styles, sweeps), seeds=args.seed, options=options,
                       knowledge=args.knowledge or (), extend=args.extend or ())
    for why in batch.refused.values():
        print(f"  refused: {why}", file=sys.stderr)
    runner = executor(workers(args), args.scheduler, args.retries)
    counts = " x ".join(_count(n, what) for n, what in ((len(batch.photos), "photo"), (len(batch.variants), "variant"),
                                                       (len(batch.seeds), "seed")))
    print(f"  {_count(len(batch.paintings), 'painting')} ({counts}) on {runner.name}", file=sys.stderr)
    try:
        outcome = run_batch(batch, runner, progress=Progress())
    finally:
        runner.close()
    written = write_results(batch, outcome)
    print(summary(batch, outcome))
    print("results: " + ", ".join(str(p) for p in written))
    if outcome.interrupted:
        print("interrupted: run the same command again to finish", file=sys.stderr)
        return 130
    return 1 if outcome.failed else 0


def register(sub) -> None:
    p = sub.add_parser("batch", help="paint photos x styles x parameter values, with a results table",
                       description="Paint every combination of the photos, styles, swept parameter values and "
                                   "seeds into OUT/: perception once per photo, reused by every painting of it; "
                                   "the knowledge compiled once per variant. Each painting is keyed by a content "
                                   "hash, so running the same command again skips what is done. Writes "
                                   "OUT/results.csv (and results.parquet with pyarrow), OUT/sheet.png and "
                                   "OUT/paintings/. Exit status 1 when any painting failed (each is in the table "
                                   "with its error), 130 when interrupted (docs/batch.md).")
    p.add_argument("photos", nargs="+", type=Path, metavar="PHOTO", help="photos, or folders of photos")
    p.add_argument("-o", "--output", type=Path, required=True, metavar="OUT/", help="the batch's folder")
    p.add_argument("--style", metavar="A,B,...", help="styles to paint in ('default' for none; default: default)")
    p.add_argument("--set", metavar="NAME=V1,V2|NAME=START:STOP:COUNT", action="append", default=[],
                   help="a parameter's values to sweep, e.g. drama=-1,0,1 or drama=-1:1:5 (repeatable: "
                        "every combination)")
    p.add_argument("--seed", type=_seeds, default=[0], metavar="S1,S2,...", help="seeds (default 0)")
    p.add_argument("--long-side", type=whole(128, 8192), default=1024, metavar="PX",
                   help="working resolution, 128..8192 (default 1024)")
    p.add_argument("--size", type=whole(64, 16384), metavar="PX", help="long side of the paintings (default: working)")
    p.add_argument("--faces", choices=["auto", "opencv", "mesh"], default="auto", help="face backend (default auto)")
    p.add_argument("--face", type=whole(0, 99), default=0, metavar="N", help="which face, largest first")
    p.add_argument("--require-face", action="store_true",
                   help="a photo in which no face is found fails (recorded), instead of being painted as a figure")
    p.add_argument("--no-planes", action="store_true", help="strokes follow the image structure on the face too")
    p.add_argument("--strokes", action="store_true", help="also write each painting's stroke list (JSON)")
    p.add_argument("--knowledge", metavar="PATH", action="append", type=Path,
                   help="knowledge file or directory instead of the shipped one (repeatable)")
    p.add_argument("--extend", metavar="PATH", action="append", type=Path,
                   help="knowledge file or directory to load after the shipped one (repeatable)")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT|local",
                   help="run on a Dask cluster (pip install 'kbpaint[dask]'); 'local' starts one here")
    p.add_argument("--retries", type=whole(0, 10), default=2, metavar="N",
                   help="times a task is run again when its worker dies (default 2)")
    add_workers_option(p)
    p.set_defaults(func=run)
