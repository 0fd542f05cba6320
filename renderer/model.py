"""The stroke list: the renderer's data model, and its JSON form.

Coordinates are resolution independent: x and y are fractions of the canvas's long side
(so x runs to 1 on a landscape canvas and y to 1 on a portrait one); widths likewise.
"""
from __future__ import annotations

import json
from dataclasses import dataclass, field

import numpy as np

from kbpaint.engine.errors import KbpaintError

FORMAT, VERSION = "kbpaint-strokes", 1


@dataclass
class Stroke:
    id: int
    layer: int                    # 0 = the largest brush
    order: int                    # painting time: strokes are laid in this order
    brush: str                    # 'flat', 'round' or 'highlight'
    nodes: np.ndarray             # (n, 2) x, y, fractions of the long side
    widths: np.ndarray            # (n,) full width at each node, fraction of the long side
    pressure: np.ndarray          # (n,) 0..1
    colour: tuple[float, float, float]   # sRGB 0..1
    palette_index: int            # nearest colour of the plan's overall palette
    opacity: float
    rules: list[str] = field(default_factory=list)  # rules that drove its size, colour and edges

    def __post_init__(self):
        # held at the precision of the JSON form, so a saved stroke list renders the same pixels
        self.nodes = np.round(np.asarray(self.nodes, np.float64).reshape(-1, 2), 5)
        self.widths = np.round(np.asarray(self.widths, np.float64), 5)
        self.pressure = np.round(np.asarray(self.pressure, np.float64), 3)
        self.colour = tuple(round(float(c), 4) for c in self.colour)
        self.opacity = round(float(self.opacity), 3)


@dataclass
class StrokeList:
    width: int                    # canvas of the working copy, pixels (its aspect ratio matters)
    height: int
    ground: tuple[float, float, float]
    strokes: list[Stroke]
    meta: dict = field(default_factory=dict)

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
                    "rules": s.rules}

        doc = {"format": FORMAT, "version": VERSION, "canvas": {"width": self.width, "height": self.height,
                                                                  "ground": [round(c, 4) for c in self.ground]},
               "meta": self.meta, "strokes": [stroke(s) for s in self.strokes]}
        return json.dumps(doc, separators=(",", ":"))

    @classmethod
    def from_json(cls, text: str, source: str = "stroke list") -> "StrokeList":
        try:
            doc = json.loads(text)
        except json.JSONDecodeError as exc:
            raise KbpaintError(f"{source}:{exc.lineno}:{exc.colno}: not valid JSON ({exc.msg})") from None
        if not isinstance(doc, dict) or doc.get("format") != FORMAT:
            raise KbpaintError(f"{source}: not a kbpaint stroke list (its 'format' is not '{FORMAT}')")
        if doc.get("version") != VERSION:
            raise KbpaintError(f"{source}: stroke list version {doc.get('version')} is not supported "
                               f"(this kbpaint reads version {VERSION})")
        try:
            c = doc["canvas"]
            strokes = [Stroke(int(s["id"]), int(s["layer"]), int(s["order"]), str(s["brush"]),
                              np.asarray(s["nodes"], float).reshape(-1, 2), np.asarray(s["widths"], float),
                              np.asarray(s["pressure"], float), tuple(float(v) for v in s["colour"]),
                              int(s["palette_index"]), float(s["opacity"]), list(s.get("rules", [])))
                       for s in doc["strokes"]]
            return cls(int(c["width"]), int(c["height"]), tuple(float(v) for v in c["ground"]), strokes,
                       dict(doc.get("meta", {})))
        except (KeyError, TypeError, ValueError) as exc:
            raise KbpaintError(f"{source}: malformed stroke list ({type(exc).__name__}: {exc})") from None
