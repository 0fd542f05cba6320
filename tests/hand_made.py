"""Paintings of hand-made annotations on small synthetic photos: the renderer's behaviour
measured where nothing but the annotations under test varies."""
from __future__ import annotations

import numpy as np

from kbpaint.engine.annotations import Annotations
from kbpaint.engine.fuzzy.knowledge_base import shipped_parameters
from kbpaint.renderer.planner import plan_strokes
from kbpaint.renderer.raster import render

H = W = 160


def scene(colour=(0.75, 0.45, 0.35), edge=None):
    """A flat photo of one colour, or with a vertical step edge to ``edge`` at the middle."""
    rgb = np.empty((H, W, 3), np.float32)
    rgb[:] = colour
    strength = np.zeros((H, W), np.float32)
    if edge is not None:
        rgb[:, W // 2:] = edge
        strength[:, W // 2 - 3:W // 2 + 3] = 1.0
    percepts = {"orientation": np.zeros((H, W), np.float32), "edge_strength": strength,
                "background": np.zeros((H, W), np.float32)}
    return rgb, percepts


def paint(values=None, rgb=None, percepts=None, seed=0, **fields):
    """The painting (float sRGB) and its strokes of hand-made annotations ``values``."""
    if rgb is None:
        rgb, percepts = scene()
    params = {**shipped_parameters(), **fields.pop("parameters", {})}
    ann = Annotations.of(rgb, {k: np.broadcast_to(np.float32(v), (H, W)) if np.ndim(v) == 0 else v
                               for k, v in (values or {}).items()}, percepts, parameters=params, **fields)
    strokes = plan_strokes(ann, seed=seed)
    return render(strokes, max(H, W))[..., :3].astype(np.float32) / 255, strokes
