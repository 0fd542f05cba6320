"""The dense-landmark face backend: mediapipe's face mesh (478 landmarks with depth) and
its selfie segmentation, both shipped inside the mediapipe wheel and run offline on the CPU.

Optional: ``pip install 'kbpaint[mesh]'`` (docs/faces.md says why it is not the default).
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np

from .face import Face


def available() -> bool:
    try:
        import mediapipe  # noqa: F401
    except ImportError:
        return False
    return True


@lru_cache(maxsize=1)
def _solutions():
    import os

    os.environ.setdefault("GLOG_minloglevel", "2")  # mediapipe's C++ logging
    from mediapipe.python.solutions import face_mesh, selfie_segmentation

    return face_mesh, selfie_segmentation


@lru_cache(maxsize=1)
def _regions() -> dict[str, np.ndarray]:
    """Landmark indices of the face oval, the lips, the eyes and the irises, and the mesh's triangles."""
    fm, _ = _solutions()

    def points(edges):
        return np.array(sorted({i for e in edges for i in e}))

    return {"oval": points(fm.FACEMESH_FACE_OVAL), "lips": points(fm.FACEMESH_LIPS),
            "left_eye": points(fm.FACEMESH_LEFT_EYE), "right_eye": points(fm.FACEMESH_RIGHT_EYE),
            "left_iris": points(fm.FACEMESH_LEFT_IRIS), "right_iris": points(fm.FACEMESH_RIGHT_IRIS),
            "left_brow": points(fm.FACEMESH_LEFT_EYEBROW), "right_brow": points(fm.FACEMESH_RIGHT_EYEBROW),
            "nose": points(fm.FACEMESH_NOSE),
            "triangles": np.array(_triangles(fm.FACEMESH_TESSELATION))}


def _triangles(edges) -> list[tuple[int, int, int]]:
    """The mesh's triangles from its edge list (three mutually connected landmarks)."""
    adj: dict[int, set[int]] = {}
    for a, b in edges:
        adj.setdefault(a, set()).add(b)
        adj.setdefault(b, set()).add(a)
    tris = set()
    for a, nb in adj.items():
        for b in nb:
            if b > a:
                for c in nb & adj[b]:
                    if c > b:
                        tris.add((a, b, c))
    return sorted(tris)


def detect(rgb8: np.ndarray, max_faces: int = 4) -> list[Face]:
    """Faces with their landmarks (pixels; z in pixels, negative towards the camera), largest first."""
    fm, _ = _solutions()
    h, w = rgb8.shape[:2]
    with fm.FaceMesh(static_image_mode=True, max_num_faces=max_faces, refine_landmarks=True,
                     min_detection_confidence=0.5) as mesh:
        result = mesh.process(np.ascontiguousarray(rgb8))
    faces = []
    reg = _regions()
    for lm in result.multi_face_landmarks or []:
        pts = np.array([(p.x * w, p.y * h, p.z * w) for p in lm.landmark], np.float64)
        x0, y0 = pts[reg["oval"], :2].min(axis=0)
        x1, y1 = pts[reg["oval"], :2].max(axis=0)
        box = (int(x0), int(y0), int(round(x1 - x0)), int(round(y1 - y0)))
        irises = sorted([tuple(pts[reg[k], :2].mean(axis=0)) for k in ("left_iris", "right_iris")])
        mouth = tuple(pts[reg["lips"], :2].mean(axis=0))
        faces.append(Face(box, [(float(a), float(b)) for a, b in irises], profile=False, landmarks=pts,
                          mouth=(float(mouth[0]), float(mouth[1]))))
    faces.sort(key=lambda f: -f.box[2] * f.box[3])
    return faces


#: The feature landmarks likeness is measured on: brows, eyes, nose, lips and the jaw line.
FEATURES = ("FACEMESH_LEFT_EYEBROW", "FACEMESH_RIGHT_EYEBROW", "FACEMESH_LEFT_EYE", "FACEMESH_RIGHT_EYE",
            "FACEMESH_NOSE", "FACEMESH_LIPS", "FACEMESH_FACE_OVAL")


@lru_cache(maxsize=1)
def feature_landmarks() -> np.ndarray:
    fm, _ = _solutions()
    return np.array(sorted({i for name in FEATURES for e in getattr(fm, name) for i in e}))


def inter_ocular(face: Face) -> float:
    """The distance between a face's irises, pixels."""
    return max(float(np.hypot(*np.subtract(*face.eyes[:2]))), 1e-6)


def landmark_errors(photo_face: Face, painting_face: Face, offset=(0, 0)) -> np.ndarray:
    """Each landmark's distance between a photo's face (moved by ``offset`` pixels) and its
    painting's, over the photo's :func:`inter_ocular` distance."""
    return (np.hypot(*(photo_face.landmarks[:, :2] + offset - painting_face.landmarks[:, :2]).T)
            / inter_ocular(photo_face))


def likeness(photo8: np.ndarray, painting8: np.ndarray) -> dict:
    """The face mesh run on a photo and on its painting (same size): whether the painting's
    face is found where the photo's is, and how far its feature landmarks lie from the
    photo's, as the median distance over the inter-ocular distance (the photo's irises).

    ``photo_spread`` is the same figure for the photo moved by one pixel (the largest of the
    four directions, the move taken back): the mesh's own spread on this photo, below
    which a painting's figure means nothing (None where a move loses the face)."""
    ours, theirs = detect(photo8, max_faces=1), detect(painting8, max_faces=1)
    if not ours:
        return {"photo_face": False}
    idx = feature_landmarks()

    def errors(face, offset=(0, 0)):
        return landmark_errors(ours[0], face, offset)[idx]

    spread: float | None = 0.0
    for dx, dy in ((1, 0), (0, 1), (-1, 0), (0, -1)):
        again = detect(moved(photo8, dx, dy), max_faces=1)
        spread = None if not again or spread is None else max(spread, float(np.median(errors(again[0], (dx, dy)))))
    found = {"photo_face": True, "inter_ocular": round(inter_ocular(ours[0]), 2), "photo_spread": spread and round(spread, 4)}
    if not theirs:
        return {**found, "painting_face": False}
    err = errors(theirs[0])
    return {**found, "painting_face": True, "median_error": round(float(np.median(err)), 4),
            "p90_error": round(float(np.percentile(err, 90)), 4)}


def moved(rgb8: np.ndarray, dx: int, dy: int) -> np.ndarray:
    """The picture moved by whole pixels (right and down positive), its edge rows repeated."""
    h, w = rgb8.shape[:2]
    pad = np.pad(rgb8, ((abs(dy),) * 2, (abs(dx),) * 2) + ((0, 0),) * (rgb8.ndim - 2), mode="edge")
    return np.ascontiguousarray(pad[abs(dy) - dy:abs(dy) - dy + h, abs(dx) - dx:abs(dx) - dx + w])


def person_mask(rgb8: np.ndarray) -> np.ndarray:
    """Probability that each pixel is the person (selfie segmentation, general model)."""
    _, ss = _solutions()
    with ss.SelfieSegmentation(model_selection=0) as seg:
        return np.asarray(seg.process(np.ascontiguousarray(rgb8)).segmentation_mask, np.float32)


def polygon(face: Face, name: str) -> np.ndarray:
    """The outline of a face region (``oval``, ``lips``, ``left_eye``, ``right_eye``, ``left_brow``,
    ``right_brow``, ``nose``) in
    pixels: the convex hull of its landmarks (eyes and lips are two chains, upper and lower)."""
    import cv2

    pts = face.landmarks[_regions()[name], :2].astype(np.float32)
    return cv2.convexHull(pts).reshape(-1, 2)


def region_mask(face: Face, name: str, shape: tuple[int, int]) -> np.ndarray:
    """A face region (see :func:`polygon`) filled, as a boolean mask of ``shape``."""
    import cv2

    mask = np.zeros(shape, np.uint8)
    cv2.fillPoly(mask, [np.round(polygon(face, name)).astype(np.int32)], 1)
    return mask.astype(bool)


def triangles() -> np.ndarray:
    return _regions()["triangles"]
