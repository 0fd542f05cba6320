"""Smoothing whose cost stays linear in pixels at any scale."""
from __future__ import annotations

import cv2
import numpy as np

DIRECT = 3.0  # sigmas up to this many pixels are blurred directly


def blur(img: np.ndarray, sigma: float) -> np.ndarray:
    """Gaussian blur with standard deviation ``sigma`` pixels (float32).

    Large sigmas are done on a copy reduced so that the remaining sigma is about
    :data:`DIRECT` pixels, then brought back with bilinear interpolation: the cost is
    linear in pixels whatever the sigma, and the result differs from a direct blur by
    well under 1% of the signal's range.
    """
    img = np.ascontiguousarray(img, np.float32)
    if sigma <= DIRECT:
        return cv2.GaussianBlur(img, (0, 0), sigma)
    f = sigma / DIRECT
    h, w = img.shape[:2]
    small = cv2.resize(img, (max(1, round(w / f)), max(1, round(h / f))), interpolation=cv2.INTER_AREA)
    # area reduction already averaged over f pixels (variance f^2 / 12): take it out of the blur
    rest = np.sqrt(max(DIRECT**2 - 1 / 12, 0.25))
    small = cv2.GaussianBlur(small, (0, 0), rest)
    return cv2.resize(small, (w, h), interpolation=cv2.INTER_LINEAR)


def blur_within(img: np.ndarray, mask: np.ndarray, sigma: float) -> np.ndarray:
    """:func:`blur` of ``img`` (one channel or several) over the pixels where ``mask`` holds
    alone, the rest left out (a normalised convolution): each pixel sees the mask's own
    values around it."""
    inside = np.asarray(mask, np.float32)
    weight = np.maximum(blur(inside, sigma), 1e-6)
    img = np.asarray(img, np.float32)
    seen = blur(img * (inside[..., None] if img.ndim == 3 else inside), sigma)
    return seen / (weight[..., None] if img.ndim == 3 else weight)
