"""``kbpaint infer``: run the knowledge base on percepts; write annotations; explain."""
from __future__ import annotations

import json
from pathlib import Path

from kbpaint.engine import KbpaintError, load_knowledge
from kbpaint.engine.files import colour_map, load_arrays, save_arrays, write_png
from kbpaint.engine.fuzzy import explain
from kbpaint.engine.painted import annotate

from .options import add_knowledge_options, knowledge_paths, point
from .perceive import add_photo_options, perceive


def run(args) -> int:
    if not (args.output or args.explain or args.at or args.maps):
        raise KbpaintError("nothing to do", hint="give -o FILE.npz, --explain, --at X,Y or --maps DIR")
    kb = load_knowledge(knowledge_paths(args), style=args.style, params=dict(args.set))
    if args.percepts and (args.photo or args.bracket or args.demo):
        raise KbpaintError("give a photo or --percepts, not both")
    analysis = None if args.percepts else perceive(args)
    percepts = load_arrays(args.percepts) if args.percepts else analysis.percepts
    result = kb.infer(percepts)
    annotations, dominance = (annotate(result.outputs, percepts, analysis.plan, kb.parameters) if analysis
                              else (result.outputs, None))
    report = {}
    if args.output:
        save_arrays(args.output, annotations)
    if args.explain:
        report["summary"] = explain.summary(result, threshold=args.threshold)
        if analysis:
            report["summary"]["perception"] = {"notes": analysis.notes, "face": analysis.plan.get("face")}
        if dominance:
            report["summary"]["value_plan"] = {"dominant": dominance.dominant, "shares_before": dominance.before,
                                               "shares_after": dominance.after, "text": dominance.describe()}
    if args.at:
        x, y = args.at
        if len(result.shape) != 2:
            raise KbpaintError(f"--at needs two-dimensional percepts; these have shape {result.shape}")
        h, w = result.shape
        if not (0 <= x < w and 0 <= y < h):
            raise KbpaintError(f"--at {x},{y} lies outside the {w}x{h} percepts",
                               hint=f"x in 0..{w - 1}, y in 0..{h - 1}")
        report["trace"] = explain.trace(result, (y, x))
    if args.maps:
        maps = explain.activation_maps(result)
        if "painted_value" in annotations and maps:
            maps["painted_value"] = annotations["painted_value"]
        if not maps:
            raise KbpaintError(f"--maps needs two-dimensional percepts; these have shape {result.shape}")
        args.maps.mkdir(parents=True, exist_ok=True)
        for name, values in maps.items():
            write_png(args.maps / f"{name}.png", colour_map(values))
        report["maps"] = {"folder": str(args.maps), "count": len(maps)}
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
                                   "percepts; write the annotations and explain which rules fired where.")
    add_photo_options(p)
    p.add_argument("--percepts", type=Path, metavar="FILE.npz",
                   help="percept arrays by name, all of one shape (instead of a photo)")
    p.add_argument("-o", "--output", type=Path, metavar="FILE.npz", help="write the annotations (float32)")
    p.add_argument("--explain", action="store_true",
                   help="per rule: share fired, mean and max activation, where; per output: distribution")
    p.add_argument("--at", type=point, metavar="X,Y", help="trace one pixel (column X, row Y)")
    p.add_argument("--maps", type=Path, metavar="DIR", help="write one PNG map per rule and per output")
    p.add_argument("--threshold", type=float, default=explain.FIRED,
                   help=f"activation above which a rule counts as fired (default {explain.FIRED})")
    p.add_argument("--format", choices=["text", "json"], default="text")
    add_knowledge_options(p)
    p.set_defaults(func=run)
