"""The squint and the gross masses, shared by perception (the photo's tone maps) and the
renderer (each level's masses, seen at its own squint). Pure functions of arrays; sizes
are fractions of the image's long side."""
from __future__ import annotations

import cv2
import numpy as np


def squint(value: np.ndarray, mass_size: float) -> np.ndarray:
    """What a squinting painter sees: value smoothed within masses of ``mass_size`` (fraction
    of the long side), their boundaries kept (a guided filter guided by the value itself)."""
    r = max(1, int(round(mass_size * max(value.shape))))
    v = value.astype(np.float32)
    return np.clip(cv2.ximgproc.guidedFilter(v, v, r, 1e-3), 0, 1)


def gross_masses(squinted: np.ndarray, thresholds: tuple[float, float], *, mass_size: float) -> np.ndarray:
    """The three gross masses (0 shadow, 1 halftone, 2 light) of the ``squinted`` values cut at
    ``thresholds``, islands below the mass size merged.

    The merging (a median of the labels over a mass) is done on a copy reduced so that a
    mass spans about 16 pixels, then brought back, keeping the cost linear in pixels.
    """
    labels = np.digitize(squinted, thresholds).astype(np.uint8)
    h, w = labels.shape
    mass_px = mass_size * max(h, w)
    f = max(1.0, mass_px / 16)
    small = cv2.resize(labels, (max(1, round(w / f)), max(1, round(h / f))), interpolation=cv2.INTER_NEAREST)
    k = int(round(mass_px / f)) | 1
    if k >= 3:
        small = cv2.medianBlur(small, min(k, 255))
    if f == 1.0:
        return small
    # back to full size with smooth boundaries: each mass's indicator interpolated, the largest wins
    ups = [cv2.resize((small == m).astype(np.float32), (w, h), interpolation=cv2.INTER_LINEAR) for m in range(3)]
    return np.argmax(np.stack(ups), axis=0).astype(np.uint8)
