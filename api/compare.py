"""Two knowledge variants on one photo, one perception: the paintings side by side, the
difference of every annotation, the rules whose firing changed most, and the critique of both.

:func:`compare` paints both from the same :class:`~kbpaint.engine.perception.analysis.Analysis`
(so the variants must agree on every ``perception.*`` parameter); :func:`paintings_sheet`
and :func:`differences_sheet` are labelled pictures of the result; :func:`summary` the text.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from kbpaint.engine.errors import KbpaintError

#: How many of the most changed rules a comparison lists.
TOP_RULES = 12


@dataclass
class Side:
    """One variant's run."""

    label: str
    inference: object
    annotations: object
    strokes: object
    painting: np.ndarray          # RGBA uint8 at the working size
    checks: list


@dataclass
class Comparison:
    photo: np.ndarray             # float sRGB, working size
    a: Side
    b: Side
    rules: list[dict]             # per rule: id, mean |change| of activation, share fired in a and in b

    def differences(self) -> list[tuple[str, np.ndarray, float]]:
        """Per annotation both have: (name, b - a, the output's range width)."""
        out = []
        for name in sorted(set(self.a.annotations.values) & set(self.b.annotations.values)):
            var = self.a.inference.knowledge_base.knowledge.variables.get(name)
            width = (var.range[1] - var.range[0]) if var else 1.0
            out.append((name, np.asarray(self.b.annotations.values[name], np.float64)
                        - np.asarray(self.a.annotations.values[name], np.float64), width))
        return out


def perception_differences(kb_a, kb_b) -> list[str]:
    """The ``perception.*`` parameters on which two knowledge bases disagree."""
    pa, pb = kb_a.parameters, kb_b.parameters
    return sorted(n for n in set(pa) | set(pb) if n.startswith("perception.") and pa.get(n) != pb.get(n))


def _side(label, analysis, kb, style, seed) -> Side:
    import kbpaint
    from kbpaint.engine.critique import of_painting

    p = kbpaint.paint(analysis, knowledge=kb, style=style, seed=seed)
    return Side(label, p.inference, p.annotations, p.strokes, p.image, of_painting(analysis, p.image))


def compare(analysis, kb_a, kb_b, *, labels=("a", "b"), styles=(None, None), seed: int = 0) -> Comparison:
    """Both variants painted from one perception of the photo."""
    differ = perception_differences(kb_a, kb_b)
    if differ:
        raise KbpaintError(f"the variants perceive differently ({', '.join(differ)}); compare reuses one perception",
                           hint="compare variants that differ in the rules and the brush, not in perception.*")
    a = _side(labels[0], analysis, kb_a, styles[0], seed)
    b = _side(labels[1], analysis, kb_b, styles[1], seed)
    rules = []
    ids_a, ids_b = {r.id for r in kb_a.rules}, {r.id for r in kb_b.rules}
    for rid in sorted(ids_a | ids_b):
        fa = np.asarray(a.inference.firing[rid]) if rid in ids_a else None
        fb = np.asarray(b.inference.firing[rid]) if rid in ids_b else None
        za = fa if fa is not None else np.zeros(analysis.rgb.shape[:2], np.float32)
        zb = fb if fb is not None else np.zeros(analysis.rgb.shape[:2], np.float32)
        rules.append({"id": rid, "change": float(np.abs(zb - za).mean()),
                      "share_a": None if fa is None else float((fa > 0.1).mean()),
                      "share_b": None if fb is None else float((fb > 0.1).mean()),
                      "only": "a" if fb is None else "b" if fa is None else ""})
    rules.sort(key=lambda r: -r["change"])
    return Comparison(analysis.rgb, a, b, rules)


# -- pictures ---------------------------------------------------------------------------
def _font(size: int):
    from PIL import ImageFont

    return ImageFont.load_default(size=size)


def _labelled(tiles: list[tuple[str, np.ndarray]], columns: int, cell: int) -> np.ndarray:
    """Tiles (RGB uint8) scaled into cells of ``cell`` px, a label above each, in rows."""
    from PIL import Image, ImageDraw

    font = _font(max(11, cell // 20))
    head = font.size + 8
    rows = -(-len(tiles) // columns)
    sheet = Image.new("RGB", (columns * (cell + 6) + 6, rows * (cell + head + 6) + 6), (250, 248, 244))
    draw = ImageDraw.Draw(sheet)
    for k, (label, tile) in enumerate(tiles):
        x, y = 6 + (k % columns) * (cell + 6), 6 + (k // columns) * (cell + head + 6)
        draw.text((x, y), label, fill=(30, 30, 30), font=font)
        im = Image.fromarray(tile[..., :3])
        im.thumbnail((cell, cell))
        sheet.paste(im, (x, y + head))
    return np.asarray(sheet)


def diverging(d: np.ndarray, scale: float) -> np.ndarray:
    """Signed values as colours: blue below 0, white at 0, red above, full at ``±scale``."""
    t = np.clip(d / max(scale, 1e-12), -1, 1)[..., None]
    white, red, blue = np.array([1.0, 1.0, 1.0]), np.array([0.70, 0.09, 0.17]), np.array([0.13, 0.40, 0.67])
    rgb = np.where(t >= 0, white + t * (red - white), white - t * (blue - white))
    return np.round(rgb * 255).astype(np.uint8)


def paintings_sheet(c: Comparison, cell: int = 384) -> np.ndarray:
    """The photo, both paintings, and where the paintings' lightness differs (b - a: blue darker,
    red lighter, full colour at 25 L*)."""
    import cv2

    def lightness(rgb):
        return cv2.cvtColor(np.ascontiguousarray(rgb[..., :3], np.float32) / 255, cv2.COLOR_RGB2Lab)[..., 0]

    photo = np.round(np.clip(c.photo, 0, 1) * 255).astype(np.uint8)
    dl = lightness(c.b.painting) - lightness(c.a.painting)
    return _labelled([("photo", photo), (f"a: {c.a.label}", c.a.painting), (f"b: {c.b.label}", c.b.painting),
                      ("lightness b - a (±25 L*)", diverging(dl, 25.0))], 4, cell)


def differences_sheet(c: Comparison, cell: int = 192, columns: int = 5) -> np.ndarray:
    """Each annotation's change b - a, red up and blue down, full colour at a quarter of its range."""
    tiles = [(f"{name}: max |d| {np.abs(d).max():.3g}", diverging(d, width / 4)) for name, d, width in c.differences()]
    return _labelled(tiles, columns, cell)


def _share(v: float | None) -> str:
    return "-" if v is None else f"{100 * v:.1f}%"


def summary(c: Comparison) -> str:
    """The rules whose firing changed most, and both critiques side by side."""
    lines = [f"a: {c.a.label}   b: {c.b.label}", "", "rules whose firing changed most (mean |b - a| of activation; "
             "share fired > 0.1 in a -> b):"]
    width = max([4] + [len(r["id"]) for r in c.rules[:TOP_RULES]])
    for r in c.rules[:TOP_RULES]:
        if r["change"] <= 0:
            break
        share = f"{_share(r['share_a'])} -> {_share(r['share_b'])}"
        only = f"  (only in {r['only']})" if r["only"] else ""
        lines.append(f"  {r['id']:<{width}}  {r['change']:.3f}  {share}{only}")
    lines += ["", "critique (painting's figure, a -> b):"]
    b_checks = {ch.name: ch for ch in c.b.checks}
    for ch in c.a.checks:
        other = b_checks.get(ch.name)
        after = "-" if other is None else f"{other.painting:g} {'ok' if other.ok else 'NOT MET'}"
        lines.append(f"  {ch.name}: {ch.painting:g} {'ok' if ch.ok else 'NOT MET'} -> {after}")
    lines.append(f"\nstrokes: {len(c.a.strokes.strokes):,} -> {len(c.b.strokes.strokes):,}; critique checks met: "
                 f"{sum(ch.ok for ch in c.a.checks)}/{len(c.a.checks)} -> {sum(ch.ok for ch in c.b.checks)}/"
                 f"{len(c.b.checks)}")
    return "\n".join(lines)
