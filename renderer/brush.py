"""The renderer's painterly choices, as knowledge parameters (``layers.*``, ``brush.*``,
``edges.*``, ``colour.*``, ``background.*``, ``highlights.*``, ``texture.*``, ``canvas.*``).

Their defaults, ranges, units and meaning live in ``knowledge/brush.yaml``; this is their
typed view, read from the parameter values an annotations bundle carries.
"""
from __future__ import annotations

from dataclasses import dataclass, fields, replace
from typing import Mapping

from kbpaint.engine.errors import require_parameters

#: Field -> knowledge parameter.
PARAMETERS = {
    "layers": "layers.count", "largest": "layers.largest", "size_ratio": "layers.size_ratio",
    "smallest": "layers.smallest", "spacing": "layers.spacing", "first_detail": "layers.first_detail",
    "last_detail": "layers.last_detail", "repaint_delta_e": "layers.repaint_delta_e",
    "repaint_spare": "layers.repaint_spare",
    "shadow_first": "layers.shadow_first", "band_overlap": "brush.band_overlap",
    "mass_merge": "layers.mass_merge", "economy": "layers.economy", "cover": "layers.cover",
    "shadow_cover": "layers.shadow_cover", "cut_in": "layers.cut_in", "cut_in_melt": "layers.cut_in_melt",
    "step_cut_in": "layers.step_cut_in",
    "finest_squint": "perception.fine_size", "shadow_melt": "edges.shadow_melt", "shadow_loss": "texture.shadow_loss",
    "light_gain": "texture.light_gain",
    "segments": "brush.segments", "stop_delta_e": "brush.stop_delta_e", "curvature_memory": "brush.curvature_memory",
    "opposing_jitter": "brush.opposing_jitter", "pull_back": "brush.pull_back", "dab": "brush.dab", "flat_layers": "brush.flat_layers",
    "filbert_layers": "brush.filbert_layers", "flat_end": "brush.flat_end", "filbert_end": "brush.filbert_end",
    "width_floor": "brush.width_floor", "start_floor": "brush.start_floor", "end_pressure": "brush.end_pressure",
    "lift_depth": "brush.lift_depth", "sees": "brush.sees", "stops_at": "brush.stops_at",
    "jitter": "layers.jitter", "highlight_taper": "highlights.taper", "highlight_pressure": "highlights.pressure",
    "highlight_end_pressure": "highlights.end_pressure",
    "bristle_thinnest": "texture.bristle_thinnest", "ridge": "texture.ridge", "relief_gain": "texture.relief",
    "weave_depth": "texture.weave_depth", "opacity": "brush.opacity", "background_opacity": "brush.background_opacity",
    "dry_end": "brush.dry_end", "dry_from": "brush.dry_from", "shadow_dry": "brush.shadow_dry",
    "pickup": "brush.pickup", "pickup_length": "brush.pickup_length",
    "found_hardness": "edges.found_hardness", "found_strength": "edges.found_strength",
    "found_overlap": "edges.found_overlap", "along_found": "edges.along_found",
    "lost_reach": "edges.lost_reach", "melt": "edges.melt", "most_melt": "edges.most_melt",
    "temperature_shift": "colour.temperature_shift", "shift_reach": "colour.shift_reach",
    "core_chroma": "colour.core_chroma",
    "borrowing": "colour.borrowing", "pulled_chroma": "colour.pulled_chroma", "most_chroma": "colour.most_chroma", "skin_chroma": "colour.skin_chroma", "feature_chroma": "colour.feature_chroma", "hair_chroma": "colour.hair_chroma", "teeth_mass": "colour.teeth_mass", "palette_pull": "colour.palette_pull", "palette_window": "colour.palette_window",
    "palette_reach": "colour.palette_reach",
    "merge": "background.merge", "merge_sees": "background.merge_sees", "broad_chroma": "background.broad_chroma", "texture_loss": "background.texture_loss",
    "background_melt": "background.melt",
    "highlight_threshold": "highlights.threshold", "highlight_count": "highlights.count",
    "highlight_spacing": "highlights.spacing",
    "highlight_lift": "highlights.lift", "highlight_size": "highlights.size", "highlight_sees": "highlights.sees",
    "bristles": "texture.bristles", "bristle_spread": "texture.bristle_spread", "bristle_shade": "texture.bristle_shade",
    "bristle_opacity": "texture.bristle_opacity", "bristle_width": "texture.bristle_width",
    "texture_floor": "texture.floor", "impasto": "texture.impasto", "light_angle": "texture.light_angle",
    "canvas": "texture.canvas", "weave": "texture.weave", "relief_light": "texture.relief_light",
    "relief_shadow": "texture.relief_shadow", "ridge_round": "texture.ridge_round", "body": "texture.body",
    "streaks_from": "texture.streaks_from",
}
GROUND = ("canvas.ground_red", "canvas.ground_green", "canvas.ground_blue")
#: What the rasteriser needs of these, carried by the stroke list (its ``paint`` record).
MARKS = ("bristles", "bristle_spread", "bristle_shade", "bristle_opacity", "bristle_width", "dry_from",
         "impasto", "light_angle", "canvas", "weave", "bristle_thinnest", "ridge", "relief_gain", "weave_depth",
         "relief_light", "relief_shadow", "ridge_round", "flat_end", "filbert_end", "body", "streaks_from",
         "pickup_length")


@dataclass(frozen=True)
class Brush:
    layers: int
    largest: float
    size_ratio: float
    smallest: float
    spacing: float
    first_detail: float
    last_detail: float
    repaint_delta_e: float
    repaint_spare: float
    shadow_first: bool
    band_overlap: float
    mass_merge: float
    finest_squint: float
    economy: float
    cover: float
    shadow_cover: float
    cut_in: int
    cut_in_melt: float
    step_cut_in: int
    segments: int
    stop_delta_e: float
    curvature_memory: float
    opposing_jitter: float
    pull_back: float
    dab: float
    flat_layers: int
    filbert_layers: int
    flat_end: float
    filbert_end: float
    width_floor: float
    start_floor: float
    end_pressure: float
    lift_depth: float
    sees: float
    stops_at: float
    jitter: float
    highlight_taper: float
    highlight_pressure: float
    highlight_end_pressure: float
    bristle_thinnest: float
    ridge: float
    relief_gain: float
    weave_depth: float
    relief_light: float
    relief_shadow: float
    ridge_round: float
    body: float
    streaks_from: float
    opacity: float
    background_opacity: float
    dry_end: float
    dry_from: float
    shadow_dry: float
    pickup: float
    pickup_length: float
    found_hardness: float
    found_overlap: float
    found_strength: float
    along_found: bool
    lost_reach: float
    melt: float
    most_melt: float
    shadow_melt: float
    temperature_shift: float
    shift_reach: float
    core_chroma: float
    borrowing: float
    pulled_chroma: float
    most_chroma: float
    skin_chroma: float
    feature_chroma: float
    hair_chroma: float
    teeth_mass: float
    palette_pull: float
    palette_window: float
    palette_reach: float
    merge: float
    merge_sees: float
    broad_chroma: float
    texture_loss: float
    shadow_loss: float
    light_gain: float
    background_melt: float
    highlight_threshold: float
    highlight_count: int
    highlight_spacing: float
    highlight_lift: float
    highlight_size: float
    highlight_sees: float
    bristles: int
    bristle_spread: float
    bristle_shade: float
    bristle_opacity: float
    bristle_width: float
    texture_floor: float
    impasto: float
    light_angle: float
    canvas: float
    weave: float
    ground: tuple[float, float, float]
    follow_planes: bool = True   # a switch for comparison (--no-planes), not knowledge

    @classmethod
    def from_parameters(cls, values: Mapping[str, float], **overrides) -> "Brush":
        """The brush of a knowledge base's parameter values; ``overrides`` replace fields
        (``ground``, ``follow_planes``: the paint command's own options)."""
        require_parameters(values, (*PARAMETERS.values(), *GROUND), reader="the renderer", keep="knowledge/brush.yaml")
        kinds = {f.name: f.type for f in fields(cls)}
        args = {}
        for name, param in PARAMETERS.items():
            v = float(values[param])
            args[name] = (int(round(v)) if kinds[name] == "int" else v >= 0.5 if kinds[name] == "bool" else v)
        args["ground"] = tuple(float(values[p]) for p in GROUND)
        return replace(cls(**args), **{k: v for k, v in overrides.items() if v is not None})

    def radius(self, layer: int, long_side: int) -> float:
        """The brush radius of ``layer`` in pixels at a long side of ``long_side``."""
        return max(self.smallest, self.largest * self.size_ratio ** layer) * long_side

    def admits(self, layer: int) -> float:
        """The detail a pixel must ask for to get strokes of ``layer`` (the first admits all)."""
        if self.layers <= 2:
            return self.first_detail
        return self.first_detail + (self.last_detail - self.first_detail) * (layer - 1) / (self.layers - 2)

    def shape(self, layer: int) -> str:
        """The brush of ``layer``: flat, then filbert, then round."""
        return "flat" if layer < self.flat_layers else "filbert" if layer < self.filbert_layers else "round"

    def marks(self) -> dict[str, float]:
        return {k: float(getattr(self, k)) for k in MARKS}


def pass_fields(values: Mapping[str, float], parameters: Mapping[str, str], reader: str) -> dict:
    """The fields of a pass drawn after the layers (the features, the strands) from the
    knowledge's ``values`` (``parameters``: field -> parameter name): floats, ``draw`` a
    switch and ``segments`` a whole number."""
    require_parameters(values, parameters.values(), reader=reader, keep="knowledge/brush.yaml")
    v = {k: float(values[p]) for k, p in parameters.items()}
    return {**v, "draw": v["draw"] >= 0.5, "segments": int(round(v["segments"]))}
