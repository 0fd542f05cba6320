"""Reading and writing the files that pass between stages: atomically, with clear errors."""
from __future__ import annotations

import io
import os
import tempfile
import zipfile
from pathlib import Path
from typing import Mapping

import numpy as np

from .errors import KbpaintError


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path: str | os.PathLike, data: bytes) -> None:
    """Write ``data`` to ``path`` through a temporary file in the same folder, then rename;
    the file gets the permissions an ordinary write would (0666 less the umask), not the
    temporary file's private 0600."""
    path = Path(path)
    if path.parent and not path.parent.exists():
        raise KbpaintError(f"{path}: folder {path.parent} does not exist")
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent or ".")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def save_arrays(path: str | os.PathLike, arrays: Mapping[str, np.ndarray], dtype=np.float32) -> None:
    buf = io.BytesIO()
    np.savez_compressed(buf, **{k: np.asarray(v, dtype=dtype) for k, v in arrays.items()})
    write_atomic(path, buf.getvalue())


def load_arrays(path: str | os.PathLike) -> dict[str, np.ndarray]:
    """Arrays of a ``.npz`` file (no pickled objects), by name."""
    path = Path(path)
    if not path.is_file():
        raise KbpaintError(f"{path}: no such file")
    try:
        with np.load(path, allow_pickle=False) as npz:
            return {k: npz[k] for k in npz.files}
    except (zipfile.BadZipFile, ValueError, OSError, EOFError) as exc:
        raise KbpaintError(f"{path}: not a readable .npz array file ({exc})",
                           hint="write percepts with numpy.savez or 'kbpaint analyze'") from None


def write_png(path: str | os.PathLike, image: np.ndarray) -> None:
    """Write an 8- or 16-bit greyscale, RGB or RGBA image (RGB order) as PNG, atomically."""
    import cv2

    img = np.asarray(image)
    if img.ndim == 3 and img.shape[2] in (3, 4):
        img = cv2.cvtColor(img, cv2.COLOR_RGB2BGR if img.shape[2] == 3 else cv2.COLOR_RGBA2BGRA)
    ok, buf = cv2.imencode(".png", img)
    if not ok:
        raise KbpaintError(f"{path}: could not encode PNG")
    write_atomic(path, buf.tobytes())


def colour_map(values: np.ndarray) -> np.ndarray:
    """Values in [0, 1] as an RGB image with the perceptually uniform 'viridis' colours."""
    import cv2

    v = np.clip(np.nan_to_num(np.asarray(values, dtype=np.float64)), 0.0, 1.0)
    bgr = cv2.applyColorMap(np.round(v * 255).astype(np.uint8), cv2.COLORMAP_VIRIDIS)
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
