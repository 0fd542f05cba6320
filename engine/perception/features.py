"""Percepts beyond tone: contrast, edges, structure orientation, colour, form turn, busyness.

Each is a pure function of arrays; every scale is a fraction of the image's long side.
"""
from __future__ import annotations

import cv2
import numpy as np

from ..colour import WARM_HUE
from ..filters import blur


def _sigma(shape, fraction: float) -> float:
    return max(0.8, fraction * max(shape))


def local_contrast(value: np.ndarray, mass_size: float) -> np.ndarray:
    """Standard deviation of value within a mass, scaled so 0.25 (strong) maps to 1."""
    s = _sigma(value.shape, mass_size)
    mean = blur(value, s)
    var = blur(value * value, s) - mean * mean
    return np.clip(np.sqrt(np.maximum(var, 0)) / 0.25, 0, 1).astype(np.float32)


def edges(value: np.ndarray, scale: float = 0.003) -> tuple[np.ndarray, np.ndarray]:
    """Edge strength (gradient magnitude of lightly smoothed value, 1 = a full value step
    over ~4 scale lengths) and the value difference across the edge (max minus min value
    within 2 scale lengths)."""
    s = _sigma(value.shape, scale)
    v = blur(value, s)
    gx = cv2.Sobel(v, cv2.CV_32F, 1, 0, ksize=3) / 8
    gy = cv2.Sobel(v, cv2.CV_32F, 0, 1, ksize=3) / 8
    strength = np.clip(np.hypot(gx, gy) * 4 * s, 0, 1)
    r = max(1, int(round(2 * s)))
    k = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * r + 1, 2 * r + 1))
    diff = cv2.dilate(v, k) - cv2.erode(v, k)
    return strength.astype(np.float32), np.clip(diff, 0, 1).astype(np.float32)


def structure(value: np.ndarray, scale: float = 0.004, integration: float = 0.012) -> tuple[np.ndarray, np.ndarray]:
    """Orientation of the image structure (radians in [-pi/2, pi/2): the direction *along*
    edges and forms, where strokes go) and its coherence in [0, 1] (1: one clear direction)."""
    v = blur(value, _sigma(value.shape, scale))
    gx = cv2.Sobel(v, cv2.CV_32F, 1, 0, ksize=3)
    gy = cv2.Sobel(v, cv2.CV_32F, 0, 1, ksize=3)
    s = _sigma(value.shape, integration)
    jxx = blur(gx * gx, s)
    jyy = blur(gy * gy, s)
    jxy = blur(gx * gy, s)
    gradient_angle = 0.5 * np.arctan2(2 * jxy, jxx - jyy)
    along = gradient_angle + np.pi / 2
    along = (along + np.pi / 2) % np.pi - np.pi / 2
    lam = np.sqrt((jxx - jyy) ** 2 + 4 * jxy * jxy)
    coherence = (lam / np.maximum(jxx + jyy, 1e-9)) ** 2
    return along.astype(np.float32), np.clip(coherence, 0, 1).astype(np.float32)


def colour(rgb: np.ndarray, *, saturation: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Chroma (CIE C*/100 clipped to [0, 1]), hue angle (radians, CIELAB) and hue temperature
    (+1 warm at the orange of CIELAB hue 60 degrees .. -1 cool at 240 degrees, see
    :mod:`kbpaint.engine.colour`, weighted by chroma up to C* = ``saturation`` so greys are neutral)."""
    lab = cv2.cvtColor(np.ascontiguousarray(rgb, np.float32), cv2.COLOR_RGB2Lab)
    a, b = lab[..., 1], lab[..., 2]
    c = np.hypot(a, b)
    hue = np.arctan2(b, a)
    temperature = np.cos(hue - WARM_HUE) * np.clip(c / saturation, 0, 1)
    return np.clip(c / 100, 0, 1).astype(np.float32), hue.astype(np.float32), temperature.astype(np.float32)


def chroma_to_light(chroma: np.ndarray, light: np.ndarray, skin: np.ndarray, figure: np.ndarray) -> np.ndarray:
    """Each pixel's chroma against the lit skin's (the median over ``light`` > 0.5 on the
    skin; the skin's median without a lit part, the figure's without skin), clipped to
    [0, 2]: how strong a colour is next to the flesh in the light, which a shadow's colour
    must not outdo (no strong colour in the shadows). 0 everywhere on a grey photo."""
    for region in (skin & (light > 0.5), skin, figure, np.ones_like(figure)):
        if region.any():
            reference = float(np.median(chroma[region]))
            break
    if reference < 0.01:  # C* under 1: the photo has no colour to measure against
        return np.zeros(chroma.shape, np.float32)
    return np.clip(chroma / reference, 0, 2).astype(np.float32)


def hue_offset(hue: np.ndarray, dominant_rgb: tuple[float, float, float] | None) -> np.ndarray:
    """Distance on the colour wheel from the dominant colour's hue, 0 the same hue .. 1 its
    complement. The wheel is CIELAB's hue angle: its opposite hues approximate Munsell's
    complements (red and blue-green, yellow and purple-blue) rather than the painter's
    red-yellow-blue wheel's (red and green, yellow and violet). 0 everywhere when there is no dominant colour."""
    if dominant_rgb is None:
        return np.zeros(hue.shape, np.float32)
    lab = cv2.cvtColor(np.asarray(dominant_rgb, np.float32).reshape(1, 1, 3), cv2.COLOR_RGB2Lab).ravel()
    d = np.abs(np.angle(np.exp(1j * (hue - np.arctan2(lab[2], lab[1])))))
    return (d / np.pi).astype(np.float32)


def form_turn(squinted: np.ndarray, thresholds: tuple[float, float], mass_size: float) -> np.ndarray:
    """How sharply value turns from light to shadow where it does (0 gradual .. 1 abrupt).

    The gradient of the squinted value, measured where the value crosses between the
    light and shadow thresholds; a full light-to-shadow step over one mass size is 1.
    """
    gx = cv2.Sobel(squinted, cv2.CV_32F, 1, 0, ksize=3) / 8
    gy = cv2.Sobel(squinted, cv2.CV_32F, 0, 1, ksize=3) / 8
    t1, t2 = thresholds
    span = max(t2 - t1, 1e-3)
    rate = np.hypot(gx, gy) * mass_size * max(squinted.shape) / span
    turning = np.clip(1 - np.abs(squinted - (t1 + t2) / 2) / span, 0, 1)
    return np.clip(rate * turning, 0, 1).astype(np.float32)


def busyness(value: np.ndarray, background: np.ndarray, mass_size: float) -> np.ndarray:
    """Fine detail energy of the background, smoothed at the mass scale (0 plain .. 1 busy);
    zero on the figure."""
    strength, _ = edges(value, 0.002)
    s = _sigma(value.shape, mass_size)
    bg = background.astype(np.float32)
    num = blur(strength * bg, s)
    den = blur(bg, s)
    return (np.clip(num / np.maximum(den, 1e-3) * 4, 0, 1) * bg).astype(np.float32)
