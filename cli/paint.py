"""``kbpaint paint`` (photo, percepts or annotations -> painting) and ``kbpaint render`` (stroke list -> picture)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from kbpaint.engine.errors import KbpaintError

from .options import add_knowledge_options, add_workers_option, loading_kb, refuse, stage_file, whole, workers
from .perceive import SAVED, add_photo_options, perceive, refuse_photo_options

KNOWLEDGE_OPTIONS = {"knowledge": "--knowledge", "extend": "--extend", "style": "--style", "set": "--set"}


def _colour(text: str) -> tuple[float, float, float]:
    """``#rrggbb`` as sRGB 0..1, for ``--ground``."""
    from kbpaint.engine.perception.plan import hex_rgb

    try:
        return hex_rgb(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a colour as #rrggbb, got '{text}'") from None


def _size(args, default: int) -> int:
    """--size, else the working size (a canvas of at least 64 px)."""
    return args.size or max(64, default)


def _inputs(args) -> list:
    return [p for p in [getattr(args, "photo", None), *(getattr(args, "bracket", None) or []),
                        getattr(args, "percepts", None), getattr(args, "annotations", None),
                        getattr(args, "strokes_file", None)] if p]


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
        refuse_photo_options(args, SAVED)
    with loading_kb(args) as knowledge:  # the knowledge loads while the photo's objects are found
        analysis = (Analysis.load(stage_file(args.percepts, "percepts.npz")) if args.percepts
                    else perceive(args, knowledge.parameters, workers(args)))
        kb = knowledge()
    annotations = annotate(analysis, kb.infer(analysis.percepts, workers=workers(args)), style=args.style)
    if "value_plan" in annotations.meta:
        print(f"  {annotations.meta['value_plan']['text']}", file=sys.stderr)
    return annotations


def paint(args) -> int:
    from kbpaint.engine.files import Outputs

    if args.watch:
        from .watch import watch

        Outputs(_inputs(args)).check(args.output, "-o", suffix=".png")
        return watch(args)

    with Outputs(_inputs(args)) as out:
        out.check(args.output, "-o", suffix=".png")
        for path, option, suffix in ((args.strokes, "--strokes", ".json"), (args.svg, "--svg", ".svg"),
                                     (args.xml, "--xml", ".xml")):
            if path:
                out.check(path, option, suffix=suffix)
        if args.timelapse:
            gif = args.timelapse.suffix.lower() == ".gif"
            if not gif and args.timelapse.suffix and not args.timelapse.is_dir():
                raise KbpaintError(f"--timelapse {args.timelapse}: give a .gif file or a folder")
            out.check(args.timelapse, "--timelapse", folder=not gif)
        return _paint(args, out)


def _paint(args, out) -> int:
    from kbpaint.renderer import melt, pickup
    from kbpaint.renderer.brush import Brush
    from kbpaint.renderer.pipelined import plan_and_render
    from kbpaint.renderer.raster import encode_png

    melt.warm_up()  # the renderer's compiled code loads while the photo is perceived
    pickup.warm_up()
    annotations = annotations_for(args)

    def progress(layer, layers, count):
        print(f"  layer {layer + 1}/{layers}: {count:,} strokes", file=sys.stderr)

    brush = Brush.from_parameters(annotations.parameters, ground=args.ground, follow_planes=not args.no_planes)
    size = _size(args, max(annotations.shape))
    strokes, image = plan_and_render(annotations, size, seed=args.seed, brush=brush, progress=progress)
    strokes.meta["style"] = annotations.meta.get("style") or "default"
    out.add(args.output, encode_png(image))
    if args.strokes:
        out.add(args.strokes, strokes.to_json().encode())
    if args.svg:  # the exports' modules are loaded only when asked for (the SVG's XML escaping takes 0.04 s)
        from kbpaint.renderer.svg import to_svg

        out.add(args.svg, to_svg(strokes, size).encode())
    if args.xml:
        from kbpaint.renderer.xml_export import to_xml

        out.add(args.xml, to_xml(strokes).encode())
    if args.timelapse:
        from kbpaint.renderer.timelapse import timelapse

        files, n = timelapse(strokes, args.timelapse)
        if args.timelapse.suffix.lower() != ".gif":
            out.folder(args.timelapse)
        for path, data in files:
            out.add(path, data)
        print(f"  time-lapse: {n} frames to {args.timelapse}", file=sys.stderr)
    out.commit()
    print(f"{args.output}: {len(strokes.strokes):,} strokes in {strokes.meta['layers']} layers, "
          f"{size}px long side")
    return 0


def rerender(args) -> int:
    from kbpaint.engine.files import Outputs, read_text
    from kbpaint.renderer.model import StrokeList
    from kbpaint.renderer.raster import encode_png, render

    with Outputs(_inputs(args)) as out:
        out.check(args.output, "-o", suffix=".png")
        path = args.strokes_file
        strokes = StrokeList.from_json(read_text(path, "stroke list"), str(path))
        size = _size(args, max(strokes.width, strokes.height))
        if args.engine == "mypaint":
            from kbpaint.renderer.mypaint import PRESETS_FILE, Presets, render_mypaint

            out.add(args.output, encode_png(render_mypaint(strokes, size, Presets.read(args.presets or PRESETS_FILE))))
        else:
            if args.presets:
                raise KbpaintError("--presets: only with --engine mypaint")
            out.add(args.output, encode_png(render(strokes, size)))
        out.commit()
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
    p.add_argument("--size", type=whole(64, 16384), metavar="PX",
                   help="long side of the painting, 64..16384 (default: the working size)")
    p.add_argument("--seed", type=whole(0, 2**63 - 1), default=0, help="the same inputs and seed give the same painting")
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
    p.add_argument("--watch", action="store_true",
                   help="repaint -o whenever a knowledge or style file changes, perception done once "
                        "(pip install 'kbpaint[watch]'; Ctrl-C to stop)")
    add_workers_option(p)
    add_knowledge_options(p)
    p.set_defaults(func=paint)
    r = sub.add_parser("render", help="render a stroke list at any size")
    r.add_argument("strokes_file", type=Path, metavar="STROKES.json")
    r.add_argument("-o", "--output", type=Path, required=True, metavar="PICTURE.png")
    r.add_argument("--size", type=whole(64, 16384), metavar="PX",
                   help="long side in pixels, 64..16384 (default: the stroke list's)")
    r.add_argument("--engine", choices=["skia", "mypaint"], default="skia",
                   help="skia (kbpaint's own marks, default) or mypaint: replay the strokes through libmypaint's "
                        "natural-media brushes (apt-get install libmypaint-1.5-1 mypaint-brushes)")
    r.add_argument("--presets", type=Path, metavar="TABLE.json",
                   help="with --engine mypaint: brush type -> MyPaint preset table (default: the shipped one)")
    r.set_defaults(func=rerender)
