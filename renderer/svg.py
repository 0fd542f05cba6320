"""SVG export: one path per stroke (its outline), one group per layer; opens in browsers and Inkscape."""
from __future__ import annotations

from xml.sax.saxutils import quoteattr

import numpy as np

from .geometry import directions
from .model import StrokeList


def _hex(rgb) -> str:
    return "#" + "".join(f"{int(round(float(np.clip(c, 0, 1)) * 255)):02x}" for c in rgb)


def _outline_d(pts: np.ndarray, widths: np.ndarray) -> str:
    """The stroke's outline: along one side, a round cap bulging forward past the last node,
    back along the other side, a round cap bulging backward past the first node. The caps
    turn from the +normal side to the -normal side, against SVG's positive angle direction
    (sweep flag 0)."""
    _, unit = directions(pts)
    nrm = unit * (widths[:, None] / 2)
    left, right = pts + nrm, pts - nrm
    f = lambda p: f"{p[0]:.2f},{p[1]:.2f}"  # noqa: E731
    parts = [f"M{f(left[0])}"] + [f"L{f(p)}" for p in left[1:]]
    parts.append(f"A{widths[-1] / 2:.2f},{widths[-1] / 2:.2f} 0 0 0 {f(right[-1])}")
    parts += [f"L{f(p)}" for p in right[::-1][1:]]
    parts.append(f"A{widths[0] / 2:.2f},{widths[0] / 2:.2f} 0 0 0 {f(left[0])}Z")
    return "".join(parts)


def to_svg(strokes: StrokeList, long_side: int = 1024) -> str:
    aw, ah = strokes.aspect
    W, H = round(aw * long_side), round(ah * long_side)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" viewBox="0 0 {W} {H}">',
           f'<rect width="{W}" height="{H}" fill="{_hex(strokes.ground)}"/>']
    layer = None
    for s in strokes.strokes:
        if s.layer != layer:
            if layer is not None:
                out.append("</g>")
            layer = s.layer
            out.append(f'<g id="layer-{layer}" inkscape:groupmode="layer" '
                       f'xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape">')
        d = _outline_d(s.nodes * long_side, np.maximum(s.widths * long_side, 0.6))
        rules = quoteattr(" ".join(s.rules))
        out.append(f'<path id="s{s.id}" d="{d}" fill="{_hex(s.colour)}" fill-opacity="{s.opacity:.3f}" '
                   f'data-rules={rules}/>')
    if layer is not None:
        out.append("</g>")
    out.append("</svg>")
    return "\n".join(out)
