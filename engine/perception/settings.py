"""Perception's painterly choices, as the knowledge's ``perception.*`` parameters.

Their defaults, ranges, units and meaning live in ``knowledge/perception.yaml``; this is
only their typed view, built from a knowledge base's resolved parameter values.
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, fields
from typing import Mapping

PREFIX = "perception."


@dataclass(frozen=True)
class Perception:
    mass_size: float
    fine_size: float
    clumping: float
    detail_in_lights: float
    detail_scale: float
    detail_darks_below: float
    detail_lights_above: float
    complexion_kept: float
    skin_lights_kept: float
    key_high: float
    key_low: float
    tone_transition: float
    hard_edge_radius: float
    reflected_lift: float
    highlight_size: float
    highlight_contrast: float
    highlight_value: float
    highlight_chroma: float
    core_width: float
    warm_light_margin: float
    warm_light_above: float
    chroma_saturation: float
    palette_colours: float
    mass_palette_colours: float
    edge_contrast_norm: float
    importance_falloff: float

    @classmethod
    def from_parameters(cls, values: Mapping[str, float]) -> "Perception":
        """The ``perception.*`` entries of a knowledge base's parameter values."""
        from ..errors import require_parameters

        require_parameters(values, [PREFIX + f.name for f in fields(cls)], reader="perception",
                           keep="knowledge/perception.yaml")
        return cls(**{f.name: float(values[PREFIX + f.name]) for f in fields(cls)})

    @property
    def detail_side(self) -> str:
        return "lights" if self.detail_in_lights >= 0.5 else "darks"

    def as_parameters(self) -> dict[str, float]:
        return {PREFIX + k: v for k, v in asdict(self).items()}


def shipped() -> Perception:
    """The shipped knowledge's perception parameters (loads the knowledge once per process)."""
    from ..fuzzy.knowledge_base import shipped_parameters

    return Perception.from_parameters(shipped_parameters())
