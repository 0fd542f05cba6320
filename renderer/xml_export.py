"""The stroke list as XML, in the spirit of the paper's stroke file: one <stroke> per stroke
with its style, time and the rules behind it, one <node> per curvature node."""
from __future__ import annotations

from xml.sax.saxutils import quoteattr

from .model import FORMAT, VERSION, StrokeList


def to_xml(strokes: StrokeList) -> str:
    g = " ".join(f"{c:.4f}" for c in strokes.ground)
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           f'<strokes format="{FORMAT}" version="{VERSION}" width="{strokes.width}" height="{strokes.height}" '
           f'ground="{g}" units="fraction of the long side">']
    for s in strokes.strokes:
        colour = " ".join(f"{c:.4f}" for c in s.colour)
        out.append(f'  <stroke id="{s.id}" layer="{s.layer}" order="{s.order}" brush="{s.brush}" '
                   f'colour="{colour}" palette-index="{s.palette_index}" opacity="{s.opacity:.3f}" '
                   f'rules={quoteattr(" ".join(s.rules))}>')
        for (x, y), w, p in zip(s.nodes, s.widths, s.pressure):
            out.append(f'    <node x="{x:.5f}" y="{y:.5f}" width="{w:.5f}" pressure="{p:.3f}"/>')
        out.append("  </stroke>")
    out.append("</strokes>")
    return "\n".join(out) + "\n"
