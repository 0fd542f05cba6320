"""Replaying a stroke list through libmypaint, MyPaint's natural-media brush engine.

Each stroke becomes one MyPaint stroke of a preset (a ``.myb`` file of the
``mypaint-brushes`` package) chosen by the stroke's brush type from :data:`PRESETS_FILE`
(an editable table), with the stroke's colour, width and opacity set on it and its nodes
given as (x, y, pressure) events on a fixed tiled surface. The surface is read back tile
by tile (64×64, RGBA 16-bit premultiplied, 1 = 2¹⁵) and laid over the stroke list's
ground. The brush's random numbers start from the same seed for every stroke list, so a
replay is deterministic.

The library is loaded through ctypes (Debian: ``libmypaint-1.5-1``; presets:
``mypaint-brushes``); ``KBPAINT_LIBMYPAINT`` names another build of it.
"""
from __future__ import annotations

import colorsys
import ctypes
import ctypes.util
import json
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from kbpaint.engine.errors import KbpaintError

from .geometry import arc_lengths, resample
from .model import StrokeList

LIBRARY_NAMES = ("libmypaint-1.5.so.1", "libmypaint.so.0", "libmypaint")
PRESET_DIRS = (Path("/usr/share/mypaint-data/1.0/brushes"), Path("/usr/share/mypaint-data/2.0/brushes"),
               Path("/usr/local/share/mypaint-data/1.0/brushes"))
PRESETS_FILE = Path(__file__).with_name("mypaint_presets.json")
INSTALL = "apt-get install libmypaint-1.5-1 mypaint-brushes (Debian), or set KBPAINT_LIBMYPAINT to the library"
TILE = 64
FIX15 = 1 << 15


class _TileRequest(ctypes.Structure):
    _fields_ = [("tx", ctypes.c_int), ("ty", ctypes.c_int), ("readonly", ctypes.c_int),
                ("buffer", ctypes.POINTER(ctypes.c_uint16)), ("context", ctypes.c_void_p),
                ("thread_id", ctypes.c_int), ("mipmap_level", ctypes.c_int)]


class _Rectangle(ctypes.Structure):
    _fields_ = [("x", ctypes.c_int), ("y", ctypes.c_int), ("width", ctypes.c_int), ("height", ctypes.c_int)]


def library():
    """libmypaint through ctypes, its functions typed; a clear error when it is not installed."""
    names = [os.environ["KBPAINT_LIBMYPAINT"]] if os.environ.get("KBPAINT_LIBMYPAINT") else \
        [*LIBRARY_NAMES, ctypes.util.find_library("mypaint-1.5") or ""]
    for name in names:
        if not name:
            continue
        try:
            lib = ctypes.CDLL(name)
            break
        except OSError:
            continue
    else:
        raise KbpaintError(f"--engine mypaint needs libmypaint, which is not installed (tried {', '.join(n for n in names if n)})",
                           hint=INSTALL)
    p, f, i, d = ctypes.c_void_p, ctypes.c_float, ctypes.c_int, ctypes.c_double
    for name, res, args in (
            ("mypaint_brush_new", p, []), ("mypaint_brush_unref", None, [p]),
            ("mypaint_brush_from_string", i, [p, ctypes.c_char_p]), ("mypaint_brush_reset", None, [p]),
            ("mypaint_brush_new_stroke", None, [p]), ("mypaint_brush_set_base_value", None, [p, i, f]),
            ("mypaint_brush_get_base_value", f, [p, i]),
            ("mypaint_brush_stroke_to", i, [p, p, f, f, f, f, f, d]),
            ("mypaint_brush_setting_from_cname", i, [ctypes.c_char_p]),
            ("mypaint_fixed_tiled_surface_new", p, [i, i]),
            ("mypaint_surface_begin_atomic", None, [p]),
            ("mypaint_surface_end_atomic", None, [p, ctypes.POINTER(_Rectangle)]),
            ("mypaint_surface_unref", None, [p]),
            ("mypaint_tile_request_init", None, [ctypes.POINTER(_TileRequest), i, i, i, i]),
            ("mypaint_tiled_surface_tile_request_start", None, [p, ctypes.POINTER(_TileRequest)]),
            ("mypaint_tiled_surface_tile_request_end", None, [p, ctypes.POINTER(_TileRequest)])):
        fn = getattr(lib, name)
        fn.restype, fn.argtypes = res, args
    return lib


@dataclass(frozen=True)
class Brush:
    preset: str                     # a .myb under the presets folder, without the suffix
    settings: dict[str, float]      # base values set over the preset's (MyPaint setting names)


@dataclass(frozen=True)
class Presets:
    """kbpaint brush type -> MyPaint preset and overrides, and the replay's own settings:
    the brush's speed along a stroke (pixels per second at a 1000-px long side; the
    presets' speed-dependent settings read it), the radius against the stroke's
    half-width, how far apart the events along a stroke lie (in radii), and the least
    pressure an event has (a brush that is down touches the canvas)."""

    brushes: dict[str, Brush]
    speed: float
    radius_scale: float
    spacing: float
    pressure_floor: float

    @classmethod
    def read(cls, path: Path = PRESETS_FILE) -> "Presets":
        from kbpaint.engine.files import read_text

        try:
            data = json.loads(read_text(path, "preset table"))
            brushes = {k: Brush(str(v["preset"]), {n: float(x) for n, x in v.get("settings", {}).items()})
                       for k, v in data["brushes"].items()}
            out = cls(brushes, float(data["speed"]), float(data["radius_scale"]), float(data["spacing"]),
                      float(data["pressure_floor"]))
        except (ValueError, KeyError, TypeError, AttributeError) as exc:
            raise KbpaintError(f"{path}: not a preset table ({exc})",
                               hint='{"brushes": {"flat": {"preset": "classic/brush", "settings": {}}, ...}, '
                                    '"speed": 800, "radius_scale": 1, "spacing": 0.5, "pressure_floor": 0.05}') from None
        if not (out.speed > 0 and out.radius_scale > 0 and out.spacing > 0 and 0 <= out.pressure_floor <= 1):
            raise KbpaintError(f"{path}: speed, radius_scale and spacing must be > 0, pressure_floor in 0..1")
        return out


def preset_text(name: str) -> str:
    for d in PRESET_DIRS:
        f = d / f"{name}.myb"
        if f.is_file():
            return f.read_text(encoding="utf-8")
    raise KbpaintError(f"MyPaint preset '{name}' not found under {', '.join(str(d) for d in PRESET_DIRS)}",
                       hint=INSTALL)


def render_mypaint(strokes: StrokeList, long_side: int, presets: Presets | None = None) -> np.ndarray:
    """RGBA uint8 image of the stroke list replayed through libmypaint at ``long_side`` px."""
    lib = library()
    presets = presets or Presets.read()
    aw, ah = strokes.aspect
    w, h = max(1, round(aw * long_side)), max(1, round(ah * long_side))
    names = {"color_h", "color_s", "color_v", "radius_logarithmic", "opaque"}
    names |= {n for b in presets.brushes.values() for n in b.settings}
    setting = {n: lib.mypaint_brush_setting_from_cname(n.encode()) for n in names}
    unknown = sorted(n for n, i in setting.items() if i < 0)
    if unknown:
        raise KbpaintError(f"the preset table names MyPaint settings libmypaint does not know: {', '.join(unknown)}")
    surface = lib.mypaint_fixed_tiled_surface_new(w, h)
    brushes = {}
    try:
        for kind, spec in presets.brushes.items():
            b = lib.mypaint_brush_new()
            brushes[kind] = b
            if not lib.mypaint_brush_from_string(b, preset_text(spec.preset).encode()):
                raise KbpaintError(f"MyPaint preset '{spec.preset}' could not be read by libmypaint")
            for n, v in spec.settings.items():
                lib.mypaint_brush_set_base_value(b, setting[n], v)
        scale = long_side / max(aw, ah) if max(aw, ah) else long_side
        lib.mypaint_surface_begin_atomic(surface)
        for s in strokes.strokes:
            b = brushes.get(s.brush) or brushes.get("default")
            if b is None:
                raise KbpaintError(f"no MyPaint preset for brush '{s.brush}' in the preset table",
                                   hint=f"add it to {PRESETS_FILE.name} under 'brushes' (or a 'default')")
            hue, sat, val = colorsys.rgb_to_hsv(*[min(1.0, max(0.0, c)) for c in s.colour])
            radius = max(0.5, float(np.mean(s.widths)) * scale / 2 * presets.radius_scale)
            for key, value in (("color_h", hue), ("color_s", sat), ("color_v", val),
                               ("radius_logarithmic", math.log(radius)), ("opaque", s.opacity)):
                lib.mypaint_brush_set_base_value(b, setting[key], value)
            lib.mypaint_brush_reset(b)
            lib.mypaint_brush_new_stroke(b)
            xs, ys, ps, dts = events(s.nodes * scale, s.pressure, radius * presets.spacing,
                                     presets.speed * long_side / 1000, presets.pressure_floor)
            lib.mypaint_brush_stroke_to(b, surface, xs[0], ys[0], 0.0, 0.0, 0.0, 1.0)   # the brush above the canvas
            for x, y, p, dt in zip(xs, ys, ps, dts):
                lib.mypaint_brush_stroke_to(b, surface, x, y, p, 0.0, 0.0, dt)
            lib.mypaint_brush_stroke_to(b, surface, xs[-1], ys[-1], 0.0, 0.0, 0.0, float(dts[-1]))  # lifted
        roi = _Rectangle()
        lib.mypaint_surface_end_atomic(surface, ctypes.byref(roi))
        paint = _read(lib, surface, w, h)
    finally:
        for b in brushes.values():
            lib.mypaint_brush_unref(b)
        lib.mypaint_surface_unref(surface)
    alpha = paint[..., 3:4]
    ground = np.asarray(strokes.ground, np.float64)
    rgb = paint[..., :3] + (1 - alpha) * ground          # premultiplied paint over the ground
    out = np.empty((h, w, 4), np.uint8)
    out[..., :3] = np.round(np.clip(rgb, 0, 1) * 255)
    out[..., 3] = 255
    return out


def events(nodes: np.ndarray, pressure: np.ndarray, step: float, speed: float, floor: float):
    """A stroke's nodes (pixels) as pointer events at most ``step`` apart, moving at ``speed``
    pixels per second: x, y, pressure (interpolated, at least ``floor``) and the seconds since
    the event before."""
    length = arc_lengths(nodes)[-1]
    count = max(2, int(np.ceil(length / max(step, 0.25))) + 1)
    points, ps = resample(nodes, count, pressure)
    dts = np.full(count, max(length / (count - 1), 1e-3) / speed)
    return points[:, 0], points[:, 1], np.maximum(floor, ps), dts


def _read(lib, surface, w: int, h: int) -> np.ndarray:
    """The surface as premultiplied RGBA floats, (h, w, 4)."""
    out = np.zeros((h, w, 4), np.float64)
    for ty in range(-(-h // TILE)):
        for tx in range(-(-w // TILE)):
            req = _TileRequest()
            lib.mypaint_tile_request_init(ctypes.byref(req), 0, tx, ty, 1)
            lib.mypaint_tiled_surface_tile_request_start(surface, ctypes.byref(req))
            if req.buffer:
                tile = np.ctypeslib.as_array(req.buffer, shape=(TILE, TILE, 4)).astype(np.float64) / FIX15
                y0, x0 = ty * TILE, tx * TILE
                hh, ww = min(TILE, h - y0), min(TILE, w - x0)
                out[y0:y0 + hh, x0:x0 + ww] = tile[:hh, :ww]
            lib.mypaint_tiled_surface_tile_request_end(surface, ctypes.byref(req))
    return out
