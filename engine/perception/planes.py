"""The planes of the face: per-pixel surface normals, the light direction from the shading,
and what a painter reads from them (plane direction, n·l, turn rate, down-facing planes).

Normals come from a depth map of the face: the mesh's own depth where a mesh backend gave
landmarks (interpolated over its triangles), else a generic head (an ellipsoid with nose,
brow, eye sockets and chin) placed by the face box and eyes, turned by the eyes' offset in
the box (or 70 degrees for a profile) and rolled by the eye line (or the lean it was found at). Image axes: x right,
y down, z towards the viewer. Pure functions of arrays.
"""
from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from .face import Face

#: A profile's head in its Haar box, which spans the ear to the nose and the brow to the chin:
#: the inter-ocular unit, as a share of the box's width, and the eyes' offset from the box's
#: centre towards the side the face looks to (a share of its width) and up (of its height).
#: With these the head model's face on the profile and on the greyscale sitter's leaning head
#: overlaps the face drawn by hand (tests/fixtures/face_outlines.yaml) at IoU 0.66-0.69,
#: against 0.30-0.49 with a frontal face's unit (0.42), which laid its oval over the hat's
#: brim, the neck and the chest.
PROFILE_UNIT, PROFILE_FORWARD, PROFILE_UP = 0.27, 0.05, 0.05


@dataclass
class FacePlanes:
    normals: np.ndarray       # (H, W, 3) unit normals, (0, 0, 1) off the face
    weight: np.ndarray        # (H, W) 1 on the face .. 0 off it
    under_chin: np.ndarray    # (H, W) bool: off the face, the plane below the jaw (it faces down)
    source: str               # 'mesh', 'head model' or 'none'


def _frame(face: Face) -> tuple[np.ndarray, float, float, float]:
    """Centre, unit (inter-ocular distance), roll and yaw of a face."""
    x, y, w, h = face.box
    eyes = face.eyes[:2]
    if len(eyes) == 2:
        (ax, ay), (bx, by) = eyes
        if abs(by - ay) > 0.6 * abs(bx - ax) or abs(bx - ax) < 0.2 * w:  # not a pair of eyes: one is false
            eyes = []
    if len(eyes) == 2:
        mid = np.array([(ax + bx) / 2, (ay + by) / 2])
        unit = max(float(np.hypot(bx - ax, by - ay)), 0.25 * w)
        roll = float(np.arctan2(by - ay, bx - ax))
    else:  # a head found leaning (the photo turned upright) keeps that lean
        mid = np.array([x + w / 2, y + 0.4 * h])
        unit, roll = 0.42 * w, float(np.radians(face.roll))
    if face.profile:
        yaw = 1.2 * (face.facing or 1)
    else:
        yaw = float(np.arcsin(np.clip(2.2 * (mid[0] - (x + w / 2)) / w, -0.8, 0.8)))
    return mid, unit, roll, yaw


def _local(shape, mid, unit, roll):
    """Pixel coordinates in the face's frame: u across, v down, in inter-ocular units from the eyes."""
    h, w = shape
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    dx, dy = xx - mid[0], yy - mid[1]
    c, s = np.cos(roll), np.sin(roll)
    return (c * dx + s * dy) / unit, (-s * dx + c * dy) / unit


def head_depth(u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """A generic head's depth (inter-ocular units, towards the viewer) in the face frame
    (eyes at v = 0, u = ±0.5), and its weight (1 on the face)."""
    a, b, cy = 1.25, 1.75, 0.45                       # face half-width, half-height, centre below the eyes
    r2 = (u / a) ** 2 + ((v - cy) / b) ** 2
    z = 0.9 * a * np.sqrt(np.clip(1 - r2, 0, None))
    def bump(cu, cv, su, sv):
        return np.exp(-((u - cu) / su) ** 2 - ((v - cv) / sv) ** 2)
    ridge = np.clip((v + 0.1) / 1.1, 0, 1) * (v < 1.05)  # the nose rises from the bridge to its tip
    z = z + 0.45 * ridge * np.exp(-(u / 0.16) ** 2)
    z = z - 0.18 * (bump(-0.5, 0.0, 0.22, 0.16) + bump(0.5, 0.0, 0.22, 0.16))   # eye sockets
    z = z + 0.08 * bump(0, -0.32, 0.8, 0.1)                                    # brow
    z = z + 0.1 * bump(0, 1.85, 0.35, 0.2)                                     # chin
    weight = np.clip((1.08 - r2) / 0.16, 0, 1)
    return z.astype(np.float32), weight.astype(np.float32)


def _normals_from_depth(z: np.ndarray, scale: float) -> np.ndarray:
    """Unit normals of a depth map given in units of ``scale`` pixels."""
    zs = cv2.GaussianBlur(z, (0, 0), max(1.0, 0.04 * scale)) * scale
    gx = cv2.Sobel(zs, cv2.CV_32F, 1, 0, ksize=3) / 8
    gy = cv2.Sobel(zs, cv2.CV_32F, 0, 1, ksize=3) / 8
    n = np.dstack([-gx, -gy, np.ones_like(zs)])
    return n / np.linalg.norm(n, axis=2, keepdims=True)


def _turn(n: np.ndarray, yaw: float) -> np.ndarray:
    """Normals turned about the vertical axis (the head turned to the image-right for yaw > 0)."""
    c, s = np.cos(yaw), np.sin(yaw)
    return np.dstack([c * n[..., 0] + s * n[..., 2], n[..., 1], -s * n[..., 0] + c * n[..., 2]])


def _under_chin(u, v, weight) -> np.ndarray:
    """Off the face, below the jaw: the plane under the chin, which faces down."""
    return (weight == 0) & (np.abs(u) < 0.9) & (v > 1.9) & (v < 2.6)


def from_head_model(shape: tuple[int, int], face: Face) -> FacePlanes:
    mid, unit, roll, yaw = _frame(face)
    if face.profile:  # the eyes of a profile are not found: place the head in its box (turned by its lean)
        x, y, w, h = face.box
        du, dv = PROFILE_FORWARD * w * (face.facing or 1), -PROFILE_UP * h
        c, s = np.cos(roll), np.sin(roll)
        mid, unit = np.array([x + w / 2 + c * du - s * dv, y + h / 2 + s * du + c * dv]), PROFILE_UNIT * w
    u, v = _local(shape, mid, unit, roll)
    z, weight = head_depth(u, v)
    n = _turn(_normals_from_depth(z, unit), yaw)
    under = _under_chin(u, v, weight)
    n[(weight == 0) & ~under] = (0.0, 0.0, 1.0)
    n[under] = (0.0, 0.8, 0.6)
    return FacePlanes(n.astype(np.float32), weight, under, "head model")


def from_mesh(shape: tuple[int, int], face: Face, triangles: np.ndarray) -> FacePlanes:
    """Normals of the mesh's own surface: its depth interpolated linearly over its triangles."""
    from scipy.interpolate import LinearNDInterpolator

    h, w = shape
    pts = face.landmarks
    x0, y0 = np.maximum(np.floor(pts[:, :2].min(axis=0)).astype(int) - 2, 0)
    x1, y1 = np.minimum(np.ceil(pts[:, :2].max(axis=0)).astype(int) + 3, (w, h))
    mask = np.zeros((h, w), np.uint8)
    for tri in triangles:
        cv2.fillConvexPoly(mask, np.round(pts[tri, :2]).astype(np.int32), 1)
    yy, xx = np.mgrid[y0:y1, x0:x1]
    depth = LinearNDInterpolator(pts[:, :2], -pts[:, 2])(xx, yy)
    z = np.zeros((h, w), np.float32)
    z[y0:y1, x0:x1] = np.nan_to_num(depth, nan=float(np.nanmin(depth)) if np.isfinite(depth).any() else 0)
    mid, unit, roll, _ = _frame(face)
    n = _normals_from_depth(z / unit, unit)
    weight = cv2.GaussianBlur(mask.astype(np.float32), (0, 0), max(1.0, 0.05 * unit))
    weight = np.clip(2 * weight - 0.5, 0, 1) * mask
    u, v = _local(shape, mid, unit, roll)
    under = _under_chin(u, v, weight)
    n[weight == 0] = (0.0, 0.0, 1.0)
    n[under] = (0.0, 0.8, 0.6)
    return FacePlanes(n.astype(np.float32), weight.astype(np.float32), under, "mesh")


def planes_for(shape: tuple[int, int], face: Face | None) -> FacePlanes:
    """The face's planes from its mesh when it has one, else from the head model; flat
    (no face) when ``face`` is None."""
    if face is None:
        n = np.zeros(shape + (3,), np.float32)
        n[..., 2] = 1
        return FacePlanes(n, np.zeros(shape, np.float32), np.zeros(shape, bool), "none")
    if face.landmarks is not None:
        from .face_mesh import triangles

        return from_mesh(shape, face, triangles())
    return from_head_model(shape, face)


#: A shading fit explaining less of the face's value variance than this is not trusted.
LIGHT_FIT = 0.15


def light_direction(value: np.ndarray, planes: FacePlanes, mask: np.ndarray) -> tuple[np.ndarray, float]:
    """The light's direction (unit, towards the light) from the shading of the face: value
    ≈ k₀ + k·n by least squares over the face's skin, l = k / |k|. Returns l and the share
    of the value's variance the fit explains. A fit below :data:`LIGHT_FIT`, a light from
    behind the face, or too little face to fit gives a frontal light (0, 0, 1)."""
    sel = (planes.weight > 0.5) & mask
    if sel.sum() < 50:
        return np.array([0.0, 0.0, 1.0]), 0.0
    n = planes.normals[sel].astype(np.float64)
    y = value[sel].astype(np.float64)
    A = np.column_stack([np.ones(len(y)), n])
    coef, *_ = np.linalg.lstsq(A, y, rcond=None)
    k = coef[1:]
    fit = A @ coef
    r2 = 1 - float(np.var(y - fit)) / max(float(np.var(y)), 1e-12)
    if np.linalg.norm(k) < 1e-6 or r2 < LIGHT_FIT or k[2] < 0:
        return np.array([0.0, 0.0, 1.0]), max(r2, 0.0)
    return k / np.linalg.norm(k), r2


def percepts(planes: FacePlanes, light: np.ndarray) -> dict[str, np.ndarray]:
    """``plane_orientation`` (radians, like ``orientation``: along the plane, across the
    direction it turns away in; horizontal on the front planes), ``face_plane`` (weight),
    ``n_dot_l`` (0 turned from the light .. 1 facing it), ``plane_turn`` (how fast the
    normal turns, 0 flat .. 1 the nose's sides) and ``down_facing`` (planes turning down)."""
    n = planes.normals
    nx, ny = n[..., 0], n[..., 1]
    tilt = np.hypot(nx, ny)
    along = np.arctan2(ny, nx) + np.pi / 2
    conf = np.clip((tilt - 0.12) / 0.2, 0, 1)
    c2 = conf * np.cos(2 * along) + (1 - conf)       # blended as axial directions with the horizontal
    s2 = conf * np.sin(2 * along)
    orient = 0.5 * np.arctan2(s2, c2)
    orient = (orient + np.pi / 2) % np.pi - np.pi / 2
    ndl = np.clip(np.einsum("...i,i->...", n, light.astype(np.float32)), 0, 1)
    dn = sum(np.hypot(cv2.Sobel(n[..., i], cv2.CV_32F, 1, 0, ksize=3), cv2.Sobel(n[..., i], cv2.CV_32F, 0, 1, ksize=3))
             for i in range(3)) / 8
    scale = max(float(np.sqrt(max(planes.weight.sum(), 1.0))), 1.0)  # about the face's size in pixels
    turn = np.clip(dn * scale / 6, 0, 1) * (planes.weight > 0)
    down = np.clip((ny - 0.3) / 0.4, 0, 1) * ((planes.weight > 0) | planes.under_chin)
    return {"plane_orientation": orient.astype(np.float32), "face_plane": planes.weight.astype(np.float32),
            "n_dot_l": np.where(planes.weight > 0, ndl, 0.5).astype(np.float32),
            "plane_turn": turn.astype(np.float32), "down_facing": down.astype(np.float32)}
