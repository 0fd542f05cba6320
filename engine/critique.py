"""The painting measured against the knowledge: does it show what the rules say?

Each measurement is taken on the painting and, where the rule is about emphasis rather
than an absolute, on the photo the same way, so that what the photo already had is not
credited to the painting. Regions come from perception's percepts of the photo (the
centre of interest's importance, the tone masses, skin, background, the photo's edges);
the painting is compared at the working size. docs/critique.md gives the method.

- *detail* is band-pass energy of CIE L*: mean |L*(σ = 0.7 px) - L*(σ = 0.2% of the long side)|, the fine marks;
- *edge sharpness* is the mean gradient magnitude of L* along the photo's strong edges;
- *chroma* is CIE C*; *temperature* the projection of a*, b* on the warm axis.
"""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from .colour import WARM_AXIS
from .perception.objects import SKIN

#: Regions smaller than this share of the picture are too small to measure; the check is left out.
MIN_SHARE = 0.005
#: The light and shadow masses are measured this far (thousandths of the long side) inside their boundary.
INSET = 6


@dataclass(frozen=True)
class Check:
    name: str
    checks: str           # the rule or fact it checks
    photo: float | None   # the same measurement on the photo (None where it means nothing)
    painting: float
    target: str           # what the knowledge asks, in words
    ok: bool

    def as_dict(self) -> dict:
        return {"name": self.name, "checks": self.checks, "photo": self.photo, "painting": self.painting,
                "target": self.target, "ok": self.ok}


def _lab(rgb: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(np.ascontiguousarray(rgb, np.float32), cv2.COLOR_RGB2Lab)


def detail(lightness: np.ndarray) -> np.ndarray:
    """Band-pass energy of L* per pixel (fine marks and texture, not the big shapes)."""
    long = max(lightness.shape)
    fine = cv2.GaussianBlur(lightness, (0, 0), 0.7)
    broad = cv2.GaussianBlur(lightness, (0, 0), max(1.5, 0.002 * long))
    return np.abs(fine - broad)


def sharpness(lightness: np.ndarray) -> np.ndarray:
    gx = cv2.Sobel(lightness, cv2.CV_32F, 1, 0, ksize=3) / 8
    gy = cv2.Sobel(lightness, cv2.CV_32F, 0, 1, ksize=3) / 8
    return np.hypot(gx, gy)


def _mean(a: np.ndarray, mask: np.ndarray) -> float | None:
    return float(a[mask].mean()) if np.count_nonzero(mask) >= MIN_SHARE * mask.size else None


def _ratio(a: float | None, b: float | None) -> float | None:
    return None if a is None or b is None or b <= 1e-9 else a / b


#: Likeness: the feature landmarks of the painting's face within this share of the inter-ocular distance.
LIKENESS = 0.02
#: The least chroma (CIELAB C*) of the photo's face for its shadows to have colour to grey (a greyscale print has none).
COLOURED = 2.0


def critique(photo_rgb: np.ndarray, painting_rgb: np.ndarray, percepts: dict[str, np.ndarray], plan: dict,
             *, likeness: bool | None = None) -> list[Check]:
    """Every check that the regions allow, painting against photo (both float sRGB, the
    working size; ``percepts`` and ``plan`` from perception of the photo). ``likeness``
    (default: when the face mesh is installed) adds the face mesh's checks."""
    h, w = photo_rgb.shape[:2]
    if painting_rgb.shape[:2] != (h, w):
        painting_rgb = cv2.resize(np.ascontiguousarray(painting_rgb, np.float32), (w, h), interpolation=cv2.INTER_AREA)
    photo, paint = _lab(photo_rgb), _lab(painting_rgb)
    d_photo, d_paint = detail(photo[..., 0]), detail(paint[..., 0])
    skin = np.round(percepts["object"]) == SKIN  # skin proper: the eyes and lips are features, not planes
    # its planes: the features drawn on them (percept feature) are drawing, not the planes' detail
    planes = skin & (np.asarray(percepts.get("feature", np.zeros((h, w), np.float32))) < 0.5)
    background = percepts["background"] > 0.5
    figure = ~background
    near = (percepts["importance"] > 0.5) & figure
    far = (percepts["importance"] < 0.2) & figure
    # inside the masses: the light-shadow boundary itself is an edge, not texture
    inner = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (2 * INSET * max(h, w) // 1000 + 1,) * 2)
    light, shadow = (cv2.erode((skin & (percepts[t] > 0.5)).astype(np.uint8), inner).astype(bool)
                     for t in ("tone_light", "tone_shadow"))
    out: list[Check] = []

    def relative(name, checks, a, b, target, test):
        """painting's a/b ratio against the photo's, as one check."""
        rp, rq = _ratio(_mean(d_photo, a), _mean(d_photo, b)), _ratio(_mean(d_paint, a), _mean(d_paint, b))
        if rp is not None and rq is not None:
            out.append(Check(name, checks, round(rp, 3), round(rq, 3), target, bool(test(rq / rp, rq))))

    relative("detail at the centre of interest / elsewhere on the figure", "detail-at-centre (§6)", near, far,
             "painting's ratio >= 1.5 x the photo's", lambda rel, _: rel >= 1.5)
    relative("detail in the face's shadow / its light", "no-detail-in-shadow (§3)", shadow & planes, light & planes,
             "painting's ratio <= 0.7 x the photo's", lambda rel, _: rel <= 0.7)
    relative("detail of the background / the figure", "background-recedes (§8)", background, figure,
             "painting's ratio < 1 and below the photo's", lambda rel, r: r < 1 and rel < 1)

    c_photo, c_paint = np.hypot(photo[..., 1], photo[..., 2]), np.hypot(paint[..., 1], paint[..., 2])
    sp, lp = _mean(c_paint, shadow), _mean(c_paint, light)
    if sp is not None and lp is not None:
        photo_sp, photo_lp = _mean(c_photo, shadow), _mean(c_photo, light)
        if max(photo_sp, photo_lp) >= COLOURED:
            out.append(Check("chroma in the face's shadow - its light (C*)", "grey-the-shadows (§2, §3)",
                             round(photo_sp - photo_lp, 2), round(sp - lp, 2), "painting's < 0", sp < lp))

    t_photo, t_paint = photo[..., 1:] @ WARM_AXIS, paint[..., 1:] @ WARM_AXIS
    sign = {"warm": 1, "cool": -1, "neutral": 0}[plan["colour"]["light_temperature"]]
    st, lt = _mean(t_paint, shadow), _mean(t_paint, light)
    if sign and st is not None and lt is not None:
        split = lt - st
        word = "warmer" if sign > 0 else "cooler"
        out.append(Check(f"temperature of the face's light - its shadow (light {plan['colour']['light_temperature']})",
                         "warm-light-cool-shadow (§2)", round(_mean(t_photo, light) - _mean(t_photo, shadow), 2),
                         round(split, 2), f"light {word} than shadow", sign * split > 0))

    t1, t2 = plan["value_plan"]["thresholds"]
    lo, hi = plan["value_plan"].get("painted_range", (0.0, 1.0))
    cuts = [100 * (lo + (hi - lo) * t) for t in (t1, t2)]

    def top_share(lab):
        groups = np.digitize(lab[..., 0].ravel(), cuts)
        return float(np.bincount(groups, minlength=3).max() / groups.size)

    top = top_share(paint)
    out.append(Check("share of the dominant value (dark, middle or light)", "unequal-dominant-value (§1)",
                     round(top_share(photo), 3), round(top, 3), "painting's >= 2/3", top >= 2 / 3))

    lit = skin & (percepts["tone_light"] > 0.5)
    if np.count_nonzero(lit) >= MIN_SHARE * lit.size:
        sigma = max(1.0, 0.006 * max(h, w))
        darker = (cv2.GaussianBlur(photo[..., 0], (0, 0), sigma) - cv2.GaussianBlur(paint[..., 0], (0, 0), sigma)) > 15
        share = float(darker[lit].mean())
        out.append(Check("share of the lit skin painted > 15 L* darker than the photo", "respect for the sitter",
                         None, round(share, 4), "<= 0.02", share <= 0.02))
        from skimage.color import deltaE_ciede2000

        de = float(deltaE_ciede2000(np.median(photo[lit], axis=0), np.median(paint[lit], axis=0)))
        out.append(Check("lit skin's median colour, ΔE2000 from the photo's", "skin tone kept", None, round(de, 2),
                         "<= 6", de <= 6))

    strong = percepts["edge_strength"] > 0.3
    s_photo, s_paint = sharpness(photo[..., 0]), sharpness(paint[..., 0])
    rp = _ratio(_mean(s_photo, strong & near), _mean(s_photo, strong & far))
    rq = _ratio(_mean(s_paint, strong & near), _mean(s_paint, strong & far))
    if rp is not None and rq is not None:
        out.append(Check("edge sharpness near the centre of interest / far from it", "sharp-at-centre (§4, §6)",
                         round(rp, 3), round(rq, 3), "painting's ratio above the photo's", rq > rp))
    from .perception import face_mesh

    if likeness or (likeness is None and face_mesh.available()):
        out += _likeness(photo_rgb, painting_rgb, face_mesh)
    return out


def of_painting(analysis, image: np.ndarray, *, likeness: bool | None = None) -> list[Check]:
    """:func:`critique` of a painting (uint8 RGB or RGBA, as rendered) of the photo ``analysis`` perceived."""
    return critique(analysis.rgb, image[..., :3].astype(np.float32) / 255, analysis.percepts, analysis.plan,
                    likeness=likeness)


def _likeness(photo_rgb, painting_rgb, face_mesh) -> list[Check]:
    """The face mesh on the painting: is the face found where the photo's is, and how far do
    its feature landmarks (brows, eyes, nose, lips, jaw) lie from the photo's?"""
    def eight(rgb):
        return np.ascontiguousarray(np.round(np.clip(rgb[..., :3], 0, 1) * 255).astype(np.uint8))

    found = face_mesh.likeness(eight(photo_rgb), eight(painting_rgb))
    if not found.get("photo_face"):
        return []
    out = [Check("the face mesh finds the painting's face (1) as it finds the photo's", "likeness (§6)", 1.0,
                 1.0 if found["painting_face"] else 0.0, "1", bool(found["painting_face"]))]
    if found["painting_face"]:
        # the photo's column: the photo moved by a pixel, the mesh's own spread on it
        e, spread = found["median_error"], found["photo_spread"]
        target = f"<= {LIKENESS}" + (" (a one-pixel move of the photo loses its face)" if spread is None else
                                     "" if spread <= LIKENESS else " (the mesh's own spread here is larger)")
        out.append(Check("feature landmarks' median distance from the photo's / inter-ocular distance",
                         "likeness (§6)", spread, e, target, e <= LIKENESS))
    return out


def table(checks: list[Check]) -> str:
    rows = [("check", "rule or fact", "photo", "painting", "the knowledge asks", "")]
    for c in checks:
        rows.append((c.name, c.checks, "" if c.photo is None else f"{c.photo:g}", f"{c.painting:g}", c.target,
                     "ok" if c.ok else "NOT MET"))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    lines = ["  ".join(v.ljust(widths[i]) for i, v in enumerate(r)).rstrip() for r in rows]
    lines.insert(1, "  ".join("-" * wd for wd in widths))
    met = sum(c.ok for c in checks)
    return "\n".join(lines + ["", f"{met} of {len(checks)} checks met"])
