"""Reading and writing the files that pass between stages: atomically, with clear errors."""
from __future__ import annotations

import io
import json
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


def png_bytes(image: np.ndarray) -> bytes:
    """An 8- or 16-bit greyscale, RGB or RGBA image (RGB order) encoded as PNG."""
    import cv2

    img = np.asarray(image)
    if img.ndim == 3 and img.shape[2] in (3, 4):
        img = cv2.cvtColor(img, cv2.COLOR_RGB2BGR if img.shape[2] == 3 else cv2.COLOR_RGBA2BGRA)
    ok, buf = cv2.imencode(".png", img)
    if not ok:
        raise KbpaintError("could not encode PNG")
    return buf.tobytes()


def write_png(path: str | os.PathLike, image: np.ndarray) -> None:
    """Write an 8- or 16-bit greyscale, RGB or RGBA image (RGB order) as PNG, atomically."""
    write_atomic(path, png_bytes(image))


class Picture:
    """An 8-bit RGB(A) image that shows itself in a notebook (``_repr_png_``) and saves as PNG."""

    def __init__(self, array: np.ndarray, title: str = ""):
        self.array = np.asarray(array)
        self.title = title

    def __repr__(self) -> str:
        h, w = self.array.shape[:2]
        return f"<Picture {self.title + ' ' if self.title else ''}{w}x{h}>"

    def _repr_png_(self) -> bytes:
        return png_bytes(self.array)

    def save(self, path: str | os.PathLike) -> None:
        write_png(path, self.array)


def colour_map(values: np.ndarray) -> np.ndarray:
    """Values in [0, 1] as an RGB image with the perceptually uniform 'viridis' colours."""
    import cv2

    v = np.clip(np.nan_to_num(np.asarray(values, dtype=np.float64)), 0.0, 1.0)
    bgr = cv2.applyColorMap(np.round(v * 255).astype(np.uint8), cv2.COLORMAP_VIRIDIS)
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


META = "__meta__"


def save_bundle(path: str | os.PathLike, kind: str, version: int, arrays: Mapping[str, np.ndarray],
                meta: dict) -> None:
    """A stage's output as one ``.npz`` file: its arrays by name (their own dtypes) and a JSON
    record (``format``, ``version`` and ``meta``) under ``__meta__``; no pickled objects."""
    record = json.dumps({"format": kind, "version": version, **meta}, sort_keys=True).encode()
    buf = io.BytesIO()
    np.savez_compressed(buf, **{META: np.frombuffer(record, np.uint8)}, **{k: np.asarray(v) for k, v in arrays.items()})
    write_atomic(path, buf.getvalue())


def load_bundle(path: str | os.PathLike, kind: str, version: int, *, what: str) -> tuple[dict[str, np.ndarray], dict]:
    """The arrays and the JSON record of a bundle written by :func:`save_bundle` (``what`` names
    it in messages, e.g. 'a percepts bundle'); a clear error
    when the file is another kind of bundle, another version, or no bundle at all."""
    arrays = load_arrays(path)
    if META not in arrays:
        raise KbpaintError(f"{path}: bare arrays, not {what}",
                           hint="stage files are written by 'kbpaint analyze -o DIR' and 'kbpaint infer -o FILE.npz'")
    try:
        record = json.loads(arrays.pop(META).tobytes().decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError):
        raise KbpaintError(f"{path}: its {META} record is not JSON; not {what}") from None
    if not isinstance(record, dict) or record.get("format") != kind:
        found = record.get("format") if isinstance(record, dict) else None
        raise KbpaintError(f"{path}: a {found or 'unknown'} file, not {what} ({kind})")
    if record.get("version") != version:
        raise KbpaintError(f"{path}: format version {record.get('version')} of {what}; this kbpaint reads version "
                           f"{version}", hint="write it again with this kbpaint")
    return arrays, record


def is_bundle(arrays: Mapping[str, np.ndarray]) -> bool:
    return META in arrays
