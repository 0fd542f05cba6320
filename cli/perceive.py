"""Options and wiring shared by the commands that start from a photograph."""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Callable

from kbpaint.engine.errors import KbpaintError

from .options import fraction, refuse, whole

LONG_SIDE = 1024
#: The photo options, dest -> flag: refused where a saved stage replaces perception.
PHOTO_OPTIONS = {"photo": "PHOTO", "demo": "--demo", "bracket": "--bracket", "objects": "--objects", "coi": "--coi",
                 "face": "--face", "faces": "--faces", "plan": "--plan", "crop": "--crop", "distort": "--distort",
                 "long_side": "--long-side", "mass_size": "--mass-size", "clumping": "--clumping",
                 "detail_side": "--detail-side"}


def add_photo_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("photo", nargs="?", type=Path, metavar="PHOTO", help="portrait photograph (JPEG, PNG or TIFF)")
    g = p.add_argument_group("perception")
    g.add_argument("--demo", action="store_true", help="use scikit-image's astronaut portrait as the photo")
    g.add_argument("--bracket", nargs="+", type=Path, metavar="EXPOSURE",
                   help="two or more bracketed exposures to fuse instead of PHOTO")
    g.add_argument("--objects", type=Path, metavar="MAP.png",
                   help="hand-made object map (grey = 40 x class: 0 background, 40 skin, 80 hair, 120 clothes, "
                        "160 eyes, 200 lips)")
    g.add_argument("--coi", metavar="X,Y|eyes|mouth|auto|MATTE.png",
                   help="centre of interest: a point (fractions 0..1 or photo pixels), a matte, or automatic (default)")
    g.add_argument("--face", type=whole(0, 99), metavar="N", help="which face, largest first (default 0)")
    g.add_argument("--faces", choices=["auto", "opencv", "mesh"],
                   help="face backend: OpenCV's Haar cascades, mediapipe's face mesh (pip install 'kbpaint[mesh]'), "
                        "or auto: the mesh when installed (default)")
    g.add_argument("--plan", type=Path, metavar="PLAN.yaml", help="an edited plan from 'kbpaint analyze'")
    g.add_argument("--crop", type=_fractions(4), metavar="L,T,R,B",
                   help="pre-crop to this box, as fractions 0..1 of the photo (left, top, right, bottom)")
    g.add_argument("--distort", type=_fractions(3), metavar="SX,SY,SHEAR",
                   help="small pre-distortion: horizontal and vertical scale and horizontal shear, e.g. 1,1.05,0")
    g.add_argument("--long-side", type=whole(128, 8192), metavar="PX",
                   help=f"working resolution, 128..8192 (default {LONG_SIDE})")
    g.add_argument("--mass-size", type=float, metavar="F",
                   help="squint: mass size as a fraction of the long side (the parameter perception.mass_size)")
    g.add_argument("--clumping", type=fraction, metavar="S",
                   help="value-clumping correction strength 0..1 (the parameter perception.clumping)")
    g.add_argument("--detail-side", type=lambda t: _side(t), metavar="{darks,lights}",
                   help="recover detail in the darks or the lights, never both (perception.detail_in_lights)")


def _side(text: str) -> float:
    if text not in ("darks", "lights"):
        raise argparse.ArgumentTypeError(f"expected darks or lights, got '{text}'")
    return 1.0 if text == "lights" else 0.0


def refuse_photo_options(args, reason: str) -> None:
    refuse(args, PHOTO_OPTIONS, reason)
    perception = [name for name, _ in getattr(args, "set", []) if name.startswith("perception.")]
    if perception:
        raise KbpaintError(f"--set {', '.join(perception)}: {reason}")


#: Why the photo options are refused beside ``--percepts``.
SAVED = "perception already ran: these do not apply to saved percepts (--percepts)"


def add_percepts_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--percepts", type=Path, metavar="DIR|FILE.npz",
                   help="a percepts bundle ('kbpaint analyze -o DIR': the folder or its percepts.npz) instead of a photo")


def analysis_for(args, parameters: dict[str, float] | Callable[[], dict[str, float]], workers: int):
    """The photo's :class:`Analysis`: read from ``--percepts`` (the photo options refused), or perceived."""
    if args.percepts:
        from kbpaint.engine.perception.analysis import Analysis

        from .options import stage_file

        refuse_photo_options(args, SAVED)
        return Analysis.load(stage_file(args.percepts, "percepts.npz"))
    return perceive(args, parameters, workers)


def perceive(args, parameters: dict[str, float] | Callable[[], dict[str, float]], workers: int):
    """Perception of the photo the options name, with the knowledge's ``perception.*``
    parameters (or a function giving them, called when perception needs them: see
    :func:`~kbpaint.engine.perception.analysis.analyze`)."""
    import cv2

    from kbpaint.engine.perception import coi as coi_mod
    from kbpaint.engine.perception.analysis import Options, analyze
    from kbpaint.engine.perception.objects import read_object_map
    from kbpaint.engine.perception.photo import (crop, cropped_size, distort, file_size, fuse_bracket,
                                                 photo_from_array, read_photo)
    from kbpaint.engine.perception.plan import read_plan
    from kbpaint.engine.perception.settings import Perception

    if sum(map(bool, (args.bracket, args.photo, args.demo))) > 1:
        raise KbpaintError("give one of PHOTO, --bracket or --demo")
    if not (args.bracket or args.photo or args.demo):
        raise KbpaintError("no photo given", hint="kbpaint analyze PHOTO -o DIR (or --demo)")
    long_side = LONG_SIDE if args.long_side is None else args.long_side
    cv2.setNumThreads(workers)
    cv2.utils.logging.setLogLevel(cv2.utils.logging.LOG_LEVEL_ERROR)  # its warnings are not the user's errors
    if args.demo:
        from skimage import data

        photo = photo_from_array(data.astronaut(), "astronaut (scikit-image)")
    elif args.bracket:
        photo = fuse_bracket([read_photo(p) for p in args.bracket])
    else:  # decoded no larger than the working copy needs (a crop: its share of the photo at that size)
        share = min(args.crop[2] - args.crop[0], args.crop[3] - args.crop[1]) if args.crop else 1.0
        photo = read_photo(args.photo, long_side=math.ceil(long_side / share) if share > 0 else None)
    full = file_size(photo)  # what pixel positions given by the user refer to
    if args.crop:
        photo.rgb = crop(photo.rgb, args.crop)
        full = cropped_size(full, args.crop)
    if args.distort:
        sx, sy, sh = args.distort
        photo.rgb = distort(photo.rgb, scale_x=sx, scale_y=sy, shear=sh)
    objs = read_object_map(args.objects, full) if args.objects else None
    opts = Options(long_side=long_side, face_index=args.face or 0, faces=args.faces or "auto")
    scale = min(1.0, long_side / max(full))
    coi = _coi(args.coi or "auto", full, scale, coi_mod)
    overrides = read_plan(args.plan) if args.plan else None
    settings = ((lambda: Perception.from_parameters(parameters())) if callable(parameters)
                else Perception.from_parameters(parameters))
    analysis = analyze(photo, options=opts, settings=settings, object_map=objs, coi=coi,
                       overrides=overrides, progress=_progress)
    for note in analysis.notes:  # e.g. no face found, and where the centre of interest came from
        print(f"  note: {note}", file=sys.stderr)
    return analysis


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


def _coi(spec: str, full, scale, coi_mod):
    if spec in ("auto", "eyes", "mouth"):
        return spec
    if spec.lower().endswith(".png"):
        return lambda shape, falloff: coi_mod.from_matte(spec, full, shape, falloff=falloff)
    point = coi_mod.parse_point(spec, full)
    if point is None:
        raise KbpaintError(f"--coi {spec!r}: expected X,Y, eyes, mouth, auto or a matte .png")
    return lambda shape, falloff: coi_mod.from_point((point[0] * scale, point[1] * scale), shape, falloff=falloff)


def _progress(step: str, seconds: float) -> None:
    if seconds >= 0.5:
        print(f"  {step}: {seconds:.1f} s", file=sys.stderr)
