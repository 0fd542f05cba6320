"""The object map: background, skin, hair, clothes, eyes and lips, hand-made or automatic.

Hand-made maps are 8-bit greyscale PNGs, the size of the photo, whose grey level is
40 x the class code (0 background, 40 skin, 80 hair, 120 clothes, 160 eyes, 200 lips;
the nearest code is taken). The automatic map needs only OpenCV: Haar cascades find
the face (frontal, then profile, then on the photo turned for a leaning head) and the
eyes; GrabCut, seeded from the face, separates the figure; a skin-colour model from the
middle of the face finds the skin; what is neither is hair above the chin and clothes
below. Its limits: one face (the largest), a leaning face's regions taken upright, no
face found in heavy shadow or extreme angles (then the figure is GrabCut from the
central region and skin a generic range), and hair or clothes of skin colour read as skin.
With the optional mesh backend (:mod:`.face_mesh`) the figure, the face and its eyes and
lips come from mediapipe's models instead (docs/faces.md).
"""
from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

from ..errors import KbpaintError
from .face import Face

BACKGROUND, SKIN, HAIR, CLOTHES, EYES, LIPS = range(6)
#: The largest feature (a share of the face box) that the skin colour leaves out and that is still the face's.
FEATURE_SHARE = 0.04
NAMES = ("background", "skin", "hair", "clothes", "eyes", "lips")
LEVEL = 40


def read_object_map(path: str | Path, shape: tuple[int, int]) -> np.ndarray:
    """A hand-made object map, checked against the photo's size (height, width)."""
    from ..files import read_bytes

    path = Path(path)
    img = cv2.imdecode(np.frombuffer(read_bytes(path, "map"), np.uint8), cv2.IMREAD_GRAYSCALE | cv2.IMREAD_IGNORE_ORIENTATION)
    if img is None:
        raise KbpaintError(f"{path}: not a readable PNG object map")
    if img.shape != tuple(shape):
        raise KbpaintError(f"{path}: object map is {img.shape[1]}x{img.shape[0]}, the photo {shape[1]}x{shape[0]}",
                           hint="draw the map on the photo at its full size")
    return np.clip(np.round(img / LEVEL), 0, len(NAMES) - 1).astype(np.uint8)


def encode_object_map(objects: np.ndarray) -> np.ndarray:
    """The PNG encoding of an object map (grey level = 40 x code)."""
    return (objects.astype(np.uint8) * LEVEL).astype(np.uint8)


def _cascade(name: str) -> cv2.CascadeClassifier:
    c = cv2.CascadeClassifier(str(Path(cv2.data.haarcascades) / name))
    if c.empty():
        raise KbpaintError(f"OpenCV's {name} is missing from this installation")
    return c


DETECT_SIDE = 480  # faces are found on a copy this size (long side), then scaled back
#: The head leans (degrees) tried, the copy turned upright, when no face is found as the photo stands.
ROLLS = (-30.0, 30.0)
#: The least face (share of the copy's long side) a turned copy is believed for; a leaning head is a portrait's own.
ROLLED_FACE = 0.15
GRABCUT_SIDE = 200  # the figure is separated on a copy this size
GROUND_APART = 10   # CIELAB distance below which hair and background colours cannot be told apart
HAIR_APART = 40     # the farthest (8-bit CIELAB) a colour lies from the hair's and is still read as hair
HAIR_SHARE = 0.25   # the least share of the band above the face a colour covers to be taken for the hair
TEXTURE_SCALE = 0.01  # the fine texture that tells hair from a plain ground, share of the face's width
PLAIN_GROUND = 2.0   # 8-bit L, RMS: a ground whose texture (median along the frame) is below this is plain
UNDER_CHIN = 0.1     # the chin turns under this share of the face's height above its lowest row
TEXTURED_OVER = 4.0  # texture this many times the plain ground's is the figure's
SHADOWED_MATCH = 16.0  # below the chin, skin darker than the face's middle lies this near its colour (Mahalanobis, squared)
SHADOWED_WARMTH = 0.5  # ... and at least this share of the face's own warmth along its hue
SHADOWED_REACH = 1.5  # ... within this many face heights below the chin (the neck and chest)


def detect_faces(grey: np.ndarray) -> list[Face]:
    """Faces, largest first: frontal, else profile (both ways); eyes within each."""
    s = min(1.0, DETECT_SIDE / max(grey.shape))
    small = cv2.resize(grey, (max(1, round(grey.shape[1] * s)), max(1, round(grey.shape[0] * s))),
                       interpolation=cv2.INTER_AREA) if s < 1 else grey
    small = cv2.equalizeHist(small)
    faces = _detect(small) or _detect_leaning(small)
    for f in faces:
        f.box = tuple(int(round(v / s)) for v in f.box)
        f.eyes = [(ex / s, ey / s) for ex, ey in f.eyes]
    return faces


def _detect_leaning(g: np.ndarray) -> list[Face]:
    """Faces on ``g`` turned by each of :data:`ROLLS` (a head leaning, which the cascades,
    trained on upright faces, miss), at least :data:`ROLLED_FACE` of its long side; each box
    and eye brought back to ``g``'s frame (the box upright, the same size, around the face's
    centre), the lean in ``roll``. Of the leans that find one, the one whose largest face
    shows the more eyes (a face turned the wrong way shows none), then the larger."""
    h, w = g.shape
    least = ROLLED_FACE * max(h, w)
    leans = []
    for roll in ROLLS:
        turn = cv2.getRotationMatrix2D((w / 2, h / 2), roll, 1.0)
        back = cv2.invertAffineTransform(turn)
        found = [f for f in _detect(cv2.warpAffine(g, turn, (w, h), borderMode=cv2.BORDER_REPLICATE))
                 if f.box[2] >= least]
        for f in found:
            x, y, fw, fh = f.box
            cx, cy = back @ (x + fw / 2, y + fh / 2, 1.0)
            f.box = (int(round(cx - fw / 2)), int(round(cy - fh / 2)), fw, fh)
            f.eyes = [tuple(float(c) for c in back @ (ex, ey, 1.0)) for ex, ey in f.eyes]
            f.roll = roll
        if found:
            leans.append(found)
    return max(leans, key=lambda found: (len(found[0].eyes), found[0].box[2] * found[0].box[3]), default=[])


def find_faces(rgb8: np.ndarray, backend: str = "opencv") -> list[Face]:
    """Faces, largest first, by the ``opencv`` or the ``mesh`` backend; the mesh misses true
    profiles, so when it finds nothing the Haar cascades look."""
    faces: list[Face] = []
    if backend == "mesh":
        from . import face_mesh

        faces = face_mesh.detect(rgb8)
    return faces or detect_faces(cv2.cvtColor(rgb8, cv2.COLOR_RGB2GRAY))


def _detect(g: np.ndarray) -> list[Face]:
    min_size = max(24, int(0.06 * max(g.shape)))
    found = [Face(tuple(int(v) for v in b)) for b in
             _cascade("haarcascade_frontalface_default.xml").detectMultiScale(g, 1.1, 5, minSize=(min_size, min_size))]
    if not found:
        prof = _cascade("haarcascade_profileface.xml")
        for flipped in (False, True):
            img = g[:, ::-1] if flipped else g
            for x, y, w, h in prof.detectMultiScale(np.ascontiguousarray(img), 1.1, 4, minSize=(min_size, min_size)):
                x = g.shape[1] - x - w if flipped else x
                found.append(Face((int(x), int(y), int(w), int(h)), profile=True, facing=1 if flipped else -1))
    found.sort(key=lambda f: -f.box[2] * f.box[3])
    for f in found:
        f.eyes = _eyes(g, f.box)
    return found


#: Where an eye is looked for in each half of a face box (shares of its width and height).
EYE_AT = ((0.3, 0.38), (0.7, 0.38))


def _eyes(g: np.ndarray, box) -> list[tuple[float, float]]:
    """A face's eyes, image-left first: at most one in each half of its ``box`` (an eye found
    twice, or a nose bridge beside it, is not a second eye), the one nearest
    :data:`EYE_AT` of those the eyeglasses cascade finds there, else of the plain eye cascade's."""
    x, y, w, h = box
    roi = g[y:y + h // 2 + h // 8, x:x + w]
    least = (max(8, w // 10),) * 2
    out: dict[int, tuple[float, float]] = {}
    for name in ("haarcascade_eye_tree_eyeglasses.xml", "haarcascade_eye.xml"):
        if len(out) == len(EYE_AT):  # both found already
            break
        seen = [(ex + ew / 2, ey + eh / 2) for ex, ey, ew, eh in _cascade(name).detectMultiScale(roi, 1.1, 4, minSize=least)]
        for side, (ax, ay) in enumerate(EYE_AT):
            here = [e for e in seen if (e[0] >= w / 2) == bool(side)]
            if side not in out and here:
                ex, ey = min(here, key=lambda e: np.hypot(e[0] - ax * w, e[1] - ay * h))
                out[side] = (x + ex, y + ey)
    return [out[side] for side in sorted(out)]


def _figure(rgb8: np.ndarray, face: Face | None) -> np.ndarray:
    """GrabCut of the figure, seeded from the face (or the central region), on a copy of
    :data:`GRABCUT_SIDE` pixels; the mask is brought back to full size along the photo's
    own edges (a guided filter)."""
    h, w = rgb8.shape[:2]
    s = min(1.0, GRABCUT_SIDE / max(h, w))
    small = cv2.resize(rgb8, (max(1, round(w * s)), max(1, round(h * s))), interpolation=cv2.INTER_AREA)
    sh, sw = small.shape[:2]
    mask = np.full((sh, sw), cv2.GC_PR_BGD, np.uint8)
    if face is not None:
        x, y, fw, fh = (v * s for v in face.box)
        x0, x1 = int(max(0, x - 1.3 * fw)), int(min(sw, x + 2.3 * fw))
        y0 = int(max(0, y - 0.7 * fh))
        mask[y0:, x0:x1] = cv2.GC_PR_FGD
        cx0, cx1 = int(x + 0.25 * fw), int(x + 0.75 * fw)
        mask[int(y + 0.2 * fh):int(y + 0.9 * fh), cx0:cx1] = cv2.GC_FGD
    else:
        mask[int(0.15 * sh):, int(0.2 * sw):int(0.8 * sw)] = cv2.GC_PR_FGD
        mask[int(0.4 * sh):int(0.8 * sh), int(0.4 * sw):int(0.6 * sw)] = cv2.GC_FGD
    b = max(1, int(0.02 * max(sh, sw)))
    mask[:b, :] = mask[:, :b] = mask[:, -b:] = cv2.GC_BGD
    bgd, fgd = np.zeros((1, 65), np.float64), np.zeros((1, 65), np.float64)
    cv2.setRNGSeed(0)
    cv2.grabCut(cv2.cvtColor(small, cv2.COLOR_RGB2BGR), mask, None, bgd, fgd, 3, cv2.GC_INIT_WITH_MASK)
    fig = np.isin(mask, (cv2.GC_FGD, cv2.GC_PR_FGD)).astype(np.float32)
    up = cv2.resize(fig, (w, h), interpolation=cv2.INTER_LINEAR)
    r = max(2, int(round(1.5 / s)))
    return cv2.ximgproc.guidedFilter(rgb8, up, r, 1e-2 * 255 * 255 / 64) > 0.5


def _hair_texture(rgb8: np.ndarray, figure: np.ndarray, face: Face) -> tuple[np.ndarray, bool] | None:
    """Where the photo is textured like the hair, on a plain ground, in the head's zone and the
    hair's colour: pale hair on a pale studio ground lies near it in colour, and near fair skin,
    but its strands and curls are textured where the ground (and such skin) is smooth.

    The texture is the fine detail's strength (lightness less its blur at
    :data:`TEXTURE_SCALE` of the face's width, RMS over three times that); the ground's is its
    median along the frame's edge off the figure, the hair's its median in the band above the
    face box. Textured is :data:`TEXTURED_OVER` times the ground's (at least 1). Returns where,
    outside the face, and whether the face's skin is smooth next to it (wrinkled skin is as
    textured as hair); None when the ground is not plain (above :data:`PLAIN_GROUND`) or the
    hair is not textured."""
    h, w = figure.shape
    x, y, fw, fh = face.box
    lab = cv2.cvtColor(rgb8, cv2.COLOR_RGB2Lab).astype(np.float32)
    s = max(1.0, TEXTURE_SCALE * fw)
    fine = lab[..., 0] - cv2.GaussianBlur(lab[..., 0], (0, 0), s)
    texture = np.sqrt(cv2.GaussianBlur(fine * fine, (0, 0), 3 * s))
    b = max(2, int(0.03 * max(h, w)))
    edge = np.ones((h, w), bool)
    edge[b:-b, b:-b] = False
    ground = edge & ~figure
    band = np.zeros((h, w), bool)
    band[max(0, int(y - 0.3 * fh)):max(0, y), max(0, int(x + 0.2 * fw)):int(x + 0.8 * fw)] = True
    band &= figure
    if ground.sum() < 20 or band.sum() < 20:
        return None
    plain = float(np.median(texture[ground]))
    over = TEXTURED_OVER * max(plain, 1.0)
    if plain > PLAIN_GROUND or np.median(texture[band]) < over:
        return None
    k = max(3, int(3 * s) | 1)
    textured = cv2.morphologyEx((texture > over).astype(np.uint8), cv2.MORPH_CLOSE,
                                np.ones((2 * k + 1, 2 * k + 1), np.uint8))
    textured = cv2.erode(textured, np.ones((k, k), np.uint8)).astype(bool)  # the blur's spill onto the ground taken back
    textured &= _near_hair(lab, band)[2]
    textured &= _head_zone((h, w), face) & ~_face_ellipse((h, w), face, 0.9)
    return textured, bool(np.median(texture[_face_ellipse((h, w), face, 0.8)]) < over)


def _joined(patches: np.ndarray, seeds: np.ndarray) -> np.ndarray:
    """The pieces of ``patches`` and ``seeds`` together (8-connected) that hold a seed."""
    _, pieces = cv2.connectedComponents((patches | seeds).astype(np.uint8), connectivity=8)
    joined = np.unique(pieces[seeds])
    return np.isin(pieces, joined[joined > 0])


def _near_hair(lab: np.ndarray, seen: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The hair's colour (the median where it is ``seen``), each pixel's CIELAB distance to it,
    and where that is near enough to be hair: within 2.5 times the seen hair's own median
    spread, at least 14, at most :data:`HAIR_APART`."""
    ref = np.median(lab[seen], axis=0)
    d = np.linalg.norm(lab - ref, axis=2)
    return ref, d, d < max(14.0, min(2.5 * float(np.median(d[seen])), HAIR_APART))


def _skin(rgb8: np.ndarray, face: Face | None, greyscale: bool) -> tuple[np.ndarray, np.ndarray | None]:
    """Skin by colour, and where the colour is on the warm side of the face's own skin hue
    (None without a face or colour)."""
    ycc = cv2.cvtColor(rgb8, cv2.COLOR_RGB2YCrCb).astype(np.float32)
    h, w = rgb8.shape[:2]
    if face is None:
        cr, cb = ycc[..., 1], ycc[..., 2]
        return (cr > 135) & (cr < 180) & (cb > 85) & (cb < 135), None
    x, y, fw, fh = face.box
    middle = (slice(y + int(0.45 * fh), y + int(0.7 * fh)), slice(x + int(0.3 * fw), x + int(0.7 * fw)))
    core = ycc[middle].reshape(-1, 3)
    if greyscale:  # no colour: skin is the face's own range of values, near the face
        lo, hi = np.percentile(core[:, 0], [5, 95])
        return _face_ellipse((h, w), face, 1.6) & (ycc[..., 0] >= lo - 10) & (ycc[..., 0] <= hi + 10), None
    lab = cv2.cvtColor(rgb8, cv2.COLOR_RGB2Lab).astype(np.float32)
    ab = lab[..., 1:] - 128
    core_ab = ab[middle].reshape(-1, 2)
    chroma = np.hypot(core_ab[:, 0], core_ab[:, 1])
    # the skin proper of the core: its coloured pixels, not the glasses, shadows and highlights in it
    proper = chroma >= 0.5 * np.median(chroma)
    if proper.sum() < 16:
        proper[:] = True
    feats = core[proper, 1:]
    mean = feats.mean(axis=0)
    cov = np.cov(feats.T) + np.eye(2) * 2.0
    inv = np.linalg.inv(cov)
    d = ycc[..., 1:] - mean
    maha = np.einsum("...i,ij,...j->...", d, inv, d)
    # skin is warm: on the side of the skin's own hue, never a grey (a cool sweater, a hat's felt)
    hue = np.median(core_ab[proper], axis=0)
    strength = float(np.hypot(*hue))
    # seen a little blurred: a dark pixel's hue is noise, its neighbourhood's is not
    warmth = cv2.GaussianBlur(ab, (0, 0), max(1.0, 0.004 * max(h, w))) @ (hue / max(strength, 1e-6))
    # shadowed skin is greyer: a looser colour match inside the face's own ellipse
    skin = (((maha < 6.0) & (warmth > 0.25 * strength))
            | (_face_ellipse((h, w), face) & (maha < 30.0) & (ycc[..., 0] > 20) & (warmth > 0)))
    darker = ycc[..., 0] < np.median(core[proper, 0])
    rows = np.arange(h)[:, None]
    if face.landmarks is None:  # the mesh's oval holds the face's sides already
        # the sides, turned from the light, are darker and redder than the face's middle: in the
        # head beside the box (below its top, where hair falls over the forehead), a looser match
        # for what is darker than the middle and on the skin's own warm side
        skin |= _head((h, w), face) & darker & (rows > y) & (maha < 12.0) & (warmth > 0.6 * strength)
    # the neck and chest in shadow, under the chin and the collar, darker and greyer than the
    # face's middle: a looser match below the chin, still well on the skin's warm side, where
    # it joins the skin found
    chest = (rows >= _chin(face)) & (rows < _chin(face) + SHADOWED_REACH * fh)
    shadowed = chest & darker & (maha < SHADOWED_MATCH) & (warmth > SHADOWED_WARMTH * strength)
    skin = _joined(shadowed, skin)
    return skin, warmth > 0


def _features(skin: np.ndarray, inside: np.ndarray, largest: float) -> np.ndarray:
    """What ``skin`` leaves out ``inside`` the face that is a feature of it (brows, nostrils, an
    open mouth): the pieces smaller than ``largest`` pixels, not a hat or hair reaching in."""
    n, labels, stats, _ = cv2.connectedComponentsWithStats((inside & ~skin).astype(np.uint8), connectivity=8)
    small = np.flatnonzero(stats[:, cv2.CC_STAT_AREA] < largest)
    return np.isin(labels, small[small > 0])


def _hair(rgb8: np.ndarray, face: Face, skin: np.ndarray, figure: np.ndarray) -> np.ndarray:
    """Hair around a face found by colour, whether or not GrabCut took it into the figure
    (dark hair on a dark ground often is not): within a head-sized zone around the face,
    the pixels that are not skin, are near in CIELAB to the hair seen just above the face
    box (:func:`_hair_seen`) and are joined to it; off the figure, only those nearer to that
    hair than to the background."""
    h, w = skin.shape
    x, y, fw, fh = face.box
    yy, xx = np.ogrid[0:h, 0:w]
    zone = _head_zone((h, w), face) & ~skin & ~_face_ellipse((h, w), face)  # the face's own eyes, brows and lips are not hair
    above = zone & (yy < y) & (yy > y - 0.45 * fh) & (np.abs(xx - (x + fw / 2)) < 0.45 * fw)
    if above.sum() < 20:
        return np.zeros(skin.shape, bool)
    lab = cv2.cvtColor(rgb8, cv2.COLOR_RGB2Lab).astype(np.float32)
    above = _hair_seen(lab, above, face)
    ref, d, near = _near_hair(lab, above)
    ground = ~figure & ~zone
    if ground.sum() > 20:
        ground_ref = np.median(lab[ground], axis=0)
        if np.linalg.norm(ref - ground_ref) < GROUND_APART:  # hair the colour of the ground: only GrabCut's
            return zone & near & figure
        near &= figure | (d < np.linalg.norm(lab - ground_ref, axis=2))
    return _joined(zone & near, above & near)  # a patch of the ground in the hair's colour, apart from it, is not hair


def _hair_seen(lab: np.ndarray, above: np.ndarray, face: Face) -> np.ndarray:
    """The hair in the band ``above`` the face box: of its two main colours (k-means), the
    one lying nearer the face (the hair grows from the head, the background lies beyond it)
    among those covering at least :data:`HAIR_SHARE` of the band (not a few unmasked bits of
    forehead)."""
    x, y, fw, fh = face.box
    pts = np.ascontiguousarray(lab[above])
    cv2.setRNGSeed(0)
    _, label, _ = cv2.kmeans(pts, 2, None, (cv2.TERM_CRITERIA_EPS + cv2.TERM_CRITERIA_MAX_ITER, 20, 0.5), 3,
                             cv2.KMEANS_PP_CENTERS)
    label = label.ravel()
    rows, cols = np.nonzero(above)
    away = (y - rows) / fh + np.abs(cols - (x + fw / 2)) / fw  # how far from the face's top
    nearness = [float(np.median(away[label == k])) if (label == k).mean() >= HAIR_SHARE else np.inf for k in (0, 1)]
    out = np.zeros_like(above)
    out[rows, cols] = label == int(np.argmin(nearness))
    return out


def _chin(face: Face) -> float:
    """The chin's row: the mesh's oval ends there; a Haar box ends a little above it."""
    x, y, fw, fh = face.box
    return y + (1.0 if face.landmarks is not None else 1.05) * fh


def jaw_row(face: Face) -> float:
    """The row where the chin turns under, :data:`UNDER_CHIN` of the face's height above its
    lowest row (:func:`_chin`); below it lie the chin's underside and the neck."""
    return _chin(face) - UNDER_CHIN * face.box[3]


def _below_chin(shape, face: Face) -> np.ndarray:
    return np.broadcast_to((np.arange(shape[0]) >= _chin(face))[:, None], shape)


def _head(shape, face: Face) -> np.ndarray:
    """Where skin may be above the chin: the mesh's face oval widened by a fifth of the face
    (the ears), else the face box's ellipse grown by a third."""
    if face.landmarks is None:
        return _face_ellipse(shape, face, 1.35)
    from .face_mesh import region_mask

    k = max(3, int(0.2 * face.box[2]) | 1)
    oval = region_mask(face, "oval", shape).astype(np.uint8)
    return cv2.dilate(oval, cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (k, k))).astype(bool)


def _head_zone(shape, face: Face) -> np.ndarray:
    """The head-sized zone around a face where its hair may lie."""
    h, w = shape
    x, y, fw, fh = face.box
    yy, xx = np.ogrid[0:h, 0:w]
    return ((xx - (x + fw / 2)) / fw) ** 2 + ((yy - (y + 0.55 * fh)) / (1.05 * fh)) ** 2 < 1


def _face_ellipse(shape, face: Face, grow: float = 1.0) -> np.ndarray:
    """The face's ellipse (cheeks, forehead and chin), ``grow`` times the detected box."""
    h, w = shape
    x, y, fw, fh = face.box
    yy, xx = np.ogrid[0:h, 0:w]
    return ((xx - (x + fw / 2)) / (0.5 * grow * fw)) ** 2 + ((yy - (y + 0.55 * fh)) / (0.62 * grow * fh)) ** 2 < 1


#: The mouth, where teeth may show: shares of the face box's width and height.
MOUTH_BOX = ((0.25, 0.75), (0.62, 0.95))
TEETH_LIGHTER = 8.0  # CIE L*: teeth are at least this much lighter than the lips' median
TEETH_GREYER = 0.55  # ... and hold less than this share of the lips' median chroma
TEETH_REACH = 0.15   # ... with lips above and below them within this share of the face's height
TEETH_LEAST = 0.002  # the least area of the teeth, as a share of the face box's


def teeth(rgb: np.ndarray, objects: np.ndarray, face: Face | None) -> np.ndarray:
    """Where the teeth show between parted lips: in the mouth (:data:`MOUTH_BOX` of the face
    box), pixels lighter and greyer than the lips (:data:`TEETH_LIGHTER`, :data:`TEETH_GREYER`)
    and yellower than red (b* above a*: a lip's pink highlight is not a tooth), seeded where the
    lips lie both above and below them (:data:`TEETH_REACH`) and grown, between the lips,
    across the narrow gaps between the teeth, which they take in. All False without a face,
    without lips or on a greyscale photo (whose lips are not found)."""
    h, w = objects.shape
    out = np.zeros((h, w), bool)
    if face is None:
        return out
    x, y, fw, fh = face.box
    (bx0, bx1), (by0, by1) = MOUTH_BOX
    mouth = np.s_[max(0, y + int(by0 * fh)):max(0, y + int(by1 * fh)), max(0, x + int(bx0 * fw)):max(0, x + int(bx1 * fw))]
    lips = objects[mouth] == LIPS
    if lips.sum() < 50:
        return out
    lab = cv2.cvtColor(np.ascontiguousarray(rgb[mouth], np.float32), cv2.COLOR_RGB2Lab)
    lightness, chroma = lab[..., 0], np.hypot(lab[..., 1], lab[..., 2])
    light = np.zeros(lips.shape, bool)
    for _ in range(2):  # the mesh's lips take in the mouth between them: judged again on the lips alone
        lips &= ~light
        lips_l, lips_c = float(np.median(lightness[lips])), float(np.median(chroma[lips]))
        light = lightness > lips_l + TEETH_LIGHTER
    seen = light & (chroma < TEETH_GREYER * lips_c) & (lab[..., 2] > lab[..., 1])
    lips &= ~light
    n = lips.shape[0]
    rows = np.broadcast_to(np.arange(n)[:, None], lips.shape)
    above = np.maximum.accumulate(np.where(lips, rows, -n), axis=0)  # the nearest lips row above, at each pixel
    below = np.flip(np.minimum.accumulate(np.flip(np.where(lips, rows, 2 * n), 0), axis=0), 0)
    reach = TEETH_REACH * fh
    between = ~lips & (rows - above < reach) & (below - rows < reach)
    seeds = cv2.morphologyEx((seen & between).astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8)).astype(bool)
    k = max(3, int(0.02 * fw) | 1)  # across the gaps between the teeth
    joined = cv2.morphologyEx(seen.astype(np.uint8), cv2.MORPH_CLOSE, np.ones((k, k), np.uint8)).astype(bool)
    found = _joined(joined & between, seeds) & joined & between  # the teeth and the narrow gaps between them
    if found.sum() >= TEETH_LEAST * fw * fh:
        out[mouth] = found
    return out


def _holes_filled(out: np.ndarray) -> np.ndarray:
    """The object map with the figure's holes filled: ground that reaches neither the frame's
    top nor its sides lies within the figure, or between it and the bottom edge that cuts it
    (a shirt's print as light as the wall, hair as dark as the ground, a cheek in shadow),
    and takes the class of the figure nearest it (skin for the eyes and lips: a feature is
    its own outline)."""
    ground = out == BACKGROUND
    _, labels, stats, _ = cv2.connectedComponentsWithStats(ground.astype(np.uint8), connectivity=4)
    x, y, w = stats[:, cv2.CC_STAT_LEFT], stats[:, cv2.CC_STAT_TOP], stats[:, cv2.CC_STAT_WIDTH]
    hole = (x > 0) & (y > 0) & (x + w < out.shape[1])
    hole[0] = False  # the figure itself
    hole = hole[labels] & ground
    if not hole.any():
        return out
    _, nearest = cv2.distanceTransformWithLabels(ground.astype(np.uint8), cv2.DIST_L2, 3,
                                                 labelType=cv2.DIST_LABEL_PIXEL)
    figure = ~ground
    classes = np.zeros(int(nearest.max()) + 1, np.uint8)
    classes[nearest[figure]] = np.where(np.isin(out[figure], (EYES, LIPS)), SKIN, out[figure])
    filled = out.copy()
    filled[hole] = classes[nearest[hole]]
    return filled


def automatic_object_map(rgb: np.ndarray, *, greyscale: bool = False, face_index: int = 0,
                         backend: str = "opencv") -> tuple[np.ndarray, list[Face]]:
    """Object map of a portrait, and the faces found (largest first).

    ``backend`` ``opencv``: Haar cascades, GrabCut and a skin-colour model (above), the
    figure's holes filled (:func:`_holes_filled`).
    ``mesh``: mediapipe's face mesh and selfie segmentation (:mod:`.face_mesh`): the person
    mask is the figure, the face oval seeds the skin model, and the eyes and lips are the
    mesh's own outlines.
    """
    rgb8 = np.round(np.clip(rgb, 0, 1) * 255).astype(np.uint8)
    faces = find_faces(rgb8, backend)
    person = None
    if backend == "mesh":
        from . import face_mesh

        person = face_mesh.person_mask(rgb8) > 0.5
    face = faces[face_index] if len(faces) > face_index else None
    figure = person if person is not None and person.any() else _figure(rgb8, face)
    textured = _hair_texture(rgb8, figure, face) if person is None and face is not None else None
    if textured is not None:  # what GrabCut left out, textured like the hair, joined to the figure
        figure = _joined(textured[0], figure)
    skin, warm = _skin(rgb8, face, greyscale)
    skin &= figure
    if face is not None:  # above the chin, skin is the face and its ears: skin-coloured hair or hat is not
        skin &= _below_chin(skin.shape, face) | _head(skin.shape, face)
    k = max(3, int(0.01 * max(rgb.shape[:2])) | 1)
    skin = cv2.morphologyEx(skin.astype(np.uint8), cv2.MORPH_OPEN, np.ones((k, k), np.uint8)).astype(bool)
    out = np.zeros(rgb.shape[:2], np.uint8)
    out[figure] = CLOTHES
    if face is not None:
        x, y, fw, fh = face.box
        out[figure & ~_below_chin(out.shape, face)] = HAIR
        if person is None:  # GrabCut often leaves dark hair on a dark ground out; the person mask does not
            out[_hair(rgb8, face, skin, figure)] = HAIR
        if face.landmarks is not None:
            from .face_mesh import region_mask

            out[skin | region_mask(face, "oval", out.shape)] = SKIN
            for name, code in (("left_eye", EYES), ("right_eye", EYES), ("lips", LIPS)):
                out[region_mask(face, name, out.shape)] = code
            return out, faces
        out[skin] = SKIN
        if textured is not None and textured[1]:  # pale hair taken for skin by its colour, told by its texture
            out[textured[0] & (out == SKIN) & ~_below_chin(out.shape, face)] = HAIR
        # inside the face what is not skin-coloured is a feature of it (brows, nostrils, an open mouth),
        # or skin in shadow; not a hat's cool felt reaching in
        inside = _face_ellipse(out.shape, face, 0.8)
        feature = _features(out == SKIN, inside, FEATURE_SHARE * fw * fh)
        out[inside & (out == HAIR) & (feature if warm is None else feature | warm)] = SKIN
        for ex, ey in face.eyes:
            cv2.ellipse(out, (int(ex), int(ey)), (max(2, fw // 12), max(1, fh // 24)), 0, 0, 360, EYES, -1)
        lab = cv2.cvtColor(rgb8, cv2.COLOR_RGB2Lab).astype(np.float32)
        mx0, mx1, my0, my1 = x + int(0.3 * fw), x + int(0.7 * fw), y + int(0.68 * fh), y + int(0.9 * fh)
        region = lab[my0:my1, mx0:mx1, 1]
        if region.size and not greyscale:
            ref = np.median(lab[y + int(0.45 * fh):y + int(0.62 * fh), mx0:mx1, 1])
            lips = region > ref + 6
            out[my0:my1, mx0:mx1][lips & (out[my0:my1, mx0:mx1] == SKIN)] = LIPS
    else:
        out[skin] = SKIN
    return _holes_filled(out), faces
