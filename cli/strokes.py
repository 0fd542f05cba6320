"""``kbpaint strokes schema``: the stroke list's JSON Schema; ``kbpaint strokes stats``: how it lays in the masses."""
from __future__ import annotations

import json
from pathlib import Path


def schema(args) -> int:
    from kbpaint.renderer.model import schema as stroke_schema

    print(json.dumps(stroke_schema(), indent=2, ensure_ascii=False))
    return 0


def stats(args) -> int:
    from kbpaint.engine.files import read_text
    from kbpaint.engine.perception.analysis import Analysis
    from kbpaint.renderer.model import StrokeList
    from kbpaint.renderer.stats import stroke_stats, table

    from .options import stage_file

    strokes = StrokeList.from_json(read_text(args.strokes_file, "stroke list"), str(args.strokes_file))
    analysis = Analysis.load(stage_file(args.percepts, "percepts.npz"))
    levels = None
    if args.annotations:
        from kbpaint.engine.annotations import Annotations
        from kbpaint.engine.errors import KbpaintError
        from kbpaint.renderer.planner import level_masses

        annotations = Annotations.load(stage_file(args.annotations, "annotations.npz"))
        if annotations.shape != analysis.rgb.shape[:2]:
            raise KbpaintError(f"{args.annotations}: the annotations are {annotations.shape[1]}x{annotations.shape[0]}, "
                             f"the percepts {analysis.rgb.shape[1]}x{analysis.rgb.shape[0]}: not of the same photo")
        levels = level_masses(annotations)
    rows = stroke_stats(strokes, analysis.percepts, levels)
    print(json.dumps(rows, indent=2) if args.json else table(rows))
    return 0


def register(sub) -> None:
    p = sub.add_parser("strokes", help="describe the stroke list format")
    ss = p.add_subparsers(dest="strokes_command", required=True, metavar="{schema,stats}")
    s = ss.add_parser("schema", help="print the stroke list's JSON Schema (version 5; colours in sRGB 0..1)")
    s.set_defaults(func=schema)
    t = ss.add_parser("stats", help="per layer: strokes, lengths, widths, density on the skin, mass crossings",
                      description="How a stroke list lays in the masses of its photo: per layer the strokes, their "
                                  "median and 90th-percentile length and median width (working pixels), how many "
                                  "start on the skin per 10,000 px² of it, and the share whose path crosses a gross "
                                  "tone mass (renderer/stats.py).")
    t.add_argument("strokes_file", type=Path, metavar="STROKES.json")
    t.add_argument("--percepts", type=Path, required=True, metavar="DIR|FILE.npz",
                   help="the percepts bundle of the photo it paints ('kbpaint analyze -o DIR')")
    t.add_argument("--annotations", type=Path, metavar="DIR|FILE.npz",
                   help="the annotations bundle it was painted from ('kbpaint infer -o FILE.npz'): the crossings are then "
                        "counted against each level's own masses, the tone maps the level painted from")
    t.add_argument("--json", action="store_true")
    t.set_defaults(func=stats)
