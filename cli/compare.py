"""``kbpaint compare``: two knowledge variants on one photo, perceived once."""
from __future__ import annotations

import sys
from pathlib import Path

from kbpaint.engine.errors import KbpaintError

from .options import SHORTCUTS, add_workers_option, setting, whole, workers
from .perceive import add_percepts_option, add_photo_options, analysis_for

SIDES = ("a", "b")


def _variant(args, side: str):
    """One side's knowledge: --S-knowledge replaces the shipped knowledge, --S-extend adds to it,
    --S-style and --S-set move its parameters."""
    import kbpaint

    knowledge = getattr(args, f"{side}_knowledge")
    style = getattr(args, f"{side}_style")
    shared = {name: getattr(args, dest) for dest, name in SHORTCUTS.items() if getattr(args, dest, None) is not None}
    values = {**shared, **dict(getattr(args, f"{side}_set"))}
    kb = kbpaint.knowledge_base(knowledge or None, extend=getattr(args, f"{side}_extend") or (), style=style,
                                set=values)
    parts = ([f"knowledge {', '.join(p.name for p in knowledge)}"] if knowledge else []) + \
        [f"+{p.name}" for p in getattr(args, f"{side}_extend") or ()] + ([style] if style else []) + \
        [f"{n}={v:g}" for n, v in values.items() if n not in shared]
    return kb, style, " ".join(parts) or "shipped knowledge"


def run(args) -> int:
    from kbpaint.compare import compare, differences_sheet, paintings_sheet, summary
    from kbpaint.engine.files import Outputs, png_bytes

    (kb_a, style_a, label_a), (kb_b, style_b, label_b) = (_variant(args, s) for s in SIDES)
    if label_a == label_b:
        raise KbpaintError("the two variants are the same", hint="give --a-… or --b-… options that differ")
    with Outputs([args.photo, args.percepts]) as out:
        out.check(args.output, "-o", folder=True)
        analysis = analysis_for(args, kb_a.parameters, workers(args))
        c = compare(analysis, kb_a, kb_b, labels=(label_a, label_b), styles=(style_a, style_b), seed=args.seed)
        text = summary(c)
        out.folder(args.output)
        sheets = {"paintings.png": png_bytes(paintings_sheet(c)), "differences.png": png_bytes(differences_sheet(c))}
        for name, data in sheets.items():
            out.add(args.output / name, data)
        out.add(args.output / "summary.txt", (text + "\n").encode())
        if args.report:
            out.add(args.output / "report.html", _report(analysis, c, sheets, text))
        out.commit()
    print(text)
    made = ", ".join(["paintings.png", "differences.png", "summary.txt"] + (["report.html"] if args.report else []))
    print(f"\nwrote {args.output}/{made}", file=sys.stderr)
    return 0


def _report(analysis, c, sheets: dict[str, bytes], text: str) -> bytes:
    """Variant b's report, with the comparison as a tab of its own."""
    import kbpaint
    from kbpaint.report import report_page, uri

    b = c.b
    painting = kbpaint.Painting(b.painting, b.strokes, b.annotations, analysis, b.inference)
    title = f"{Path(analysis.source).name if analysis.source else 'kbpaint'}: {b.label}"
    return report_page(painting, b.checks, title=title, compare={
        "a": c.a.label, "b": b.label, "images": [uri(png) for png in sheets.values()], "summary": text}).encode()


def register(sub) -> None:
    p = sub.add_parser("compare", help="two knowledge variants on one photo: paintings, differences, rules, critique",
                       description="Paint one photo with two knowledge variants, perceived once: OUT/paintings.png "
                                   "(photo, a, b, and where their lightness differs), OUT/differences.png (every "
                                   "annotation's change b - a), and the rules whose firing changed most with both "
                                   "critiques (printed, and OUT/summary.txt); with --report, variant b's report with a Compare tab.")
    add_photo_options(p)
    add_percepts_option(p)
    p.add_argument("-o", "--output", type=Path, required=True, metavar="OUT/")
    p.add_argument("--seed", type=whole(0, 2**63 - 1), default=0)
    p.add_argument("--report", action="store_true",
                   help="also OUT/report.html: variant b's report (kbpaint report) with the comparison as a tab")
    for side in SIDES:
        g = p.add_argument_group(f"variant {side}")
        g.add_argument(f"--{side}-knowledge", metavar="PATH", action="append", type=Path,
                       help="knowledge instead of the shipped one (repeatable)")
        g.add_argument(f"--{side}-extend", metavar="PATH", action="append", type=Path,
                       help="an overlay loaded after the knowledge (repeatable)")
        g.add_argument(f"--{side}-style", metavar="NAME", help="a style")
        g.add_argument(f"--{side}-set", metavar="NAME=VALUE", action="append", type=setting, default=[],
                       help="a parameter value (repeatable)")
    add_workers_option(p)
    p.set_defaults(func=run)
