"""The centre of interest: a point, a matte, an importance matte, or found automatically.

Percepts derived from it: ``coi_distance`` (0 at the centre of interest .. 1 at the
farthest point of the image) and ``importance`` (1 at it, falling off with distance as
exp(-(distance / falloff)^2), ``perception.importance_falloff``, or the given greyscale matte).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from ..errors import KbpaintError

@dataclass
class CentreOfInterest:
    distance: np.ndarray
    importance: np.ndarray
    point: tuple[float, float]          # (x, y) in working pixels: where importance peaks
    how: str                            # 'point', 'matte', 'importance matte', 'eyes', 'mouth', 'face', 'saliency'


def parse_point(spec: str, shape: tuple[int, int], scale: float = 1.0) -> tuple[float, float] | None:
    """``X,Y`` relative (both in [0, 1]) or in the photo's pixels (scaled to working size)."""
    parts = spec.split(",")
    if len(parts) != 2:
        return None
    try:
        x, y = float(parts[0]), float(parts[1])
    except ValueError:
        return None
    h, w = shape
    if 0 <= x <= 1 and 0 <= y <= 1 and ("." in spec or (x in (0, 1) and y in (0, 1))):
        return x * (w - 1), y * (h - 1)
    x, y = x * scale, y * scale
    if not (0 <= x < w and 0 <= y < h):
        raise KbpaintError(f"--coi {spec} lies outside the photo", hint="give X,Y in pixels or as fractions 0..1")
    return x, y


def from_point(point: tuple[float, float], shape: tuple[int, int], how: str = "point", *,
               falloff: float) -> CentreOfInterest:
    h, w = shape
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    x, y = point
    d = np.hypot(xx - x, yy - y)
    far = max(np.hypot(cx - x, cy - y) for cx in (0, w - 1) for cy in (0, h - 1)) or 1.0
    dist = (d / far).astype(np.float32)
    return CentreOfInterest(dist, np.exp(-(dist / falloff) ** 2).astype(np.float32), (float(x), float(y)), how)


def from_matte(path: str | Path, photo_shape: tuple[int, int], shape: tuple[int, int], *,
               falloff: float) -> CentreOfInterest:
    """A matte PNG the size of the photo: black and white (the white is the centre of
    interest) or greyscale importance (brighter matters more)."""
    from ..files import read_bytes

    img = cv2.imdecode(np.frombuffer(read_bytes(path, "map"), np.uint8), cv2.IMREAD_GRAYSCALE | cv2.IMREAD_IGNORE_ORIENTATION)
    if img is None:
        raise KbpaintError(f"{path}: not a readable PNG matte")
    if img.shape != tuple(photo_shape):
        raise KbpaintError(f"{path}: matte is {img.shape[1]}x{img.shape[0]}, the photo {photo_shape[1]}x{photo_shape[0]}")
    m = cv2.resize(img, (shape[1], shape[0]), interpolation=cv2.INTER_AREA).astype(np.float32) / 255
    if m.max() <= 0:
        raise KbpaintError(f"{path}: the matte is black everywhere: it marks no centre of interest")
    hard = np.mean((m > 0.02) & (m < 0.98)) < 0.01
    core = m >= (0.5 if hard else 0.9 * m.max())
    d = cv2.distanceTransform((~core).astype(np.uint8), cv2.DIST_L2, 5)
    dist = (d / max(d.max(), 1.0)).astype(np.float32)
    ys, xs = np.nonzero(core)
    point = (float(xs.mean()), float(ys.mean()))
    importance = np.exp(-(dist / falloff) ** 2).astype(np.float32) if hard else m / m.max()
    return CentreOfInterest(dist, importance.astype(np.float32), point, "matte" if hard else "importance matte")


def saliency_point(rgb: np.ndarray) -> tuple[float, float]:
    """The peak of OpenCV's spectral-residual saliency, smoothed."""
    grey = cv2.cvtColor(np.round(rgb * 255).astype(np.uint8), cv2.COLOR_RGB2GRAY)
    sal = cv2.saliency.StaticSaliencySpectralResidual_create()
    ok, m = sal.computeSaliency(grey)
    if not ok:
        h, w = grey.shape
        return (w / 2, h / 2)
    m = cv2.GaussianBlur(m.astype(np.float32), (0, 0), max(2.0, 0.03 * max(grey.shape)))
    y, x = np.unravel_index(int(np.argmax(m)), m.shape)
    return (float(x), float(y))
