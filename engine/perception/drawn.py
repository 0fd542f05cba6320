"""Where a face's features are, to be drawn rather than massed: the eyes with their lids
and brows, the nose, the mouth (KNOWLEDGE §6: at the centre of interest the features are
drawn, elsewhere suggested).

From the face mesh's own outlines when a mesh backend found the face; otherwise from the
face box's proportions and the eyes the cascades found (a frontal face's eyes sit at
about 0.4 of its box's height, the mouth at about 0.78; a profile's visible eye a quarter of
the box in from its nose side). A pure function of the face and the object map.
"""
from __future__ import annotations

import cv2
import numpy as np

from .face import Face

#: Mesh regions drawn as features (each the convex hull of its landmarks).
MESH_REGIONS = ("left_eye", "right_eye", "left_brow", "right_brow", "nose", "lips")


def feature_map(shape: tuple[int, int], face: Face | None, objects: np.ndarray | None = None,
                lips_code: int = 5) -> np.ndarray:
    """1 on the face's features, fading to 0 over a twentieth of the face's width; 0 without a face."""
    out = np.zeros(shape, np.uint8)
    if face is None:
        return out.astype(np.float32)
    x, y, w, h = face.box
    if face.landmarks is not None:
        from .face_mesh import polygon

        for name in MESH_REGIONS:
            cv2.fillPoly(out, [np.round(polygon(face, name)).astype(np.int32)], 1)
    else:
        eyes = list(face.eyes[:2])
        if face.profile:
            if not eyes:
                eyes = [(x + (0.27 if face.facing < 0 else 0.73) * w, y + 0.43 * h)]
        else:
            if not eyes:
                eyes = [(x + 0.3 * w, y + 0.4 * h), (x + 0.7 * w, y + 0.4 * h)]
            elif len(eyes) == 1:  # the other eye mirrored about the face's middle
                ex, ey = eyes[0]
                eyes.append((2 * (x + w / 2) - ex, ey))
            _ellipse(out, (x + 0.5 * w, y + 0.62 * h), (0.1 * w, 0.12 * h))    # the nose
            if objects is None or not (objects[y:y + h, x:x + w] == lips_code).any():
                _ellipse(out, (x + 0.5 * w, y + 0.8 * h), (0.17 * w, 0.06 * h))  # the mouth
        for ex, ey in eyes:
            _ellipse(out, (ex, ey), (0.13 * w, 0.07 * h))            # the eye and its lids
            _ellipse(out, (ex, ey - 0.09 * h), (0.14 * w, 0.04 * h))  # its brow
        if objects is not None:
            out[objects == lips_code] = 1
    soft = cv2.GaussianBlur(out.astype(np.float32), (0, 0), max(1.0, 0.05 * w / 2))
    return np.clip(2 * soft, 0, 1).astype(np.float32)


def _ellipse(img: np.ndarray, centre, axes) -> None:
    cv2.ellipse(img, (int(round(centre[0])), int(round(centre[1]))),
                (max(1, int(round(axes[0]))), max(1, int(round(axes[1])))), 0, 0, 360, 1, -1)
