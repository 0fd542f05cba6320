"""kbpaint: knowledge-based painterly portraits from photographs.

The three stages from Python, each a function of the previous one's result::

    import kbpaint
    from skimage import data

    painting = kbpaint.paint(data.astronaut(), style="impressionistic", seed=1)
    painting.image          # (H, W, 4) uint8 RGBA; a notebook shows `painting` itself
    painting.strokes        # the stroke list (save it with painting.save_strokes(...))

    analysis = kbpaint.analyze("portrait.jpg")             # perception: percepts, plan, faces
    annotations = kbpaint.annotate(analysis, set={"drama": 1})
    painting = kbpaint.render(annotations, seed=0)        # the renderer alone

The engine's own API (:func:`load_knowledge`, :class:`KnowledgeBase`, ...) is here too.
Every user error raises :class:`KbpaintError`. docs/api.md has the whole reference.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from importlib import import_module
from typing import Any, Mapping, Sequence

_ENGINE = {"KbpaintError": "errors", "Problem": "errors", "Location": "errors",
           "load_knowledge": "fuzzy.knowledge_base", "check_knowledge": "fuzzy.knowledge_base",
           "shipped_knowledge": "fuzzy.knowledge_base", "KnowledgeBase": "fuzzy.knowledge_base",
           "Inference": "fuzzy.knowledge_base", "Annotations": "annotations",
           "Analysis": "perception.analysis"}

__all__ = ["analyze", "annotate", "paint", "render", "knowledge_base", "Painting", *sorted(_ENGINE)]


def __getattr__(name: str):
    if name in _ENGINE:
        value = getattr(import_module(f"kbpaint.engine.{_ENGINE[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'kbpaint' has no attribute {name!r}")


def knowledge_base(knowledge: Any = None, *, extend: Sequence = (), style: str | None = None,
              set: Mapping[str, float] | None = None):
    """The knowledge base: ``knowledge`` (paths) instead of the shipped one, then the
    ``extend`` overlays, a ``style`` and parameter values (``set``); compiled and checked.
    A :class:`KnowledgeBase` given as ``knowledge`` is returned as it is."""
    from kbpaint.engine.fuzzy.knowledge_base import KnowledgeBase, load_knowledge, shipped_knowledge

    if isinstance(knowledge, KnowledgeBase):
        return knowledge
    base = [knowledge] if isinstance(knowledge, (str, os.PathLike)) else list(knowledge or [shipped_knowledge()])
    return load_knowledge(base + list(extend), style=style, params=dict(set or {}))


def analyze(photo, *, knowledge: Any = None, extend: Sequence = (), style: str | None = None,
            set: Mapping[str, float] | None = None, long_side: int = 1024, faces: str = "auto", face: int = 0,
            coi: str = "auto", workers: int | None = None):
    """Perception of a photo: a path (JPEG, PNG, TIFF) or an RGB array ((H, W, 3) uint8,
    uint16 or floats in [0, 1]; also grey or RGBA). The knowledge's ``perception.*``
    parameters (moved by ``style`` and ``set``) decide what a painter sees. Returns an
    :class:`Analysis` (percepts, plan, faces, notes), savable with ``.save(path)``."""
    import cv2

    from kbpaint.engine.perception.analysis import Options
    from kbpaint.engine.perception.analysis import analyze as perceive
    from kbpaint.engine.perception.photo import photo_from_array, read_photo
    from kbpaint.engine.perception.settings import Perception

    kb = knowledge_base(knowledge, extend=extend, style=style, set=set)
    if workers:
        cv2.setNumThreads(workers)
    p = read_photo(photo, long_side=long_side) if isinstance(photo, (str, os.PathLike)) else photo_from_array(photo)
    return perceive(p, options=Options(long_side=long_side, face_index=face, faces=faces),
                    settings=Perception.from_parameters(kb.parameters), coi=coi)


def annotate(analysis, *, knowledge: Any = None, extend: Sequence = (), style: str | None = None,
             set: Mapping[str, float] | None = None, workers: int | None = None):
    """The knowledge applied to an :class:`Analysis`: :class:`Annotations` (every output of
    the rules, the painted value, which rule dominated where, palettes), savable with
    ``.save(path)``. For the :class:`Inference` itself, call ``knowledge_base(...).infer``."""
    from kbpaint.engine.annotations import annotate as build

    kb = knowledge_base(knowledge, extend=extend, style=style, set=set)
    return build(analysis, kb.infer(analysis.percepts, workers=workers), style=style)


@dataclass
class Painting:
    """A painted portrait: the picture, its stroke list, and what led to it."""

    image: Any                 # (H, W, 4) uint8 RGBA at ``size``
    strokes: Any               # kbpaint.renderer.model.StrokeList
    annotations: Any           # Annotations: the renderer's input
    analysis: Any = None       # Analysis, when painted from a photo
    inference: Any = None      # Inference, when painted from a photo or an analysis

    def __repr__(self) -> str:
        h, w = self.image.shape[:2]
        return (f"<Painting {w}x{h}: {len(self.strokes.strokes):,} strokes in {self.strokes.meta.get('layers')} "
                f"layers, style {self.strokes.meta.get('style', 'default')}, seed {self.strokes.meta.get('seed')}>")

    def _repr_png_(self) -> bytes:
        from kbpaint.renderer.raster import encode_png

        return encode_png(self.image)

    def save(self, path) -> None:
        """The picture as PNG (atomically)."""
        from kbpaint.engine.files import write_atomic

        write_atomic(path, self._repr_png_())

    def save_strokes(self, path) -> None:
        """The stroke list as kbpaint's versioned JSON (``kbpaint render`` reads it)."""
        from kbpaint.engine.files import write_atomic

        write_atomic(path, self.strokes.to_json().encode())


def render(annotations, *, seed: int = 0, size: int | None = None, follow_planes: bool = True,
           ground: tuple[float, float, float] | None = None) -> Painting:
    """The renderer alone: strokes planned from :class:`Annotations` and rasterised at
    ``size`` (long side, default the working size)."""
    from kbpaint.engine.errors import KbpaintError
    from kbpaint.renderer.brush import Brush
    from kbpaint.renderer.pipelined import plan_and_render

    if not isinstance(seed, int) or seed < 0:
        raise KbpaintError(f"seed {seed!r}: expected a whole number >= 0")
    size = size or max(annotations.shape)
    if not 64 <= size <= 16384:
        raise KbpaintError(f"size {size} must lie in 64..16384 pixels")
    brush = Brush.from_parameters(annotations.parameters, ground=ground, follow_planes=follow_planes)
    strokes, image = plan_and_render(annotations, size, seed=seed, brush=brush)
    strokes.meta["style"] = annotations.meta.get("style") or "default"
    return Painting(image, strokes, annotations)


def paint(photo, *, knowledge: Any = None, extend: Sequence = (), style: str | None = None,
          set: Mapping[str, float] | None = None, seed: int = 0, size: int | None = None,
          long_side: int = 1024, faces: str = "auto", face: int = 0, coi: str = "auto",
          follow_planes: bool = True, ground: tuple[float, float, float] | None = None,
          workers: int | None = None) -> Painting:
    """Paint a portrait: ``photo`` is a path, an RGB array or an :class:`Analysis`.
    The same inputs and seed give the same painting, pixel for pixel, as ``kbpaint paint``."""
    from kbpaint.engine.annotations import annotate as build
    from kbpaint.engine.perception.analysis import Analysis

    kb = knowledge_base(knowledge, extend=extend, style=style, set=set)
    kb.warm_up()  # the inference's compiled code loads while the photo is perceived
    if isinstance(photo, Analysis):
        analysis = photo
    else:
        analysis = analyze(photo, knowledge=kb, long_side=long_side, faces=faces, face=face, coi=coi, workers=workers)
    inference = kb.infer(analysis.percepts, workers=workers)
    painting = render(build(analysis, inference, style=style), seed=seed, size=size, follow_planes=follow_planes,
                      ground=ground)
    painting.analysis, painting.inference = analysis, inference
    return painting
