"""Hand-drawn masks of shared photos (tests/fixtures/masks/*.yaml) against the automatic
object map: IoU per region and the eye-position error in % of the inter-ocular distance."""
from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import yaml

MASKS = Path(__file__).parent / "fixtures" / "masks"
REGIONS = ("skin", "hair", "background")


def hand_map(spec: dict, shape: tuple[int, int]) -> np.ndarray:
    """Codes as the object map's (0 background, 1 skin, 2 hair, 3 the rest of the figure)."""
    h, w = shape
    out = np.zeros(shape, np.uint8)
    for name, code in (("figure", 3), ("hair", 2), ("skin", 1)):
        for poly in spec.get(name, []):
            pts = np.round(np.array(poly, np.float64) / 100 * [w - 1, h - 1]).astype(np.int32)
            cv2.fillPoly(out, [pts], code)
    return out


def measure(spec: dict, objects: np.ndarray, eyes: list[tuple[float, float]]) -> dict:
    """IoU of skin, hair and background (None where the hand mask holds < 2% of that region),
    and the worst hand-marked eye's distance to the nearest found eye, in % of the
    inter-ocular distance (None when no eye was found)."""
    shape = objects.shape
    hand = hand_map(spec, shape)
    auto = np.select([objects == 0, np.isin(objects, (1, 4, 5)), objects == 2], [0, 1, 2], 3)
    out = {}
    for code, name in ((1, "skin"), (2, "hair"), (0, "background")):
        a, b = auto == code, hand == code
        out[name] = None if b.mean() < 0.02 else float((a & b).sum() / max((a | b).sum(), 1))
    h, w = shape
    marked = [np.array(e, float) / 100 * [w - 1, h - 1] for e in spec["eyes"]]
    iod = (float(np.linalg.norm(marked[1] - marked[0])) if len(marked) >= 2
           else spec["iod"] / 100 * (w - 1))
    if eyes:
        found = np.array(eyes, float)
        out["eye_error"] = max(float(np.min(np.linalg.norm(found - m, axis=1))) for m in marked) / iod * 100
    else:
        out["eye_error"] = None
    return out


def specs() -> list[dict]:
    return [yaml.safe_load(p.read_text()) for p in sorted(MASKS.glob("*.yaml"))]
