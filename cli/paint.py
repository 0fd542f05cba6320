"""``kbpaint paint`` (photo -> painting) and ``kbpaint render`` (stroke list -> picture)."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from kbpaint.engine import KbpaintError, load_knowledge
from kbpaint.engine.files import write_atomic
from kbpaint.engine.painted import annotate
from kbpaint.engine.perception.plan import palette_rgb
from kbpaint.engine.perception.tone import MASS_NAMES
from kbpaint.renderer.model import StrokeList
from kbpaint.renderer.planner import BrushPlan, dominant_rules, plan_strokes
from kbpaint.renderer.raster import encode_png, render
from kbpaint.renderer.svg import to_svg
from kbpaint.renderer.timelapse import write_timelapse
from kbpaint.renderer.xml_export import to_xml

from .options import add_knowledge_options, knowledge_paths
from .perceive import add_photo_options, perceive


def _colour(text: str) -> tuple[float, float, float]:
    """``#rrggbb`` as sRGB 0..1, for ``--ground``."""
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


def paint(args) -> int:
    _check_output(args.output, ".png", "-o")
    if args.strokes:
        _check_output(args.strokes, ".json", "--strokes")
    if args.svg:
        _check_output(args.svg, ".svg", "--svg")
    if args.xml:
        _check_output(args.xml, ".xml", "--xml")
    if args.timelapse and args.timelapse.suffix.lower() not in (".gif", "") and not args.timelapse.is_dir():
        raise KbpaintError(f"--timelapse {args.timelapse}: give a .gif file or a folder")
    kb = load_knowledge(knowledge_paths(args), style=args.style, params=dict(args.set))
    analysis = perceive(args)
    result = kb.infer(analysis.percepts)
    annotations, dominance = annotate(result.outputs, analysis.percepts, analysis.plan, kb.parameters)
    if dominance:
        print(f"  {dominance.describe()}", file=sys.stderr)
    concludes = {r.id: {c.variable.text for c in r.consequents} for r in kb.rules}
    drivers = dominant_rules(result.firing, concludes, ["detail", "edge_hardness", "temperature", "chroma_scale",
                                                        "stroke_length"])
    palette = palette_rgb(analysis.plan, "overall")
    mass_palettes = {m: palette_rgb(analysis.plan, name) for m, name in enumerate(MASS_NAMES)}

    def progress(layer, layers, count):
        print(f"  layer {layer + 1}/{layers}: {count:,} strokes", file=sys.stderr)

    brushes = BrushPlan(follow_planes=not args.no_planes, ground=args.ground or BrushPlan.ground)
    strokes = plan_strokes(analysis.rgb, analysis.percepts, annotations, seed=args.seed, plan=brushes,
                           palette=palette, mass_palettes=mass_palettes, drivers=drivers, progress=progress)
    strokes.meta["style"] = args.style or "default"
    size = _size(args, max(analysis.rgb.shape[:2]))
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
                                   "defaults unless told otherwise.")
    add_photo_options(p)
    p.add_argument("-o", "--output", type=Path, required=True, metavar="PAINTING.png")
    p.add_argument("--size", type=int, metavar="PX", help="long side of the painting (default: the working size)")
    p.add_argument("--seed", type=int, default=0, help="the same inputs and seed give the same painting")
    p.add_argument("--no-planes", action="store_true",
                   help="strokes follow the image structure on the face too, not its planes (for comparison)")
    p.add_argument("--ground", type=_colour, metavar="#RRGGBB",
                   help="colour of the canvas ground showing between strokes (default: a warm off-white, #ede6d6)")
    p.add_argument("--strokes", type=Path, metavar="FILE.json", help="also write the stroke list")
    p.add_argument("--svg", type=Path, metavar="FILE.svg", help="also write the strokes as SVG")
    p.add_argument("--xml", type=Path, metavar="FILE.xml", help="also write the stroke list as XML")
    p.add_argument("--timelapse", type=Path, metavar="FILE.gif|DIR",
                   help="also write the painting as it grows: an animated GIF, or PNG frames in a folder")
    add_knowledge_options(p)
    p.set_defaults(func=paint)
    r = sub.add_parser("render", help="render a stroke list at any size")
    r.add_argument("strokes_file", type=Path, metavar="STROKES.json")
    r.add_argument("-o", "--output", type=Path, required=True, metavar="PICTURE.png")
    r.add_argument("--size", type=int, metavar="PX", help="long side in pixels (default: the stroke list's)")
    r.set_defaults(func=rerender)
