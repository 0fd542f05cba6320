"""``kbpaint critique PHOTO PAINTING``: the painting measured against the knowledge."""
from __future__ import annotations

import json
from pathlib import Path

from kbpaint.engine.errors import KbpaintError

from .options import add_knowledge_options, add_workers_option, loading_kb, workers
from .perceive import add_percepts_option, add_photo_options, analysis_for


def run(args) -> int:
    from kbpaint.engine.critique import critique, table
    from kbpaint.engine.perception.photo import read_photo

    with loading_kb(args, infer=False) as knowledge:  # the knowledge loads while the photo's objects are found
        analysis = analysis_for(args, knowledge.parameters, workers(args))
    if not args.painting.is_file():
        raise KbpaintError(f"{args.painting}: no such painting")
    painting = read_photo(args.painting).rgb
    ph, pw = painting.shape[:2]
    h, w = analysis.rgb.shape[:2]
    if abs(pw / ph - w / h) > 0.02:
        raise KbpaintError(f"{args.painting}: a {pw}x{ph} painting does not have the photo's shape ({w}x{h})",
                           hint="critique a painting of this photo")
    checks = critique(analysis.rgb, painting, analysis.percepts, analysis.plan)
    if args.json:
        print(json.dumps({"photo": analysis.source, "painting": str(args.painting),
                          "checks": [c.as_dict() for c in checks]}, indent=2))
    else:
        print(table(checks))
    return 0


def register(sub) -> None:
    p = sub.add_parser("critique", help="measure a painting against the knowledge",
                       description="Measure a painting against what the knowledge asks (detail at the centre of "
                                   "interest, none in the shadows, greyed and temperature-shifted shadows, one "
                                   "dominant value, found edges near the centre, a calm background), each next to "
                                   "the same measurement on the photo (docs/critique.md).")
    add_photo_options(p)
    p.add_argument("painting", type=Path, metavar="PAINTING.png", help="the painting of PHOTO")
    add_percepts_option(p)
    p.add_argument("--json", action="store_true", help="print the checks as JSON")
    add_workers_option(p)
    add_knowledge_options(p)
    p.set_defaults(func=run)
