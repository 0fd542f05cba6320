"""``kbpaint paint`` (photo, percepts or annotations -> painting) and ``kbpaint render`` (stroke list -> picture)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from kbpaint.engine.errors import KbpaintError

from .options import add_knowledge_options, add_workers_option, load_kb, refuse, stage_file, workers
from .perceive import add_photo_options, perceive, refuse_photo_options

KNOWLEDGE_OPTIONS = {"knowledge": "--knowledge", "extend": "--extend", "style": "--style", "set": "--set"}


def _colour(text: str) -> tuple[float, float, float]:
    """``#rrggbb`` as sRGB 0..1, for ``--ground``."""
    from kbpaint.engine.perception.plan import hex_rgb

    try:
        return hex_rgb(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a colour as #rrggbb, got '{text}'") from None


def _size(args, default: int) -> int:
    size = args.size or default
    if not 64 <= size <= 16384:
        raise KbpaintError(f"--size {size} must lie in 64..16384 pixels")
    return size


def _check_output(path: Path, suffix: str, option: str) -> None:
    if path.suffix.lower() != suffix:
        raise KbpaintError(f"{option} {path}: expected a {suffix} file")
    if not path.parent.exists():
        raise KbpaintError(f"{option} {path}: folder {path.parent} does not exist")


def annotations_for(args):
    """The renderer's input: read from ``--annotations``, or made from ``--percepts`` or the photo."""
    from kbpaint.engine.annotations import Annotations, annotate
    from kbpaint.engine.perception.analysis import Analysis

    if args.annotations:
        if args.percepts:
            raise KbpaintError("give --annotations or --percepts, not both")
        reason = "the annotations bundle already holds perception's and the knowledge's results (--annotations)"
        refuse_photo_options(args, reason)
        refuse(args, KNOWLEDGE_OPTIONS, reason)
        return Annotations.load(stage_file(args.annotations, "annotations.npz"))
    if args.percepts:
        refuse_photo_options(args, "perception already ran: these do not apply to saved percepts (--percepts)")
    kb = load_kb(args)
    analysis = (Analysis.load(stage_file(args.percepts, "percepts.npz")) if args.percepts
                else perceive(args, kb.parameters, workers(args)))
    annotations = annotate(analysis, kb.infer(analysis.percepts, workers=workers(args)), style=args.style)
    if "value_plan" in annotations.meta:
        print(f"  {annotations.meta['value_plan']['text']}", file=sys.stderr)
    return annotations


def paint(args) -> int:
    from kbpaint.engine.files import write_atomic
    from kbpaint.renderer.brush import Brush
    from kbpaint.renderer.planner import plan_strokes
    from kbpaint.renderer.raster import encode_png, render
    from kbpaint.renderer.svg import to_svg
    from kbpaint.renderer.timelapse import write_timelapse
    from kbpaint.renderer.xml_export import to_xml

    _check_output(args.output, ".png", "-o")
    if args.strokes:
        _check_output(args.strokes, ".json", "--strokes")
    if args.svg:
        _check_output(args.svg, ".svg", "--svg")
    if args.xml:
        _check_output(args.xml, ".xml", "--xml")
    if args.timelapse and args.timelapse.suffix.lower() not in (".gif", "") and not args.timelapse.is_dir():
        raise KbpaintError(f"--timelapse {args.timelapse}: give a .gif file or a folder")
    annotations = annotations_for(args)

    def progress(layer, layers, count):
        print(f"  layer {layer + 1}/{layers}: {count:,} strokes", file=sys.stderr)

    brush = Brush.from_parameters(annotations.parameters, ground=args.ground, follow_planes=not args.no_planes)
    strokes = plan_strokes(annotations, seed=args.seed, brush=brush, progress=progress)
    strokes.meta["style"] = annotations.meta.get("style") or "default"
    size = _size(args, max(annotations.shape))
    write_atomic(args.output, encode_png(render(strokes, size)))
    if args.strokes:
        write_atomic(args.strokes, strokes.to_json().encode())
    if args.svg:
        write_atomic(args.svg, to_svg(strokes, size).encode())
    if args.xml:
        write_atomic(args.xml, to_xml(strokes).encode())
    if args.timelapse:
        n = write_timelapse(strokes, args.timelapse)
        print(f"  time-lapse: {n} frames to {args.timelapse}", file=sys.stderr)
    print(f"{args.output}: {len(strokes.strokes):,} strokes in {strokes.meta['layers']} layers, "
          f"{size}px long side")
    return 0


def rerender(args) -> int:
    from kbpaint.engine.files import write_atomic
    from kbpaint.renderer.model import StrokeList
    from kbpaint.renderer.raster import encode_png, render

    _check_output(args.output, ".png", "-o")
    path = args.strokes_file
    if not path.is_file():
        raise KbpaintError(f"{path}: no such stroke list")
    strokes = StrokeList.from_json(path.read_text("utf-8"), str(path))
    size = _size(args, max(strokes.width, strokes.height))
    write_atomic(args.output, encode_png(render(strokes, size)))
    print(f"{args.output}: {len(strokes.strokes):,} strokes, {size}px long side")
    return 0


def register(sub) -> None:
    p = sub.add_parser("paint", help="paint a portrait photo with brush strokes",
                       description="Perception, the knowledge base and the stroke renderer, with the embedded "
                                   "defaults unless told otherwise; or from a saved stage: --percepts (perception "
                                   "done) or --annotations (the knowledge applied too).")
    add_photo_options(p)
    p.add_argument("--percepts", type=Path, metavar="DIR|FILE.npz",
                   help="paint from a percepts bundle ('kbpaint analyze -o DIR') instead of a photo")
    p.add_argument("--annotations", type=Path, metavar="FILE.npz",
                   help="paint from an annotations bundle ('kbpaint infer -o FILE.npz') instead of a photo")
    p.add_argument("-o", "--output", type=Path, required=True, metavar="PAINTING.png")
    p.add_argument("--size", type=int, metavar="PX", help="long side of the painting (default: the working size)")
    p.add_argument("--seed", type=int, default=0, help="the same inputs and seed give the same painting")
    p.add_argument("--no-planes", action="store_true",
                   help="strokes follow the image structure on the face too, not its planes (for comparison)")
    p.add_argument("--ground", type=_colour, metavar="#RRGGBB",
                   help="colour of the canvas ground showing between strokes (default: the knowledge's "
                        "canvas.ground_*, a warm off-white)")
    p.add_argument("--strokes", type=Path, metavar="FILE.json", help="also write the stroke list")
    p.add_argument("--svg", type=Path, metavar="FILE.svg", help="also write the strokes as SVG")
    p.add_argument("--xml", type=Path, metavar="FILE.xml", help="also write the stroke list as XML")
    p.add_argument("--timelapse", type=Path, metavar="FILE.gif|DIR",
                   help="also write the painting as it grows: an animated GIF, or PNG frames in a folder")
    add_workers_option(p)
    add_knowledge_options(p)
    p.set_defaults(func=paint)
    r = sub.add_parser("render", help="render a stroke list at any size")
    r.add_argument("strokes_file", type=Path, metavar="STROKES.json")
    r.add_argument("-o", "--output", type=Path, required=True, metavar="PICTURE.png")
    r.add_argument("--size", type=int, metavar="PX", help="long side in pixels (default: the stroke list's)")
    r.set_defaults(func=rerender)
