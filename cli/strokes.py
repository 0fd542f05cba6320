"""``kbpaint strokes schema``: the stroke list's JSON Schema."""
from __future__ import annotations

import json


def schema(args) -> int:
    from kbpaint.renderer.model import schema as stroke_schema

    print(json.dumps(stroke_schema(), indent=2, ensure_ascii=False))
    return 0


def register(sub) -> None:
    p = sub.add_parser("strokes", help="describe the stroke list format")
    ss = p.add_subparsers(dest="strokes_command", required=True, metavar="{schema}")
    s = ss.add_parser("schema", help="print the stroke list's JSON Schema (version 2; colours in sRGB 0..1)")
    s.set_defaults(func=schema)
