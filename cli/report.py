"""``kbpaint report PHOTO -o report.html``: the whole run in one page a browser opens offline."""
from __future__ import annotations

import time
from pathlib import Path

from .options import add_knowledge_options, add_workers_option, load_kb, whole, workers
from .perceive import add_percepts_option, add_photo_options, analysis_for


def run(args) -> int:
    import kbpaint
    from kbpaint.engine.critique import of_painting
    from kbpaint.engine.files import Outputs
    from kbpaint.report import LONG_SIDE, report_page

    start = time.perf_counter()
    with Outputs([args.photo, args.percepts]) as out:
        out.check(args.output, "-o", suffix=".html")
        kb = load_kb(args)
        if not args.percepts and args.long_side is None:
            args.long_side = LONG_SIDE
        analysis = analysis_for(args, kb.parameters, workers(args))
        painting = kbpaint.paint(analysis, knowledge=kb, style=args.style, seed=args.seed, workers=workers(args))
        title = Path(analysis.source).name if analysis.source else "kbpaint"
        page = report_page(painting, of_painting(analysis, painting.image), title=title).encode()
        out.add(args.output, page)
        out.commit()
    h, w = painting.annotations.shape
    print(f"{args.output}: {len(page) / 2**20:.1f} MiB, {w}x{h}, {len(painting.strokes.strokes):,} strokes in "
          f"{painting.strokes.meta['layers']} layers, {time.perf_counter() - start:.1f} s")
    return 0


def register(sub) -> None:
    p = sub.add_parser("report", help="one HTML page: photo, painting, layers, maps, traces, plan, critique",
                       description="Perceive (or read saved percepts), infer, paint and critique, and write one "
                                   "self-contained HTML page that opens offline in a browser: the photo, the "
                                   "painting and its stroke layers (hover a stroke for its rules), every percept, "
                                   "annotation and rule map over the photo with a legend, the trace of any pixel "
                                   "(click), the value plan, the palettes and the critique. The page holds every "
                                   "pixel's inputs, so it perceives at --long-side 512 by default.")
    add_photo_options(p)
    add_percepts_option(p)
    p.add_argument("-o", "--output", type=Path, required=True, metavar="REPORT.html")
    p.add_argument("--seed", type=whole(0, 2**63 - 1), default=0)
    add_workers_option(p)
    add_knowledge_options(p)
    p.set_defaults(func=run)
