"""SVG export: the same marks as the rasteriser (:mod:`.geometry`): each stroke's body (its
outline, melted by a Gaussian blur filter, its paint running out as a gradient of
opacity) and its bristle streaks, one group per stroke, one layer group per layer; opens
in browsers and Inkscape and matches the PNG but for the paint's relief and the wet paint a
stroke drags along (its ``pickup``): each stroke is in its own colour."""
from __future__ import annotations

from xml.sax.saxutils import quoteattr

import numpy as np

from .geometry import marks_all
from .model import StrokeList


def _hex(rgb) -> str:
    return "#" + "".join(f"{int(round(float(np.clip(c, 0, 1)) * 255)):02x}" for c in rgb)


def _d(shape, closed: bool = False) -> str:
    """A :class:`.geometry.Shape` as SVG path data."""
    f = lambda p: f"{p[0]:.2f},{p[1]:.2f}"  # noqa: E731
    out, pts, k = [], shape.points.tolist(), 0
    for op in shape.verbs:
        if op in "ML":
            out.append(f"{op}{f(pts[k])}")
            k += 1
        elif op == "Q":
            out.append(f"Q{f(pts[k])} {f(pts[k + 1])}")
            k += 2
        else:  # a quarter circle (its corner, then its end): the caps turn against SVG's positive angle direction (sweep flag 0)
            r = float(np.hypot(pts[k + 1][0] - pts[k][0], pts[k + 1][1] - pts[k][1]))
            out.append(f"A{r:.2f},{r:.2f} 0 0 0 {f(pts[k + 1])}")
            k += 2
    return "".join(out) + ("Z" if closed else "")


def _extent(shape) -> np.ndarray:
    """The points that bound a shape: its ends and its quadratic controls (not an arc's corner)."""
    corners, k = [], 0
    for op in shape.verbs:
        if op == "A":
            corners.append(k)
        k += 1 if op in "ML" else 2
    return np.delete(shape.points, corners, axis=0)


def to_svg(strokes: StrokeList, long_side: int = 1024) -> str:
    aw, ah = strokes.aspect
    W, H = round(aw * long_side), round(ah * long_side)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" '
           f'width="{W}" height="{H}" viewBox="0 0 {W} {H}">',
           f'<rect width="{W}" height="{H}" fill="{_hex(strokes.ground)}"/>']
    defs: list[str] = []
    body: list[str] = []
    layer = None
    for s, m in zip(strokes.strokes, marks_all(strokes.strokes, long_side, strokes.paint)):
        if s.layer != layer:
            if layer is not None:
                body.append("</g>")
            layer = s.layer
            body.append(f'<g id="layer-{layer}" inkscape:groupmode="layer" inkscape:label="layer {layer}">')
        attrs = f'fill="{_hex(m.colour)}" fill-opacity="{m.opacity:.3f}"'
        if m.fade:
            (x0, y0), (x1, y1), end, start = m.fade
            defs.append(f'<linearGradient id="g{s.id}" gradientUnits="userSpaceOnUse" x1="{x0:.2f}" y1="{y0:.2f}" '
                        f'x2="{x1:.2f}" y2="{y1:.2f}"><stop offset="0" stop-color="{_hex(m.colour)}" '
                        f'stop-opacity="{m.opacity:.3f}"/><stop offset="{start:.3f}" stop-color="{_hex(m.colour)}" '
                        f'stop-opacity="{m.opacity:.3f}"/><stop offset="1" stop-color="{_hex(m.colour)}" '
                        f'stop-opacity="{end:.3f}"/></linearGradient>')
            attrs = f'fill="url(#g{s.id})"'
        if m.blur:  # the filter region: the outline's box and four sigmas around it
            pts = _extent(m.body)
            (x0, y0), (x1, y1) = pts.min(axis=0) - 4 * m.blur, pts.max(axis=0) + 4 * m.blur
            defs.append(f'<filter id="b{s.id}" filterUnits="userSpaceOnUse" x="{x0:.1f}" y="{y0:.1f}" '
                        f'width="{x1 - x0:.1f}" height="{y1 - y0:.1f}"><feGaussianBlur stdDeviation="{m.blur:.2f}"/>'
                        f'</filter>')
            attrs += f' filter="url(#b{s.id})"'
        streaks = "".join(f'<path d="{_d(c)}" fill="none" stroke="{_hex(col)}" stroke-opacity="{a:.3f}" '
                          f'stroke-width="{w:.2f}" stroke-linecap="round"/>' for c, w, col, a in m.streaks)
        body.append(f'<g id="s{s.id}" data-rules={quoteattr(" ".join(s.rules))}><path d="{_d(m.body, closed=True)}" {attrs}/>'
                    f'{streaks}</g>')
    if layer is not None:
        body.append("</g>")
    if defs:
        out.append("<defs>" + "".join(defs) + "</defs>")
    return "\n".join(out + body + ["</svg>"])
