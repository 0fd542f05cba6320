"""A melted stroke body (its outline blurred by ``sigma`` pixels), drawn onto a canvas's
pixels here rather than through Skia's blur, which fills the whole blurred bounds pixel by
pixel through its general pipeline: on a portrait's first layers that took two thirds of
the drawing. The outline is rasterised by Skia on a copy reduced so that about
:data:`REDUCED_SIGMA` pixels of blur are left (a blur leaves nothing finer than itself),
blurred there, brought back with bilinear interpolation and laid over the canvas
(source-over, premultiplied BGRA, as Skia does) in its colour or along its gradient by a
compiled kernel. The edge's profile is Gaussian, as Skia's is, within a few levels of 255.
"""
from __future__ import annotations

import math

import cv2
import numpy as np
import skia

from kbpaint.engine.jit import LoadedOnce

#: The blur (Gaussian sigma, pixels) left to do on the reduced copy of the outline.
REDUCED_SIGMA = 2.0
#: A body melted less than this (sigma, pixels), or whose blurred bounds hold fewer pixels
#: than ``FROM_AREA``, is left to Skia: below them the work around the kernel costs more
#: than the kernel saves.
FROM_SIGMA = 1.5
FROM_AREA = 25_000
#: How far the blur reaches, in sigmas: beyond it the melted outline is below half a level.
REACH = 3.0
#: Points at which a gradient's colour is worked out beforehand (the nearest is taken).
LUT_SIZE = 1024
#: Half a level of 8-bit output, in units of 0..1: a colour change or a mask value below it
#: rounds away (the kernel skips such mask values; a wet stroke's colours that move less
#: than it are its own).
UNSEEN = 0.5 / 255


def worth_it(path: skia.Path, sigma: float) -> bool:
    """Whether :func:`draw` is quicker than Skia for ``path`` melted by ``sigma`` pixels."""
    if sigma < FROM_SIGMA:
        return False
    b = path.getBounds()
    return (b.width() + 2 * REACH * sigma) * (b.height() + 2 * REACH * sigma) >= FROM_AREA


def draw(pixels: np.ndarray, path: skia.Path, sigma: float, gradient) -> None:
    """Lay the body ``path`` (device pixels) melted by ``sigma`` onto ``pixels`` (h, w, 4:
    BGRA premultiplied, uint8, written in place). ``gradient`` is (start point, end point,
    stops 0..1, sRGB colours (k, 3), opacities (k,)), one stop for a plain colour."""
    h, w = pixels.shape[:2]
    b = path.computeTightBounds()
    pad = REACH * sigma
    bx0, by0 = math.floor(b.left() - pad), math.floor(b.top() - pad)
    bw, bh = math.ceil(b.right() + pad) - bx0, math.ceil(b.bottom() + pad) - by0
    x0, y0, x1, y1 = max(0, bx0), max(0, by0), min(w, bx0 + bw), min(h, by0 + bh)
    if x1 <= x0 or y1 <= y0:
        return
    f = max(1.0, sigma / REDUCED_SIGMA)
    sw, sh = max(1, math.ceil(bw / f)), max(1, math.ceil(bh / f))
    small = np.zeros((sh, sw), np.uint8)
    surface = skia.Surface(small, colorType=skia.kAlpha_8_ColorType, alphaType=skia.kPremul_AlphaType)
    canvas = surface.getCanvas()
    canvas.scale(sw / bw, sh / bh)
    canvas.translate(-bx0, -by0)
    canvas.drawPath(path, skia.Paint(AntiAlias=True))
    del canvas, surface
    mask = cv2.GaussianBlur(small.astype(np.float32) * (1 / 255), (0, 0), sigma * sw / bw)
    mask = cv2.resize(mask, (bw, bh), interpolation=cv2.INTER_LINEAR)
    (px, py), (qx, qy), stops, colours, alphas = gradient
    cx, cy = qx - px, qy - py
    span2 = cx * cx + cy * cy
    n = 1 if len(stops) == 1 or span2 <= 0 else LUT_SIZE
    at = np.linspace(0.0, 1.0, n)
    colours, alphas = np.clip(np.asarray(colours, np.float64), 0, 1), np.clip(np.asarray(alphas, np.float64), 0, 1)
    lut = np.empty((n, 4))
    alpha = np.interp(at, stops[:n], alphas[:n])
    for c, channel in enumerate((2, 1, 0)):  # B, G, R, premultiplied
        lut[:, c] = np.interp(at, stops[:n], colours[:n, channel]) * alpha * 255
    lut[:, 3] = alpha * 255
    inv = 1 / span2 if n > 1 else 0.0  # the position at pixel centres, as Skia's
    kernel()(pixels, mask, bx0, by0, x0, y0, x1, y1, ((0.5 - px) * cx + (0.5 - py) * cy) * inv, cx * inv, cy * inv, lut)


def _over(pixels, mask, mx, my, x0, y0, x1, y1, t0, tx, ty, lut):  # pragma: no cover - compiled
    """Source-over of the colours of ``lut`` (n, 4: premultiplied B, G, R, A, 0..255; the
    gradient's position 0..1 at ``n`` evenly spaced points) through ``mask`` (its pixel (0, 0)
    at canvas pixel (``mx``, ``my``), 0..1) onto ``pixels[y0:y1, x0:x1]``, BGRA premultiplied;
    the gradient's position is ``t0 + tx * x + ty * y`` at pixel (x, y), clamped. Pixels where
    the mask is below half a level (:data:`UNSEEN`) are left as they are, which is what laying
    the colour over them would give after rounding; each row's run is trimmed to the first
    and last it changes."""
    top = lut.shape[0] - 1
    for y in range(y0, y1):
        row = mask[y - my]
        out = pixels[y]
        a, b = x0, x1
        while a < b and row[a - mx] < UNSEEN:
            a += 1
        while b > a and row[b - 1 - mx] < UNSEEN:
            b -= 1
        t = (t0 + tx * a + ty * y) * top
        for x in range(a, b):
            i = int(min(float(top), max(0.0, t)) + 0.5)
            t += tx * top
            m = row[x - mx]
            keep = 1.0 - lut[i, 3] * m * (1.0 / 255.0)
            for c in range(4):
                out[x, c] = np.uint8(lut[i, c] * m + out[x, c] * keep + 0.5)


#: The compiled :func:`_over`: ``kernel()`` loads it on first use (see
#: :class:`~kbpaint.engine.jit.LoadedOnce`), ``warm_up()`` beforehand in a thread.
kernel = LoadedOnce(_over, lambda: (np.zeros((1, 1, 4), np.uint8), np.zeros((1, 1), np.float32), 0, 0, 0, 0, 1, 1,
                                    0.0, 0.0, 0.0, np.zeros((1, 4))), "kbpaint-melt", nogil=True)
warm_up = kernel.warm_up
