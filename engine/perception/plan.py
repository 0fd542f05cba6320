"""The pre-analysis plan: dominant value and colour, the colour-temperature plan, palettes
per mass and the edge plan — a readable YAML file the user may edit and pass back."""
from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import yaml

from ..errors import KbpaintError
from ..files import write_atomic
from .settings import Perception
from .tone import MASS_NAMES, ValuePlan

EDITABLE = ("value_plan.thresholds", "value_plan.painted_range", "colour.light_temperature", "edge_plan.gain",
            "palette")


def palette(rgb: np.ndarray, mask: np.ndarray, k: int, *, seed: int = 0, max_samples: int = 20000) -> list[dict]:
    """``k`` colours sampled from the masked pixels by k-means in CIELAB, largest share first."""
    pix = rgb[mask]
    if len(pix) == 0:
        return []
    rng = np.random.default_rng(seed)
    if len(pix) > max_samples:
        pix = pix[rng.choice(len(pix), max_samples, replace=False)]
    lab = cv2.cvtColor(pix.reshape(-1, 1, 3).astype(np.float32), cv2.COLOR_RGB2Lab).reshape(-1, 3)
    q = np.round(lab).astype(np.int64)  # the distinct colours (to 1 unit), each packed into one integer
    k = int(min(k, len(np.unique((q[:, 0] << 20) | ((q[:, 1] + 512) << 10) | (q[:, 2] + 512)))))
    cv2.setRNGSeed(seed)
    crit = (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 30, 0.1)
    _, labels, centres = cv2.kmeans(lab, k, None, crit, 3, cv2.KMEANS_PP_CENTERS)
    shares = np.bincount(labels.ravel(), minlength=k) / len(labels)
    rgb_c = cv2.cvtColor(centres.reshape(-1, 1, 3).astype(np.float32), cv2.COLOR_Lab2RGB).reshape(-1, 3)
    out = []
    for i in np.argsort(-shares):
        r, g, b = (int(round(float(np.clip(c, 0, 1)) * 255)) for c in rgb_c[i])
        out.append({"srgb": f"#{r:02x}{g:02x}{b:02x}", "lab": [round(float(v), 1) for v in centres[i]],
                    "share": round(float(shares[i]), 3)})
    return out


def hex_rgb(text: str) -> tuple[float, float, float]:
    """``#rrggbb`` (as the plan's swatches are written) as sRGB 0..1; ValueError otherwise."""
    h = text[1:] if text.startswith("#") else text
    if len(h) != 6 or any(c not in "0123456789abcdefABCDEF" for c in h):
        raise ValueError(f"expected a colour as #rrggbb, got '{text}'")
    return tuple(int(h[i:i + 2], 16) / 255 for i in (0, 2, 4))


def palette_rgb(plan: dict, name: str) -> list[tuple[float, float, float]]:
    """The sRGB colours of one of the plan's palettes (``overall``, ``shadow``, ``halftone``, ``light``)."""
    return [hex_rgb(s["srgb"]) for s in (plan.get("palette") or {}).get(name) or []]


def temperature_plan(temperature: np.ndarray, tones: dict[str, np.ndarray], mask: np.ndarray,
                     greyscale: bool, *, margin: float, warm_above: float) -> dict:
    """Is the light warm or cool (hence the shadows the other)? From the lit surface's hue:
    warm when the light is ``margin`` warmer than the shadow or warmer than ``warm_above``,
    cool when it is ``margin`` cooler, else neutral."""
    w_light = tones["light"] * mask
    w_shadow = tones["shadow"] * mask
    light = float((temperature * w_light).sum() / max(w_light.sum(), 1e-6))
    shadow = float((temperature * w_shadow).sum() / max(w_shadow.sum(), 1e-6))
    if greyscale:
        kind = "neutral"
    else:
        kind = ("warm" if light > shadow + margin or light > warm_above
                else "cool" if light < shadow - margin else "neutral")
    opposite = {"warm": "cool", "cool": "warm", "neutral": "neutral"}[kind]
    return {"light_temperature": kind, "shadow_temperature": opposite,
            "light_mean": round(light, 3), "shadow_mean": round(shadow, 3)}


def make_plan(vp: ValuePlan, rgb: np.ndarray, gross: np.ndarray, figure: np.ndarray, surface: np.ndarray,
              temperature: np.ndarray, tones: dict[str, np.ndarray], squinted: np.ndarray, greyscale: bool,
              coi: dict, notes: list[str], settings: Perception, seed: int = 0) -> dict:
    fig_vals = squinted[figure] if figure.any() else squinted.ravel()
    contrast = float(np.std(fig_vals))
    k_all, k_mass = int(round(settings.palette_colours)), int(round(settings.mass_palette_colours))
    overall = palette(rgb, figure if figure.any() else np.ones(figure.shape, bool), k_all, seed=seed)
    return {
        "value_plan": {"thresholds": [round(t, 4) for t in vp.thresholds],
                       "painted_range": [round(v, 4) for v in vp.painted_range], "key": vp.key,
                       "dominant": vp.dominant, "shares": {k: round(v, 3) for k, v in vp.shares.items()}},
        "colour": {"dominant": overall[0]["srgb"] if overall else None,
                   **temperature_plan(temperature, tones, surface, greyscale, margin=settings.warm_light_margin,
                                      warm_above=settings.warm_light_above)},
        "palette": {"overall": overall,
                    **{name: palette(rgb, (gross == m) & figure, k_mass, seed=seed)
                       for m, name in enumerate(MASS_NAMES)}},
        "edge_plan": {"contrast": round(contrast, 4),
                      "gain": round(float(np.clip(contrast / settings.edge_contrast_norm, 0.5, 1.5)), 3)},
        "centre_of_interest": coi,
        "notes": notes,
    }


def plan_text(plan: dict) -> str:
    """The plan as the YAML file 'kbpaint analyze' writes."""
    head = ("# kbpaint analysis plan. Edit and pass back with --plan; read back: "
            + ", ".join(EDITABLE) + ".\n")
    return head + yaml.safe_dump(plan, sort_keys=False, allow_unicode=True, default_flow_style=None)


def write_plan(path: str | Path, plan: dict) -> None:
    write_atomic(path, plan_text(plan).encode())


def read_plan(path: str | Path) -> dict:
    """The editable parts of a plan file, checked (types, ranges, hex colours) before any use."""
    from ..files import read_text

    path = Path(path)
    text = read_text(path, "plan file")
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f":{mark.line + 1}:{mark.column + 1}" if mark else ""
        raise KbpaintError(f"{path}{where}: not a valid YAML plan ({getattr(exc, 'problem', exc)})") from None
    except (RecursionError, ValueError) as exc:
        raise KbpaintError(f"{path}: not a usable YAML plan ({type(exc).__name__})") from None
    if not isinstance(data, dict):
        raise KbpaintError(f"{path}: a plan is a mapping (as 'kbpaint analyze' writes it)")

    def section(name):
        value = data.get(name)
        if value is not None and not isinstance(value, dict):
            raise KbpaintError(f"{path}: {name} must be a mapping, got {type(value).__name__}")
        return value or {}

    def pair(v):
        return (isinstance(v, list) and len(v) == 2
                and all(isinstance(x, (int, float)) and not isinstance(x, bool) and np.isfinite(x) for x in v))

    out = {}
    t = section("value_plan").get("thresholds")
    if t is not None:
        if not (pair(t) and 0 < t[0] < t[1] < 1):
            raise KbpaintError(f"{path}: value_plan.thresholds must be two increasing values in (0, 1), got {t}")
        out["thresholds"] = (float(t[0]), float(t[1]))
    pr = section("value_plan").get("painted_range")
    if pr is not None:
        if not (pair(pr) and 0 <= pr[0] < pr[1] <= 1):
            raise KbpaintError(f"{path}: value_plan.painted_range must be two increasing values in [0, 1], got {pr}")
        out["painted_range"] = (float(pr[0]), float(pr[1]))
    lt = section("colour").get("light_temperature")
    if lt is not None:
        if lt not in ("warm", "cool", "neutral"):
            raise KbpaintError(f"{path}: colour.light_temperature is warm, cool or neutral, got {lt!r}")
        out["light_temperature"] = lt
    gain = section("edge_plan").get("gain")
    if gain is not None:
        if isinstance(gain, bool) or not isinstance(gain, (int, float)) or not 0 < gain <= 3:
            raise KbpaintError(f"{path}: edge_plan.gain must be a number in (0, 3], got {gain!r}")
        out["edge_gain"] = float(gain)
    if "palette" in data:
        out["palette"] = _checked_palette(path, data["palette"])
    return out


def _checked_palette(path: Path, palette) -> dict:
    """A plan's palettes: a mapping of overall / shadow / halftone / light to lists of swatches
    with an ``srgb`` colour as #rrggbb."""
    if not isinstance(palette, dict):
        raise KbpaintError(f"{path}: palette must be a mapping of overall, shadow, halftone and light")
    for name, swatches in palette.items():
        if name not in ("overall", *MASS_NAMES):
            raise KbpaintError(f"{path}: palette.{name}: expected one of overall, {', '.join(MASS_NAMES)}")
        if not isinstance(swatches, list) or len(swatches) > 64:
            raise KbpaintError(f"{path}: palette.{name} must be a list of at most 64 swatches")
        for i, sw in enumerate(swatches):
            colour = sw.get("srgb") if isinstance(sw, dict) else None
            try:
                hex_rgb(colour if isinstance(colour, str) else "")
            except ValueError:
                raise KbpaintError(f"{path}: palette.{name}[{i}].srgb must be a colour as #rrggbb, got {colour!r}") from None
    return palette
