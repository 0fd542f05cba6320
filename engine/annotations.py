"""The annotations stage: what the knowledge concluded about every pixel, ready for the renderer.

:func:`annotate` turns a perception :class:`~.perception.analysis.Analysis` and an
:class:`~.fuzzy.knowledge_base.Inference` on its percepts into :class:`Annotations`:
every output of the rules, the image-wide ``painted_value`` (:mod:`.painted`), which
rule dominated each output at each pixel, the plan's palettes, the colour shadows may
borrow, the knowledge's parameter values and the working-size photo with the percepts
the renderer reads. It is the renderer's whole input, saved and read back as an
annotations bundle (one ``.npz``).
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .errors import KbpaintError
from .files import bundle_bytes, load_bundle

BUNDLE, BUNDLE_VERSION = "kbpaint-annotations", 1
#: A soft mask percept (``skin``, ``background``: 0..1) holds a pixel from this value on.
IN_MASK = 0.5
#: Percepts the renderer reads besides the annotations (where strokes go and where they stop).
RENDERER_PERCEPTS = ("orientation", "edge_strength", "plane_orientation", "face_plane", "gross_tone", "background",
                     "feature", "skin", "teeth", "tone_light", "tone_shadow")
#: The plan's palettes: the overall one, then one per gross mass (0 shadow, 1 halftone, 2 light).
PALETTES = ("overall", "shadow", "halftone", "light")


@dataclass
class Annotations:
    rgb: np.ndarray                                 # the working-size photo, float32 sRGB
    values: dict[str, np.ndarray]                   # every annotation (the rules' outputs and painted_value)
    percepts: dict[str, np.ndarray]                 # RENDERER_PERCEPTS that perception provided, and hair (0/1)
    dominant: dict[str, tuple[np.ndarray, list[str]]]  # per output: index map of its dominating rule, rule ids
    palettes: dict[str, list[tuple[float, float, float]]]  # PALETTES, sRGB 0..1
    borrow: tuple[float, float] | None              # CIELAB a*, b* that shadows turning down borrow
    parameters: dict[str, float]                    # the knowledge's resolved parameter values
    meta: dict = field(default_factory=dict)        # style, knowledge files, value plan report, notes, source

    @property
    def shape(self) -> tuple[int, int]:
        return self.rgb.shape[:2]

    def __repr__(self) -> str:
        h, w = self.shape
        return (f"<Annotations {w}x{h}: {len(self.values)} annotations, "
                f"{len(self.parameters)} parameters, style {self.meta.get('style') or 'default'}>")

    def map(self, name: str):
        """One annotation as a :class:`~.files.Picture` (viridis over its range) that a notebook shows."""
        from .files import Picture

        if name not in self.values:
            raise KbpaintError(f"no annotation '{name}'", hint="one of: " + ", ".join(sorted(self.values)))
        v = self.values[name]
        lo, hi = self.meta.get("ranges", {}).get(name, (float(v.min()), float(v.max())))
        return Picture.of_map(v, lo, hi, name)

    def save(self, path) -> None:
        """Write :meth:`bundle` to ``path`` (atomically)."""
        from .files import write_atomic

        write_atomic(path, self.bundle())

    def bundle(self) -> bytes:
        """The annotations bundle: one ``.npz`` of the photo, every annotation, the renderer's
        percepts and the dominant-rule maps, with the rest as JSON in ``__meta__``."""
        arrays = {"photo": self.rgb.astype(np.float32),
                  **{f"annotation/{k}": np.asarray(v, np.float32) for k, v in self.values.items()},
                  **{f"percept/{k}": np.asarray(v, np.float32) for k, v in self.percepts.items()},
                  **{f"dominant/{k}": np.asarray(i, np.int16) for k, (i, _) in self.dominant.items()}}
        meta = {"palettes": {k: [list(c) for c in v] for k, v in self.palettes.items()},
                "borrow": None if self.borrow is None else [float(c) for c in self.borrow],
                "dominant_ids": {k: ids for k, (_, ids) in self.dominant.items()},
                "parameters": self.parameters, "meta": self.meta}
        return bundle_bytes(BUNDLE, BUNDLE_VERSION, arrays, meta)

    @classmethod
    def of(cls, rgb: np.ndarray, values: dict[str, np.ndarray], percepts: dict[str, np.ndarray] | None = None,
           **fields) -> "Annotations":
        """Annotations made by hand (for a study or a test): annotations of the shipped
        contract missing from ``values`` take their documented default, ``painted_value``
        the photo's own lightness, ``parameters`` the shipped knowledge's; the other fields
        (``palettes``, ``dominant``, ...) may be given."""
        import cv2

        shape = rgb.shape[:2]
        values = {k: np.broadcast_to(np.asarray(v, np.float32), shape) for k, v in values.items()}
        _fill_defaults(values, shape, [], {})
        if "painted_value" not in values:
            lab = cv2.cvtColor(np.ascontiguousarray(rgb, np.float32), cv2.COLOR_RGB2Lab)
            values["painted_value"] = lab[..., 0] / 100
        from .fuzzy.knowledge_base import shipped_parameters

        base = {"dominant": {}, "palettes": {}, "borrow": None, "parameters": shipped_parameters(), "meta": {}}
        return cls(np.asarray(rgb, np.float32), values, dict(percepts or {}), **{**base, **fields})

    @classmethod
    def load(cls, path) -> "Annotations":
        arrays, record = load_bundle(path, BUNDLE, BUNDLE_VERSION, what="an annotations bundle")
        if "photo" not in arrays:
            raise KbpaintError(f"{path}: the annotations bundle has no photo")

        def group(prefix):
            return {k.split("/", 1)[1]: v for k, v in arrays.items() if k.startswith(prefix + "/")}

        ids = record.get("dominant_ids", {})
        dominant = {k: (v, list(ids.get(k, []))) for k, v in group("dominant").items()}
        palettes = {k: [tuple(c) for c in v] for k, v in record.get("palettes", {}).items()}
        borrow = record.get("borrow")
        return cls(arrays["photo"], group("annotation"), group("percept"), dominant, palettes,
                   None if borrow is None else tuple(borrow), record.get("parameters", {}), record.get("meta", {}))


def annotate(analysis, inference, *, style: str | None = None) -> Annotations:
    """The annotations of a perceived photo (``analysis``) from the knowledge's ``inference``
    on its percepts.

    Outputs of the shipped contract (``knowledge/annotations.yaml``) that this knowledge
    does not conclude take their documented default everywhere, and the meta says so.
    """
    from .painted import dark_centre, painted_value_of, step_values, steps_per_band
    from .perception.tone import lightness

    kb = inference.knowledge_base
    params = kb.parameters
    values = {k: np.asarray(v, np.float32) for k, v in inference.outputs.items()}
    notes: list[str] = []
    ranges = {v.name: list(v.range) for v in kb.outputs}
    _fill_defaults(values, analysis.rgb.shape[:2], notes, ranges)
    report = None
    if "value" in analysis.percepts:
        painted, report = painted_value_of(analysis.percepts, values["value_scale"], analysis.plan, params,
                                           photo_value=lightness(analysis.rgb))
        values["painted_value"] = painted
        ranges["painted_value"] = [0.0, 1.0]
    dominant = {k: (d.index, d.ids) for k, d in inference.dominant_rules().items()}
    percepts = {k: analysis.percepts[k] for k in RENDERER_PERCEPTS if k in analysis.percepts}
    if "object" in analysis.percepts:  # the renderer knows the hair by this map, not by the object codes
        from .perception.objects import HAIR

        percepts["hair"] = (np.round(analysis.percepts["object"]) == HAIR).astype(np.float32)
    from .perception.plan import palette_rgb

    palettes = {name: palette_rgb(analysis.plan, name) for name in PALETTES}
    meta = {"style": style, "source": analysis.source, "knowledge": list(kb.knowledge.files), "ranges": ranges,
            "notes": notes}
    if report is not None:
        vp = analysis.plan["value_plan"]
        lo, hi = vp.get("painted_range", (0.0, 1.0))
        meta["value_plan"] = {"dominant": report.dominant, "shares_before": report.before,
                              "shares_after": report.after, "text": report.describe(),
                              "cuts": [lo + (hi - lo) * t for t in vp["thresholds"]],
                              "steps": [lo + (hi - lo) * v for v in
                                        step_values(tuple(vp["thresholds"]), params["value_plan.dark_range"],
                                                    steps_per_band(params), dark_centre(vp.get("key", "middle"), params))]}
    return Annotations(analysis.rgb, values, percepts, dominant, palettes, borrowed_ab(analysis), params, meta)


def _fill_defaults(values: dict, shape, notes: list[str], ranges: dict) -> None:
    """Add each output of the shipped contract missing from ``values`` at its default."""
    from .fuzzy.knowledge_base import shipped_outputs

    for name, (default, rng) in shipped_outputs().items():
        if name not in values:
            values[name] = np.full(shape, default, np.float32)
            ranges[name] = list(rng)
            notes.append(f"the knowledge concludes no '{name}': its default {default:g} everywhere")


def borrowed_ab(analysis) -> tuple[float, float] | None:
    """The mean CIELAB a*, b* of the clothing, else of the background (each when it covers
    at least 1% of the picture): the colour shadows on planes turning down pick up. None if neither."""
    import cv2

    from .perception.objects import BACKGROUND, CLOTHES

    obj = analysis.percepts.get("object")
    if obj is None:
        return None
    for code in (CLOTHES, BACKGROUND):
        sel = np.round(obj) == code
        if sel.sum() > 0.01 * sel.size:
            lab = cv2.cvtColor(np.ascontiguousarray(analysis.rgb, np.float32), cv2.COLOR_RGB2Lab)
            a, b = lab[sel][:, 1:].mean(axis=0)
            return float(np.float32(a)), float(np.float32(b))
    return None
