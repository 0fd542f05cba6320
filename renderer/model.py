"""The stroke list: the renderer's data model, and its JSON form.

Coordinates are resolution independent: x and y are fractions of the canvas's long side
(so x runs to 1 on a landscape canvas and y to 1 on a portrait one); widths likewise.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np

from kbpaint.engine.errors import KbpaintError

FORMAT, VERSION = "kbpaint-strokes", 5


@dataclass
class Stroke:
    id: int
    layer: int                    # 0 = the largest brush
    order: int                    # painting time: strokes are laid in this order
    brush: str                    # 'flat', 'filbert', 'round' or 'highlight'
    nodes: np.ndarray             # (n, 2) x, y, fractions of the long side
    widths: np.ndarray            # (n,) full width at each node, fraction of the long side
    pressure: np.ndarray          # (n,) 0..1
    colour: tuple[float, float, float]   # sRGB 0..1
    palette_index: int            # nearest colour of the plan's overall palette
    opacity: float
    rules: list[str] = field(default_factory=list)  # rules that drove its size, colour and edges
    softness: float = 0.0         # its outline melted by this many half-widths (a lost edge), 0 crisp
    dryness: float = 0.0          # share of its paint gone by its end (a dry, broken lift-off), 0 loaded
    texture: float = 1.0          # how strongly its bristle marks show, 0 none (a calm, receding passage)
    pickup: float = 0.0           # share of its colour the wet paint it drags along makes up, 0 its own colour

    def __post_init__(self):
        # held at the precision of the JSON form, so a saved stroke list renders the same pixels
        self.nodes = np.round(np.asarray(self.nodes, np.float64).reshape(-1, 2), 5)
        self.widths = np.round(np.asarray(self.widths, np.float64), 5)
        self.pressure = np.round(np.asarray(self.pressure, np.float64), 3)
        self.colour = tuple(round(float(c), 4) for c in self.colour)
        self.opacity = round(float(self.opacity), 3)
        self.softness = round(float(self.softness), 3)
        self.dryness = round(float(self.dryness), 3)
        self.texture = round(float(self.texture), 3)
        self.pickup = round(float(self.pickup), 3)


@dataclass
class StrokeList:
    width: int                    # canvas of the working copy, pixels (its aspect ratio matters)
    height: int
    ground: tuple[float, float, float]
    strokes: list[Stroke]
    meta: dict = field(default_factory=dict)
    paint: dict = field(default_factory=dict)   # the rasteriser's marks: texture.* parameters (renderer/brush.py)

    def __repr__(self) -> str:
        return f"<StrokeList {self.width}x{self.height}: {len(self.strokes):,} strokes, meta {self.meta}>"

    @property
    def aspect(self) -> tuple[float, float]:
        """Canvas extent in long-side units: (1, h/w) or (w/h, 1)."""
        long = max(self.width, self.height)
        return self.width / long, self.height / long

    def to_json(self) -> str:
        def stroke(s: Stroke) -> dict:
            return {"id": s.id, "layer": s.layer, "order": s.order, "brush": s.brush,
                    "nodes": s.nodes.tolist(), "widths": s.widths.tolist(), "pressure": s.pressure.tolist(),
                    "colour": list(s.colour), "palette_index": s.palette_index, "opacity": s.opacity,
                    "softness": s.softness, "dryness": s.dryness, "texture": s.texture, "pickup": s.pickup,
                    "rules": s.rules}

        doc = {"format": FORMAT, "version": VERSION, "canvas": {"width": self.width, "height": self.height,
                                                                  "ground": [round(c, 4) for c in self.ground]},
               "paint": self.paint, "meta": self.meta, "strokes": [stroke(s) for s in self.strokes]}
        return json.dumps(doc, separators=(",", ":"))

    @classmethod
    def from_json(cls, text: str, source: str = "stroke list") -> "StrokeList":
        """A stroke list from its JSON form, checked against :func:`schema` and its limits
        first: any problem is a :class:`KbpaintError` naming its JSON path."""
        def constant(name):
            raise ValueError(f"{name} is not a number JSON allows")

        try:
            doc = json.loads(text, parse_constant=constant)
        except json.JSONDecodeError as exc:
            raise KbpaintError(f"{source}:{exc.lineno}:{exc.colno}: not valid JSON ({exc.msg})") from None
        except (ValueError, RecursionError) as exc:
            raise KbpaintError(f"{source}: not a usable JSON document ({exc})") from None
        if not isinstance(doc, dict) or doc.get("format") != FORMAT:
            raise KbpaintError(f"{source}: not a kbpaint stroke list (its 'format' is not '{FORMAT}')")
        if doc.get("version") != VERSION:
            raise KbpaintError(f"{source}: stroke list version {doc.get('version')} is not supported "
                               f"(this kbpaint reads version {VERSION})")
        problem = check(doc)
        if problem:
            raise KbpaintError(f"{source}: {problem}", hint="'kbpaint strokes schema' prints the format")
        try:
            c = doc["canvas"]
            strokes = [Stroke(int(s["id"]), int(s["layer"]), int(s["order"]), str(s["brush"]),
                              np.asarray(s["nodes"], float).reshape(-1, 2), np.asarray(s["widths"], float),
                              np.asarray(s["pressure"], float), tuple(float(v) for v in s["colour"]),
                              int(s["palette_index"]), float(s["opacity"]), list(s.get("rules", [])),
                              float(s["softness"]), float(s["dryness"]), float(s["texture"]), float(s["pickup"]))
                       for s in doc["strokes"]]
            return cls(int(c["width"]), int(c["height"]), tuple(float(v) for v in c["ground"]), strokes,
                       dict(doc.get("meta", {})), {k: float(v) for k, v in doc["paint"].items()})
        except (KeyError, TypeError, ValueError) as exc:
            raise KbpaintError(f"{source}: malformed stroke list ({type(exc).__name__}: {exc})") from None


def schema() -> dict:
    """The stroke list's JSON Schema (``renderer/strokes.schema.json``, shipped)."""
    from importlib import resources

    return json.loads(resources.files("kbpaint.renderer").joinpath("strokes.schema.json").read_text("utf-8"))


def check(doc: dict) -> str | None:
    """The first way ``doc`` breaks the stroke list's schema or its limits, as 'at PATH: what',
    or None. Faster than a general JSON Schema validator on a million numbers: the schema's
    structure and ranges are checked per field, the arrays as numpy arrays."""
    s = schema()
    defs = s["$defs"]

    def number(path, v, lo=None, hi=None, integer=False):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or (integer and not isinstance(v, int)):
            return f"at {path}: expected {'a whole number' if integer else 'a number'}, got {type(v).__name__}"
        if (lo is not None and v < lo) or (hi is not None and v > hi):
            return f"at {path}: {v} lies outside [{lo}, {hi}]"
        return None

    def keys(path, obj, spec):
        if not isinstance(obj, dict):
            return f"at {path}: expected an object"
        missing = [k for k in spec.get("required", []) if k not in obj]
        extra = [k for k in obj if k not in spec["properties"]] if spec.get("additionalProperties") is False else []
        if missing:
            return f"at {path}: missing {', '.join(missing)}"
        if extra:
            return f"at {path}: unknown field {extra[0]!r}"
        return None

    def limits(spec):
        return spec.get("minimum"), spec.get("maximum")

    top = s["properties"]
    err = keys("$", doc, s)
    if err:
        return err
    canvas = doc["canvas"]
    err = keys("$.canvas", canvas, top["canvas"])
    for name in ("width", "height"):
        err = err or number(f"$.canvas.{name}", canvas.get(name), *limits(top["canvas"]["properties"][name]), integer=True)
    err = err or _array("$.canvas.ground", canvas["ground"], (3,), 0, 1)
    err = err or keys("$.paint", doc["paint"], top["paint"])
    for name, spec in top["paint"]["properties"].items():
        err = err or number(f"$.paint.{name}", doc["paint"][name], *limits(spec))
    if err:
        return err
    if not isinstance(doc["meta"], dict):
        return "at $.meta: expected an object"
    strokes = doc["strokes"]
    if not isinstance(strokes, list):
        return "at $.strokes: expected an array"
    if len(strokes) > top["strokes"]["maxItems"]:
        return f"at $.strokes: {len(strokes):,} strokes, more than the {top['strokes']['maxItems']:,} allowed"
    st = defs["stroke"]["properties"]
    max_nodes = st["nodes"]["maxItems"]
    for i, one in enumerate(strokes):
        p = f"$.strokes[{i}]"
        err = keys(p, one, defs["stroke"])
        for name in ("id", "layer", "order", "palette_index"):
            err = err or number(f"{p}.{name}", one.get(name), *limits(st[name]), integer=True)
        for name in ("opacity", "dryness", "texture", "pickup"):
            err = err or number(f"{p}.{name}", one.get(name), 0, 1)
        err = err or number(f"{p}.softness", one.get("softness"), *limits(st["softness"]))
        if not err and one["brush"] not in st["brush"]["enum"]:
            err = f"at {p}.brush: {one['brush']!r} is not one of {', '.join(st['brush']['enum'])}"
        if err:
            return err
        nodes = one["nodes"]
        if not isinstance(nodes, list) or not 2 <= len(nodes) <= max_nodes:
            return f"at {p}.nodes: expected 2 to {max_nodes:,} nodes"
        n = len(nodes)
        err = (_array(f"{p}.nodes", nodes, (n, 2), -1, 2) or _array(f"{p}.widths", one["widths"], (n,), 0, 1)
               or _array(f"{p}.pressure", one["pressure"], (n,), 0, 1) or _array(f"{p}.colour", one["colour"], (3,), 0, 1))
        if err:
            return err
        rules = one["rules"]
        if not isinstance(rules, list) or len(rules) > st["rules"]["maxItems"] or not all(
                isinstance(r, str) and len(r) <= st["rules"]["items"]["maxLength"] for r in rules):
            return f"at {p}.rules: expected at most {st['rules']['maxItems']} rule ids"
    return None


def _array(path: str, value, shape: tuple, lo: float, hi: float) -> str | None:
    """``value`` as a finite numeric array of ``shape`` within [lo, hi], else the problem."""
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        return f"at {path}: expected numbers"
    if a.shape != shape:
        want = " x ".join(map(str, shape))
        return f"at {path}: expected {want} numbers, got shape {' x '.join(map(str, a.shape)) or 'a scalar'}"
    if not np.isfinite(a).all():
        return f"at {path}: numbers must be finite"
    if a.size and (a.min() < lo or a.max() > hi):
        bad = a[(a < lo) | (a > hi)].ravel()[0]
        return f"at {path}: {bad:g} lies outside [{lo}, {hi}]"
    return None
