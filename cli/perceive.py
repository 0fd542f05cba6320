"""Options and wiring shared by the commands that start from a photograph."""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from kbpaint.engine import KbpaintError
from kbpaint.engine.perception import coi as coi_mod
from kbpaint.engine.perception.analysis import Analysis, Options, analyze
from kbpaint.engine.perception.objects import read_object_map
from kbpaint.engine.perception.photo import Photo, crop, distort, fuse_bracket, read_photo
from kbpaint.engine.perception.plan import read_plan


def add_photo_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("photo", nargs="?", type=Path, metavar="PHOTO", help="portrait photograph (JPEG, PNG or TIFF)")
    g = p.add_argument_group("perception")
    g.add_argument("--demo", action="store_true", help="use scikit-image's astronaut portrait as the photo")
    g.add_argument("--bracket", nargs="+", type=Path, metavar="EXPOSURE",
                   help="two or more bracketed exposures to fuse instead of PHOTO")
    g.add_argument("--objects", type=Path, metavar="MAP.png",
                   help="hand-made object map (grey = 40 x class: 0 background, 40 skin, 80 hair, 120 clothes, "
                        "160 eyes, 200 lips)")
    g.add_argument("--coi", default="auto", metavar="X,Y|eyes|mouth|auto|MATTE.png",
                   help="centre of interest: a point (fractions 0..1 or photo pixels), a matte, or automatic")
    g.add_argument("--face", type=int, default=0, metavar="N", help="which face, largest first (default 0)")
    g.add_argument("--faces", choices=["auto", "opencv", "mesh"], default="auto",
                   help="face backend: OpenCV's Haar cascades, mediapipe's face mesh (pip install 'kbpaint[mesh]'), "
                        "or auto: the mesh when installed (default)")
    g.add_argument("--plan", type=Path, metavar="PLAN.yaml", help="an edited plan from 'kbpaint analyze'")
    g.add_argument("--crop", type=_fractions(4), metavar="L,T,R,B",
                   help="pre-crop to this box, as fractions 0..1 of the photo (left, top, right, bottom)")
    g.add_argument("--distort", type=_fractions(3), metavar="SX,SY,SHEAR",
                   help="small pre-distortion: horizontal and vertical scale and horizontal shear, e.g. 1,1.05,0")
    g.add_argument("--long-side", type=int, default=1024, metavar="PX", help="working resolution (default 1024)")
    g.add_argument("--mass-size", type=float, default=0.03, metavar="F",
                   help="squint: mass size as a fraction of the long side (default 0.03)")
    g.add_argument("--clumping", type=float, default=0.3, metavar="S",
                   help="value-clumping correction strength 0..1 (default 0.3)")
    g.add_argument("--detail-side", choices=["darks", "lights"], default="darks",
                   help="recover detail in the darks or the lights (never both)")


def perceive(args) -> Analysis:
    if sum(map(bool, (args.bracket, args.photo, args.demo))) > 1:
        raise KbpaintError("give one of PHOTO, --bracket or --demo")
    if not (args.bracket or args.photo or args.demo):
        raise KbpaintError("no photo given", hint="kbpaint analyze PHOTO -o DIR (or --demo)")
    if not 128 <= args.long_side <= 8192:
        raise KbpaintError(f"--long-side {args.long_side} must lie in 128..8192")
    if not 0.002 <= args.mass_size <= 0.2:
        raise KbpaintError(f"--mass-size {args.mass_size} must lie in 0.002..0.2")
    if not 0 <= args.clumping <= 1:
        raise KbpaintError(f"--clumping {args.clumping} must lie in 0..1")
    if args.demo:
        from skimage import data

        photo = Photo(data.astronaut().astype("float32") / 255, "astronaut (scikit-image)", 8, False, False, False)
    elif args.bracket:
        photo = fuse_bracket([read_photo(p) for p in args.bracket])
    else:
        photo = read_photo(args.photo)
    if args.crop:
        photo.rgb = crop(photo.rgb, args.crop)
    if args.distort:
        sx, sy, sh = args.distort
        photo.rgb = distort(photo.rgb, scale_x=sx, scale_y=sy, shear=sh)
    full = photo.rgb.shape[:2]
    objs = read_object_map(args.objects, full) if args.objects else None
    opts = Options(long_side=args.long_side, mass_size=args.mass_size, clumping=args.clumping,
                   detail_side=args.detail_side, face_index=args.face, faces=args.faces)
    scale = min(1.0, args.long_side / max(full))
    coi = _coi(args.coi, full, scale)
    overrides = read_plan(args.plan) if args.plan else None
    return analyze(photo, options=opts, object_map=objs, coi=coi, overrides=overrides, progress=_progress)


def _fractions(n: int):
    def parse(text: str) -> tuple[float, ...]:
        try:
            values = tuple(float(v) for v in text.split(","))
        except ValueError:
            values = ()
        if len(values) != n:
            raise argparse.ArgumentTypeError(f"expected {n} numbers separated by commas, got '{text}'")
        return values
    return parse


def _coi(spec: str, full, scale):
    if spec in ("auto", "eyes", "mouth"):
        return spec
    if spec.lower().endswith(".png"):
        return lambda shape: coi_mod.from_matte(spec, full, shape)
    point = coi_mod.parse_point(spec, full)
    if point is None:
        raise KbpaintError(f"--coi {spec!r}: expected X,Y, eyes, mouth, auto or a matte .png")
    return lambda shape: coi_mod.from_point((point[0] * scale, point[1] * scale), shape)


def _progress(step: str, seconds: float) -> None:
    if seconds >= 0.5:
        print(f"  {step}: {seconds:.1f} s", file=sys.stderr)
