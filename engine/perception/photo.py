"""Reading photographs: formats, bit depths, orientation, colour profiles, alpha, limits.

Pixels are returned as float32 sRGB in [0, 1], shape (H, W, 3), upright (EXIF
orientation applied), converted to sRGB through any embedded ICC profile, alpha
composited on :data:`GROUND`. Files that cannot be read, and images larger than
:data:`MAX_PIXELS`, are refused with a :class:`KbpaintError` before decoding.
"""
from __future__ import annotations

import io
import warnings
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..errors import KbpaintError

#: Largest image accepted, in pixels (a decompression-bomb guard as well).
MAX_PIXELS = 80_000_000
#: Photos larger than this many pixels are reduced right after decoding, before they become
#: float images (four bytes a channel): the working memory stays bounded (docs/limits.md).
DECODE_BUDGET = 24_000_000
#: The shortest side a photo to perceive may have, in pixels: smaller ones hold no portrait to paint.
MIN_SIDE = 32
#: The colour transparent pixels are composited on: the white of a primed canvas.
GROUND = (1.0, 1.0, 1.0)
# EXIF orientation -> how to make the stored pixels upright (as PIL's ImageOps.exif_transpose)
_ORIENT = {
    2: lambda a: a[:, ::-1],
    3: lambda a: a[::-1, ::-1],
    4: lambda a: a[::-1],
    5: lambda a: a.swapaxes(0, 1),
    6: lambda a: np.rot90(a, -1),
    7: lambda a: np.rot90(a, 2).swapaxes(0, 1),
    8: lambda a: np.rot90(a, 1),
}


@dataclass
class Photo:
    rgb: np.ndarray          # float32 (H, W, 3), sRGB-encoded, in [0, 1]
    source: str
    bit_depth: int           # 8 or 16
    greyscale: bool          # the file carried no colour (or its channels are equal)
    had_alpha: bool
    icc_converted: bool
    notes: list[str] = field(default_factory=list)   # what reading did to it
    size: tuple[int, int] | None = None  # (H, W) upright in the file's own pixels; None: rgb's own


def file_size(photo: Photo) -> tuple[int, int]:
    """(H, W) of the photo in the file's own pixels, which pixel positions given by the user
    (an object map, a point of interest) refer to, however reduced its pixels were decoded."""
    return photo.size or photo.rgb.shape[:2]


def read_photo(path: str | Path, *, max_pixels: int = MAX_PIXELS, long_side: int | None = None) -> Photo:
    """Read a JPEG, PNG or TIFF (8- or 16-bit; grey, RGB or with alpha).

    ``long_side``: the largest copy of the photo that will be made (a working size). A JPEG
    is then decoded at the smallest of 1/2, 1/4 and 1/8 of its size whose long side is
    still at least that (libjpeg's scaled decoding, which averages over the 8 x 8 blocks the
    file is coded in): a camera's 24-megapixel photo painted at 540 px is decoded at 750 px,
    in a fiftieth of the time and memory. :func:`file_size` keeps the file's own size."""
    from PIL import Image, UnidentifiedImageError

    from ..files import read_bytes

    path = Path(path)
    data = read_bytes(path, "photo")
    if not data:
        raise KbpaintError(f"{path}: the file is empty")
    try:
        with warnings.catch_warnings():  # Pillow's own bomb warning: the size check below decides
            warnings.simplefilter("ignore", Image.DecompressionBombWarning)
            im = Image.open(io.BytesIO(data))
        with im:
            w, h = im.size
            if w * h > max_pixels:
                raise KbpaintError(f"{path}: {w}x{h} is {w * h / 1e6:.0f} megapixels, more than the "
                                   f"{max_pixels / 1e6:.0f} allowed", hint="scale the photo down first")
            fmt = im.format
            orientation = im.getexif().get(0x0112, 1)
            icc = im.info.get("icc_profile")
            mode = im.mode
    except UnidentifiedImageError:
        raise KbpaintError(f"{path}: not a readable image (JPEG, PNG or TIFF)") from None
    except (OSError, ValueError, Image.DecompressionBombError) as exc:
        raise KbpaintError(f"{path}: cannot read the image header ({exc})") from None
    if fmt not in ("JPEG", "PNG", "TIFF", "MPO"):
        raise KbpaintError(f"{path}: {fmt} images are not supported", hint="use JPEG, PNG or TIFF")
    reduce = _reduction(max(w, h), long_side) if fmt in ("JPEG", "MPO") else 1
    pixels = _decode(data, path, mode, reduce)
    note = None
    if pixels.shape[0] * pixels.shape[1] > DECODE_BUDGET:
        import cv2

        f = (DECODE_BUDGET / (pixels.shape[0] * pixels.shape[1])) ** 0.5
        pixels = cv2.resize(pixels, (max(1, int(pixels.shape[1] * f)), max(1, int(pixels.shape[0] * f))),
                            interpolation=cv2.INTER_AREA)
        note = (f"the photo's {w * h / 1e6:.0f} megapixels were reduced to {pixels.shape[1]}x{pixels.shape[0]} "
                f"on reading (at most {DECODE_BUDGET / 1e6:.0f} megapixels are held)")
    reduced = pixels.shape[:2] != (h, w)
    pixels = _orient(pixels, orientation)
    photo = _to_rgb(pixels, path, icc)
    if reduced:
        photo.size = (w, h) if orientation in (5, 6, 7, 8) else (h, w)
    if note:
        photo.notes.append(note)
    return photo


def _reduction(long: int, long_side: int | None) -> int:
    """The largest of 8, 4, 2 (else 1) that leaves ``long`` pixels at least ``long_side``."""
    if not long_side:
        return 1
    return next((f for f in (8, 4, 2) if -(-long // f) >= long_side), 1)


def photo_from_array(array, source: str = "array", *, max_pixels: int = MAX_PIXELS) -> Photo:
    """A photo held as an array, as scikit-image and OpenCV users hold them (RGB order):
    (H, W) grey, (H, W, 3) RGB or (H, W, 4) RGBA; uint8, uint16, or floats in [0, 1]."""
    a = np.asarray(array)
    if a.ndim not in (2, 3) or (a.ndim == 3 and a.shape[2] not in (3, 4)) or min(a.shape[:2], default=0) < 1:
        raise KbpaintError(f"{source}: an array of shape {a.shape} is no photo",
                           hint="give (H, W) grey, (H, W, 3) RGB or (H, W, 4) RGBA pixels")
    if a.shape[0] * a.shape[1] > max_pixels:
        raise KbpaintError(f"{source}: {a.shape[1]}x{a.shape[0]} is more than the {max_pixels / 1e6:.0f} "
                           "megapixels allowed", hint="scale the photo down first")
    if a.dtype.kind == "f":
        if not np.isfinite(a).all() or a.min() < 0 or a.max() > 1:
            raise KbpaintError(f"{source}: floating-point pixels must be finite and lie in [0, 1]")
        a = a.astype(np.float32)
    elif a.dtype not in (np.uint8, np.uint16):
        raise KbpaintError(f"{source}: pixel type {a.dtype} is not supported", hint="use uint8, uint16 or floats in [0, 1]")
    return _to_rgb(a, source, None)


#: OpenCV's flags that decode a JPEG at 1/2, 1/4, 1/8 of its size: (grey, colour).
_REDUCED = {2: ("IMREAD_REDUCED_GRAYSCALE_2", "IMREAD_REDUCED_COLOR_2"),
            4: ("IMREAD_REDUCED_GRAYSCALE_4", "IMREAD_REDUCED_COLOR_4"),
            8: ("IMREAD_REDUCED_GRAYSCALE_8", "IMREAD_REDUCED_COLOR_8")}


def _decode(data: bytes, path: Path, mode: str, reduce: int = 1) -> np.ndarray:
    import cv2

    if reduce > 1:  # an 8-bit JPEG, grey or colour (CMYK and YCCK decoded to BGR)
        flags = getattr(cv2, _REDUCED[reduce][mode != "L"]) | cv2.IMREAD_IGNORE_ORIENTATION
    elif mode == "CMYK":  # OpenCV decodes CMYK JPEGs to BGR itself
        flags = cv2.IMREAD_COLOR | cv2.IMREAD_IGNORE_ORIENTATION
    else:
        flags = cv2.IMREAD_UNCHANGED | cv2.IMREAD_IGNORE_ORIENTATION
    img = cv2.imdecode(np.frombuffer(data, np.uint8), flags)
    if img is None:
        raise KbpaintError(f"{path}: the image data is corrupt or truncated")
    if img.ndim == 3 and img.shape[2] == 3:
        img = img[:, :, ::-1]
    elif img.ndim == 3 and img.shape[2] == 4:
        img = img[:, :, [2, 1, 0, 3]]
    return img


def _orient(img: np.ndarray, orientation: int) -> np.ndarray:
    if orientation not in _ORIENT:
        return img
    return np.ascontiguousarray(_ORIENT[orientation](img))


def _to_rgb(img: np.ndarray, path: Path, icc: bytes | None) -> Photo:
    if img.dtype == np.uint8:
        depth, scale = 8, 255.0
    elif img.dtype == np.uint16:
        depth, scale = 16, 65535.0
    elif img.dtype in (np.float32, np.float64):
        depth, scale = 16, 1.0
    else:
        raise KbpaintError(f"{path}: pixel type {img.dtype} is not supported")
    x = img.astype(np.float32) / scale
    if x.ndim == 2:
        x = x[:, :, None]
    alpha = None
    if x.shape[2] in (2, 4):
        alpha, x = x[:, :, -1:], x[:, :, :-1]
    grey_file = x.shape[2] == 1
    if grey_file:
        x = np.repeat(x, 3, axis=2)
    converted = False
    if icc and not grey_file:
        x, converted = _icc_to_srgb(x, icc)
    if alpha is not None:
        x = x * alpha + np.asarray(GROUND, np.float32) * (1 - alpha)
    x = np.clip(x, 0, 1)
    spread = float(np.abs(x - x.mean(axis=2, keepdims=True)).max()) if x.size else 0.0
    return Photo(np.ascontiguousarray(x, dtype=np.float32), str(path), depth, grey_file or spread < 2 / 255,
                 alpha is not None, converted)


def _icc_to_srgb(x: np.ndarray, icc: bytes) -> tuple[np.ndarray, bool]:
    """Convert through an embedded profile, via a 33^3 lookup table built with LittleCMS."""
    from PIL import Image, ImageCms

    try:
        src = ImageCms.ImageCmsProfile(io.BytesIO(icc))
        if "sRGB" in (ImageCms.getProfileDescription(src) or ""):
            return x, False
        n = 33
        g = np.round(np.linspace(0, 255, n)).astype(np.uint8)
        cube = np.stack(np.meshgrid(g, g, g, indexing="ij"), axis=-1).reshape(n * n, n, 3)
        out = ImageCms.profileToProfile(Image.fromarray(cube, "RGB"), src, ImageCms.createProfile("sRGB"),
                                        outputMode="RGB")
    except (ImageCms.PyCMSError, OSError, ValueError):
        return x, False  # an unusable profile: the pixels are taken as sRGB
    from scipy.ndimage import map_coordinates  # imported only for a photo to convert (it takes 0.2 s)

    lut = np.asarray(out, np.float32).reshape(n, n, n, 3) / 255.0
    coords = np.moveaxis(x, 2, 0).reshape(3, -1) * (n - 1)
    res = np.stack([map_coordinates(lut[..., c], coords, order=1, mode="nearest") for c in range(3)], axis=-1)
    return res.reshape(x.shape).astype(np.float32), True


def working_copy(rgb: np.ndarray, long_side: int) -> np.ndarray:
    """The photo scaled (area-averaged) so that its long side is ``long_side`` pixels (never enlarged)."""
    import cv2

    h, w = rgb.shape[:2]
    s = long_side / max(h, w)
    if s >= 1:
        return rgb
    return cv2.resize(rgb, (max(1, round(w * s)), max(1, round(h * s))), interpolation=cv2.INTER_AREA)


def fuse_bracket(photos: list[Photo]) -> Photo:
    """Bracketed exposures aligned (median-threshold bitmaps) and merged by exposure fusion
    (Mertens): well-exposed, saturated, contrasty parts of each exposure win."""
    import cv2

    if len(photos) < 2:
        raise KbpaintError("--bracket needs two or more exposures")
    shape = photos[0].rgb.shape
    for p in photos[1:]:
        if p.rgb.shape != shape:
            raise KbpaintError(f"{p.source}: {p.rgb.shape[1]}x{p.rgb.shape[0]} differs from "
                               f"{photos[0].source}: {shape[1]}x{shape[0]}", hint="bracketed exposures share one size")
    imgs = [np.round(p.rgb[:, :, ::-1] * 255).astype(np.uint8) for p in photos]
    cv2.createAlignMTB().process(imgs, imgs)
    fused = cv2.createMergeMertens().process(imgs)[:, :, ::-1]
    # the pyramid blend over- and undershoots [0, 1] near strong edges: bring it back linearly
    lo = min(0.0, float(np.percentile(fused, 0.01)))
    hi = max(1.0, float(np.percentile(fused, 99.99)))
    rgb = np.clip((fused - lo) / (hi - lo), 0, 1).astype(np.float32)
    return Photo(np.ascontiguousarray(rgb), " + ".join(p.source for p in photos), 8,
                 all(p.greyscale for p in photos), False, any(p.icc_converted for p in photos))


def clipped_share(rgb: np.ndarray) -> float:
    """Share of pixels whose luma is clipped (<= 2 or >= 253 of 255)."""
    luma = np.round((0.299 * rgb[..., 0] + 0.587 * rgb[..., 1] + 0.114 * rgb[..., 2]) * 255)
    return float(np.mean((luma <= 2) | (luma >= 253)))


def crop(rgb: np.ndarray, box: tuple[float, float, float, float]) -> np.ndarray:
    """The part of the photo inside ``box`` = (left, top, right, bottom) as fractions 0..1."""
    (top, bottom), (left, right) = _crop_bounds(rgb.shape[:2], box)
    out = rgb[top:bottom, left:right]
    if min(out.shape[:2]) < 16:
        raise KbpaintError(f"crop {box} leaves only {out.shape[1]}x{out.shape[0]} pixels")
    return np.ascontiguousarray(out)


def cropped_size(size: tuple[int, int], box: tuple[float, float, float, float]) -> tuple[int, int]:
    """(H, W) of what :func:`crop` keeps of a picture of ``size`` (H, W)."""
    (top, bottom), (left, right) = _crop_bounds(size, box)
    return bottom - top, right - left


def _crop_bounds(size, box) -> tuple[tuple[int, int], tuple[int, int]]:
    x0, y0, x1, y1 = box
    if not (0 <= x0 < x1 <= 1 and 0 <= y0 < y1 <= 1):
        raise KbpaintError(f"crop {box}: need 0 <= left < right <= 1 and 0 <= top < bottom <= 1")
    h, w = size
    return (int(round(y0 * h)), int(round(y1 * h))), (int(round(x0 * w)), int(round(x1 * w)))


def distort(rgb: np.ndarray, *, scale_x: float = 1.0, scale_y: float = 1.0, shear: float = 0.0) -> np.ndarray:
    """A small pre-distortion about the centre: horizontal and vertical scale, and a
    horizontal shear (x moves by ``shear`` times y); the canvas keeps its size."""
    import cv2

    if not (0.5 <= scale_x <= 2 and 0.5 <= scale_y <= 2 and -0.5 <= shear <= 0.5):
        raise KbpaintError("pre-distortion: scales must lie in 0.5..2 and the shear in -0.5..0.5")
    h, w = rgb.shape[:2]
    cx, cy = w / 2, h / 2
    m = np.array([[scale_x, shear, 0], [0, scale_y, 0]], np.float64)
    m[:, 2] = [cx - scale_x * cx - shear * cy, cy - scale_y * cy]
    return cv2.warpAffine(rgb, m, (w, h), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
