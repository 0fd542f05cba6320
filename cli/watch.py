"""``kbpaint paint --watch``: repaint a preview whenever a knowledge or style file changes.

Perception runs once (or is read from ``--percepts``); each change reloads the knowledge,
infers, plans and renders, and replaces the preview atomically. A knowledge file with
errors prints them, located, and the loop waits for the next change. Ctrl-C ends it.
"""
from __future__ import annotations

import sys
import time
from pathlib import Path

from kbpaint.engine.errors import KbpaintError

from .options import knowledge_paths, load_kb, workers
from .perceive import analysis_for

#: Milliseconds of quiet after a change before repainting (an editor's save is several writes).
DEBOUNCE_MS = 200
#: How often the watcher reports that nothing changed (it lets the loop say when it is ready).
RUST_TIMEOUT_MS = 500


def watched(args, kb) -> list[Path]:
    """What a change to repaints on: the knowledge paths, and the style file when one is named."""
    paths = [p for p in knowledge_paths(args) if p.exists()]
    if kb is not None and kb.knowledge.style:
        paths += [Path(f) for f in kb.knowledge.files if "styles" in Path(f).parts]
    if args.style and Path(args.style).exists():
        paths.append(Path(args.style))
    return list(dict.fromkeys(p.resolve() for p in paths))


def repaint(args, analysis) -> object | None:
    """One preview; the knowledge base it used, or None when the knowledge has errors."""
    import kbpaint
    from kbpaint.engine.files import write_atomic
    from kbpaint.renderer.raster import encode_png

    start = time.perf_counter()
    try:
        kb = load_kb(args)
    except KbpaintError as exc:
        for problem in exc.problems:
            print(problem.format(), file=sys.stderr)
        print("  (not repainted: waiting for the next change)", file=sys.stderr, flush=True)
        return None
    moved = [n for n, v in kb.parameters.items() if n.startswith("perception.") and analysis.parameters.get(n, v) != v]
    if moved:
        print(f"  note: {', '.join(moved)} changed, but perception ran once: restart to perceive again",
              file=sys.stderr)
    painting = kbpaint.paint(analysis, knowledge=kb, style=args.style, seed=args.seed, size=args.size,
                             follow_planes=not args.no_planes, ground=args.ground, workers=workers(args))
    write_atomic(args.output, encode_png(painting.image))
    print(f"painted {args.output}: {len(painting.strokes.strokes):,} strokes in {time.perf_counter() - start:.1f} s",
          flush=True)
    return kb


def watch(args) -> int:
    try:
        from watchfiles import watch as changes
    except ImportError:
        raise KbpaintError("--watch needs watchfiles", hint="pip install 'kbpaint[watch]'") from None

    for flag, value in (("--strokes", args.strokes), ("--svg", args.svg), ("--xml", args.xml),
                        ("--timelapse", args.timelapse), ("--annotations", args.annotations)):
        if value:
            raise KbpaintError(f"{flag}: --watch repaints the preview (-o) only")
    analysis = analysis_for(args, load_kb(args).parameters, workers(args))
    before = _stamps(watched(args, None))
    kb = repaint(args, analysis)
    paths = watched(args, kb)
    started = False
    try:
        # empty sets come every RUST_TIMEOUT_MS: the first says the watcher runs
        for changed in changes(*paths, debounce=DEBOUNCE_MS, step=50, rust_timeout=RUST_TIMEOUT_MS,
                               yield_on_timeout=True):
            if not started:
                started = True
                print(f"watching {', '.join(str(p) for p in paths)} (Ctrl-C to stop)", file=sys.stderr, flush=True)
                if _stamps(paths) != before:   # saved while the first preview was painted
                    changed = True
            if changed:
                kb = repaint(args, analysis) or kb
    except KeyboardInterrupt:
        pass
    return 0


def _stamps(paths: list[Path]) -> dict[str, int]:
    """Modification times of the files under ``paths``."""
    out = {}
    for p in paths:
        for f in ([p] if p.is_file() else p.rglob("*") if p.is_dir() else []):
            if f.is_file():
                out[str(f)] = f.stat().st_mtime_ns
    return out
