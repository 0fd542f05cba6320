"""Pictures of the analysis for people: the maps as PNG-ready RGB arrays, and a contact sheet.

Views (after the paper's Fig. 1): the source, the 3-tone gross map, the 9-value fine map,
the object map with the centre of interest, the six tone types, the orientation field, the
facial planes with the light direction, and the palette swatches.
"""
from __future__ import annotations

import cv2
import numpy as np

from ..files import colour_map
from .analysis import Analysis
from .plan import hex_rgb

OBJECT_COLOURS = np.array([[70, 70, 78], [232, 182, 150], [110, 70, 35], [70, 100, 190], [40, 220, 90],
                           [220, 40, 60]], np.uint8)


def _u8(x: np.ndarray) -> np.ndarray:
    return np.round(np.clip(x, 0, 1) * 255).astype(np.uint8)


def _grey(x: np.ndarray) -> np.ndarray:
    g = _u8(x)
    return np.dstack([g, g, g])


def gross_view(a: Analysis) -> np.ndarray:
    """The three masses painted with their own mean value."""
    g = a.percepts["gross_tone"].astype(int)
    means = np.array([a.percepts["value"][g == m].mean() if (g == m).any() else 0 for m in range(3)])
    return _grey(means[g])


def fine_view(a: Analysis) -> np.ndarray:
    return _grey(a.percepts["class_value"])


def objects_view(a: Analysis) -> np.ndarray:
    img = OBJECT_COLOURS[a.percepts["object"].astype(int)].copy()
    _mark_coi(img, a)
    return img


def _mark_coi(img: np.ndarray, a: Analysis) -> None:
    h, w = img.shape[:2]
    c = a.plan["centre_of_interest"]
    x, y = int(round(c["x"] * (w - 1))), int(round(c["y"] * (h - 1)))
    r = max(6, w // 40)
    cv2.circle(img, (x, y), r, (255, 255, 0), max(2, w // 300))
    cv2.line(img, (x - 2 * r, y), (x + 2 * r, y), (255, 255, 0), max(1, w // 400))
    cv2.line(img, (x, y - 2 * r), (x, y + 2 * r), (255, 255, 0), max(1, w // 400))


def coi_view(a: Analysis) -> np.ndarray:
    img = colour_map(a.percepts["importance"])
    _mark_coi(img, a)
    return img


def tone_types_view(a: Analysis) -> np.ndarray:
    """Six panels, 2 x 3: light, halftone, shadow / cast shadow, reflected light, highlight."""
    names = ["light", "halftone", "shadow", "cast_shadow", "reflected_light", "highlight"]
    panels = [label(colour_map(a.percepts[f"tone_{n}"]), n.replace("_", " ")) for n in names]
    return np.vstack([np.hstack(panels[:3]), np.hstack(panels[3:])])


def orientation_view(a: Analysis) -> np.ndarray:
    """Short strokes along the structure over the faded photo, longer where it is coherent."""
    img = (a.rgb * 0.45 * 255 + 0.55 * 255).astype(np.uint8).copy()
    h, w = img.shape[:2]
    step = max(6, max(h, w) // 64)
    th, co = a.percepts["orientation"], a.percepts["coherence"]
    for y in range(step // 2, h, step):
        for x in range(step // 2, w, step):
            L = 0.5 * step * (0.35 + 0.65 * float(co[y, x]))
            dx, dy = L * np.cos(th[y, x]), L * np.sin(th[y, x])
            cv2.line(img, (int(x - dx), int(y - dy)), (int(x + dx), int(y + dy)), (30, 30, 110), 1, cv2.LINE_AA)
    return img


def planes_view(a: Analysis) -> np.ndarray:
    """The facial planes: normals as colours over the faded photo (x red, y green, z blue),
    ticks along the stroke direction they ask for, and an arrow pointing to the light."""
    img = (a.rgb * 0.45 * 255 + 0.55 * 255).astype(np.float32)
    if a.planes is None or a.planes.weight.max() == 0:
        return img.astype(np.uint8)
    w8 = a.planes.weight[..., None]
    img = ((1 - 0.7 * w8) * img + 0.7 * w8 * (a.planes.normals * 0.5 + 0.5) * 255).astype(np.uint8).copy()
    h, w = img.shape[:2]
    step = max(6, max(h, w) // 64)
    th = a.percepts["plane_orientation"]
    for y in range(step // 2, h, step):
        for x in range(step // 2, w, step):
            if a.planes.weight[y, x] > 0.5:
                dx, dy = 0.45 * step * np.cos(th[y, x]), 0.45 * step * np.sin(th[y, x])
                cv2.line(img, (int(x - dx), int(y - dy)), (int(x + dx), int(y + dy)), (20, 20, 20), 1, cv2.LINE_AA)
    ys, xs = np.nonzero(a.planes.weight > 0.5)
    if xs.size:
        cx, cy = int(xs.mean()), int(ys.mean())
        lx, ly, _ = a.plan["face"]["light_direction"]
        r = 0.5 * (xs.max() - xs.min())
        tip = (int(cx + r * lx), int(cy + r * ly))
        cv2.arrowedLine(img, (cx, cy), tip, (255, 230, 0), max(2, w // 250), cv2.LINE_AA, tipLength=0.25)
    return img


def palette_view(a: Analysis, width: int = 600) -> np.ndarray:
    """One row per mass (and overall); swatch widths are the colours' shares."""
    rows = []
    for name in ("overall", "light", "halftone", "shadow"):
        sw = a.plan["palette"].get(name) or []
        row = np.full((60, width, 3), 255, np.uint8)
        x = 150
        total = sum(s["share"] for s in sw) or 1
        for s in sw:
            wpx = int(round((width - 150) * s["share"] / total))
            row[:, x:x + wpx] = np.round(np.array(hex_rgb(s["srgb"])) * 255)
            x += wpx
        cv2.putText(row, name, (8, 38), cv2.FONT_HERSHEY_SIMPLEX, 0.7, (0, 0, 0), 1, cv2.LINE_AA)
        rows.append(row)
    return np.vstack(rows)


def label(img: np.ndarray, text: str) -> np.ndarray:
    """The image with a white caption band on top."""
    h, w = img.shape[:2]
    band = max(22, w // 22)
    out = np.full((h + band, w, 3), 255, np.uint8)
    out[band:] = img
    cv2.putText(out, text, (6, int(band * 0.72)), cv2.FONT_HERSHEY_SIMPLEX, band / 34, (0, 0, 0), 1, cv2.LINE_AA)
    return out


def views(a: Analysis) -> dict[str, np.ndarray]:
    return {"source": _u8(a.rgb), "gross-tone": gross_view(a), "fine-tone": fine_view(a),
            "objects": objects_view(a), "centre-of-interest": coi_view(a), "tone-types": tone_types_view(a),
            "orientation": orientation_view(a), "facial-planes": planes_view(a), "palette": palette_view(a)}


def contact_sheet(v: dict[str, np.ndarray], cell: int = 360) -> np.ndarray:
    """All views, labelled, on one sheet (4 per row, each fitted into ``cell`` pixels)."""
    tiles = []
    for name, img in v.items():
        h, w = img.shape[:2]
        s = cell / max(h, w)
        small = cv2.resize(img, (max(1, int(w * s)), max(1, int(h * s))), interpolation=cv2.INTER_AREA)
        tile = np.full((cell, cell, 3), 255, np.uint8)
        tile[:small.shape[0], :small.shape[1]] = small
        tiles.append(label(tile, name.replace("-", " ")))
    while len(tiles) % 4:
        tiles.append(np.full_like(tiles[0], 255))
    return np.vstack([np.hstack(tiles[i:i + 4]) for i in range(0, len(tiles), 4)])

