"""``kbpaint infer``: run the knowledge base on percepts; write annotations; explain."""
from __future__ import annotations

import json
import sys
from pathlib import Path

from kbpaint.engine.errors import KbpaintError

from .options import add_knowledge_options, add_workers_option, fraction, loading_kb, point, stage_file, workers
from .perceive import SAVED, add_photo_options, perceive, refuse_photo_options

FIRED = 0.1  # the default of --threshold: kbpaint.engine.fuzzy.explain.FIRED (checked by a test)


def load_percepts(path: Path):
    """A percepts bundle as an :class:`Analysis`, or bare percept arrays (a plain ``.npz``) as a dict."""
    from kbpaint.engine.files import is_bundle, load_arrays
    from kbpaint.engine.perception.analysis import Analysis

    path = stage_file(path, "percepts.npz")
    arrays = load_arrays(path)
    if is_bundle(arrays):
        return Analysis.load(path)
    print(f"note: {path} holds bare percept arrays, not a percepts bundle: no plan, so no painted_value "
          "(write a bundle with 'kbpaint analyze PHOTO -o DIR')", file=sys.stderr)
    return arrays


def run(args) -> int:
    from kbpaint.engine.files import Outputs

    if not (args.output or args.explain or args.at or args.maps):
        raise KbpaintError("nothing to do", hint="give -o FILE.npz, --explain, --at X,Y or --maps DIR")
    with Outputs([args.photo, args.percepts, *(args.bracket or [])]) as out:
        if args.output:
            out.check(args.output, "-o", suffix=".npz")
        if args.maps:
            out.check(args.maps, "--maps", folder=True)
        return _run(args, out)


def _run(args, out) -> int:
    from kbpaint.engine.annotations import annotate
    from kbpaint.engine.files import colour_map, npz_bytes, png_bytes
    from kbpaint.engine.fuzzy import explain

    if args.percepts:
        refuse_photo_options(args, SAVED)
    with loading_kb(args) as knowledge:  # the knowledge loads while the photo's objects are found
        loaded = (load_percepts(args.percepts) if args.percepts
                  else perceive(args, knowledge.parameters, workers(args)))
        kb = knowledge()
    analysis = None if isinstance(loaded, dict) else loaded
    percepts = loaded if analysis is None else analysis.percepts
    result = kb.infer(percepts, workers=workers(args))
    annotations = annotate(analysis, result, style=args.style) if analysis else None
    report = {}
    if args.output:
        out.add(args.output, annotations.bundle() if annotations else npz_bytes(result.outputs))
    if args.explain:
        report["summary"] = explain.summary(result, threshold=args.threshold)
        context = report["summary"]["context"] = []
        if annotations and "value_plan" in annotations.meta:
            context.append({"name": "value_plan", **annotations.meta["value_plan"],
                            "lines": [f"painted value (image-wide): {annotations.meta['value_plan']['text']}"]})
        if analysis:
            context.append({"name": "perception", "notes": analysis.notes, "face": analysis.plan.get("face"),
                            "lines": analysis.describe()})
    if args.at:
        x, y = args.at
        if len(result.shape) != 2:
            raise KbpaintError(f"--at needs two-dimensional percepts; these have shape {result.shape}")
        h, w = result.shape
        if not (0 <= x < w and 0 <= y < h):
            raise KbpaintError(f"--at {x},{y} lies outside the {w}x{h} percepts",
                               hint=f"x in 0..{w - 1}, y in 0..{h - 1}")
        report["trace"] = explain.trace(result, (y, x), all_rules=args.all)
    if args.maps:
        maps = explain.activation_maps(result)
        if not maps:
            raise KbpaintError(f"--maps needs two-dimensional percepts; these have shape {result.shape}")
        if annotations and "painted_value" in annotations.values:
            maps["painted_value"] = annotations.values["painted_value"]
        out.folder(args.maps)
        for name, values in maps.items():
            out.add(args.maps / f"{name}.png", png_bytes(colour_map(values)))
        report["maps"] = {"folder": str(args.maps), "count": len(maps)}
    out.commit()
    if args.format == "json":
        print(json.dumps(report, indent=2, default=float))
    else:
        if "summary" in report:
            print(explain.summary_text(report["summary"]))
        if "trace" in report:
            print(("\n" if "summary" in report else "") + explain.trace_text(report["trace"]))
        if "maps" in report:
            print(f"wrote {report['maps']['count']} maps to {report['maps']['folder']}/")
    return 0


def register(sub) -> None:
    p = sub.add_parser("infer", help="run the knowledge base on percepts and explain what fired",
                       description="Run the knowledge base on a photo (through perception) or on saved "
                                   "percepts; write the annotations bundle and explain which rules fired where.")
    add_photo_options(p)
    p.add_argument("--percepts", type=Path, metavar="DIR|FILE.npz",
                   help="a percepts bundle from 'kbpaint analyze -o DIR' (the folder or its percepts.npz), "
                        "or bare percept arrays by name, all of one shape (instead of a photo)")
    p.add_argument("-o", "--output", type=Path, metavar="FILE.npz",
                   help="write the annotations bundle ('kbpaint paint --annotations' reads it); "
                        "from bare percepts, the bare output arrays")
    p.add_argument("--explain", action="store_true",
                   help="per rule: share fired, mean and max activation, where; per output: distribution")
    p.add_argument("--at", type=point, metavar="X,Y", help="trace one pixel (column X, row Y)")
    p.add_argument("--all", action="store_true", help="with --at: list the rules that do not fire there too")
    p.add_argument("--maps", type=Path, metavar="DIR", help="write one PNG map per rule and per output")
    p.add_argument("--threshold", type=fraction, default=FIRED,
                   help=f"activation above which a rule counts as fired (default {FIRED})")
    p.add_argument("--format", choices=["text", "json"], default="text")
    add_workers_option(p)
    add_knowledge_options(p)
    p.set_defaults(func=run)
