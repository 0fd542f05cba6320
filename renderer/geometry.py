"""Geometry of a stroke's path shared by the rasteriser and the SVG export."""
from __future__ import annotations

import numpy as np


def directions(pts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit tangents and unit normals (the tangent turned a quarter towards +y) at the nodes."""
    d = np.gradient(pts, axis=0)
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-9)
    return d, np.stack([-d[:, 1], d[:, 0]], axis=1)
