"""Reading and writing the files that pass between stages: every file a user names is read
through :func:`read_bytes` (a regular file, within a size limit), every set of outputs is
written through :class:`Outputs` (all replaced together, or none). docs/limits.md lists the limits.
"""
from __future__ import annotations

import io
import json
import os
import stat
import tempfile
import zipfile
from pathlib import Path
from typing import Mapping

import numpy as np

from .errors import KbpaintError

MiB = 2**20
#: The most a file of each kind may hold, in bytes (docs/limits.md says why).
LIMITS = {"knowledge file": 8 * MiB, "plan file": 1 * MiB, "stroke list": 512 * MiB, "bundle": 2048 * MiB,
          "photo": 256 * MiB, "map": 256 * MiB}
#: The most numbers one array of a bundle may hold (8192 x 8192 x 3, a photo at the largest working size).
MAX_ARRAY_ELEMENTS = 8192 * 8192 * 3


def _kind_of(mode: int) -> str | None:
    for test, name in ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a named pipe (FIFO)"),
                       (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"),
                       (stat.S_ISSOCK, "a socket")):
        if test(mode):
            return name
    return None if stat.S_ISREG(mode) else "not a regular file"


def read_bytes(path: str | os.PathLike, what: str, limit: int | None = None) -> bytes:
    """The bytes of the regular file ``path``, a ``what`` (a key of :data:`LIMITS`, or any
    name with ``limit``); a clear error for a missing file, a folder, a FIFO or a device
    (never opened, so never a hang) and a file over the limit (never read past it)."""
    p = Path(path)
    limit = LIMITS.get(what) if limit is None else limit
    try:
        st = p.stat()
    except FileNotFoundError:
        raise KbpaintError(f"{p}: no such {what}") from None
    except OSError as exc:
        raise KbpaintError(f"{p}: cannot read the {what} ({exc.strerror})") from None
    kind = _kind_of(st.st_mode)
    if kind:
        raise KbpaintError(f"{p}: {kind}, not a {what}")
    if limit is not None and st.st_size > limit:
        raise KbpaintError(f"{p}: {st.st_size / MiB:.1f} MiB, more than the {limit / MiB:g} MiB a {what} may be")
    try:
        with open(p, "rb") as f:
            data = f.read(limit + 1) if limit is not None else f.read()
    except OSError as exc:
        raise KbpaintError(f"{p}: cannot read the {what} ({exc.strerror})") from None
    if limit is not None and len(data) > limit:
        raise KbpaintError(f"{p}: more than the {limit / MiB:g} MiB a {what} may be")
    return data


def read_text(path: str | os.PathLike, what: str, limit: int | None = None) -> str:
    """:func:`read_bytes` decoded strictly as UTF-8 (the byte offset of a bad byte in the error)."""
    data = read_bytes(path, what, limit)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise KbpaintError(f"{path}: not UTF-8 text ({exc.reason} at byte {exc.start})") from None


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


class Outputs:
    """All the files a command writes, replaced together at the end or not at all.

    ``check`` every path before any work (its folder exists and is writable, it is not a
    folder, not one of the inputs); ``add`` writes each into a temporary file beside its
    target; ``commit`` renames them all. Leaving the ``with`` block by an error or a
    signal removes the temporary files and leaves every old file as it was.
    """

    def __init__(self, inputs=()):
        self.inputs = [Path(p) for p in inputs if p]
        self.pending: list[tuple[str, Path]] = []
        self.made: list[Path] = []

    def __enter__(self) -> "Outputs":
        return self

    def __exit__(self, kind, value, tb) -> None:
        if kind is not None:
            self.discard()

    def check(self, path: str | os.PathLike, option: str, *, suffix: str | None = None, folder: bool = False) -> Path:
        p = Path(path)
        if suffix and p.suffix.lower() != suffix:
            raise KbpaintError(f"{option} {p}: expected a {suffix} file")
        if folder:
            if p.exists() and not p.is_dir():
                raise KbpaintError(f"{option} {p}: exists and is not a folder")
            parent = p if p.is_dir() else p.parent
        else:
            if p.is_dir():
                raise KbpaintError(f"{option} {p}: is a folder; give a file name")
            parent = p.parent
        if not parent.exists():
            raise KbpaintError(f"{option} {p}: folder {parent} does not exist")
        if not os.access(parent, os.W_OK | os.X_OK):
            raise KbpaintError(f"{option} {p}: folder {parent} is not writable")
        for source in self.inputs:
            if p.exists() and source.exists() and os.path.samefile(p, source):
                raise KbpaintError(f"{option} {p}: is the input {source}; it would be overwritten")
        return p

    def folder(self, path: Path) -> Path:
        """Make the output folder ``path`` if needed (removed again if nothing is committed)."""
        if not path.exists():
            path.mkdir(parents=True)
            self.made.append(path)
        return path

    def add(self, path: str | os.PathLike, data: bytes) -> None:
        path = Path(path)
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
        self.pending.append((tmp, path))
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.chmod(tmp, 0o666 & ~_umask())

    def commit(self) -> None:
        for tmp, path in self.pending:
            os.replace(tmp, path)
        self.pending, self.made = [], []

    def discard(self) -> None:
        for tmp, _ in self.pending:
            if os.path.exists(tmp):
                os.unlink(tmp)
        for d in reversed(self.made):
            if d.is_dir() and not any(d.iterdir()):
                d.rmdir()
        self.pending, self.made = [], []


def npz_bytes(arrays: Mapping[str, np.ndarray], dtype=np.float32) -> bytes:
    buf = io.BytesIO()
    np.savez_compressed(buf, **{k: np.asarray(v, dtype=dtype) for k, v in arrays.items()})
    return buf.getvalue()


def load_arrays(path: str | os.PathLike) -> dict[str, np.ndarray]:
    """Arrays of a ``.npz`` file (no pickled objects), by name; each array's header is read
    first, so one that would expand past :data:`MAX_ARRAY_ELEMENTS` is refused unread."""
    path = Path(path)
    data = read_bytes(path, "bundle")
    try:
        with zipfile.ZipFile(io.BytesIO(data)) as z:
            for info in z.infolist():
                with z.open(info) as f:
                    major, _ = np.lib.format.read_magic(f)
                    read = np.lib.format.read_array_header_1_0 if major == 1 else np.lib.format.read_array_header_2_0
                    shape, _, _ = read(f)
                if int(np.prod(shape, dtype=np.int64)) > MAX_ARRAY_ELEMENTS:
                    raise KbpaintError(f"{path}: array {info.filename.removesuffix('.npy')!r} of shape "
                                       f"{tuple(shape)} is larger than the {MAX_ARRAY_ELEMENTS:,} numbers allowed")
        with np.load(io.BytesIO(data), allow_pickle=False) as npz:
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

    @classmethod
    def of_map(cls, values: np.ndarray, lo: float, hi: float, title: str) -> "Picture":
        """A map of ``values`` over [lo, hi] in viridis."""
        return cls(colour_map((np.asarray(values) - lo) / max(hi - lo, 1e-9)), title)


def colour_map(values: np.ndarray) -> np.ndarray:
    """Values in [0, 1] as an RGB image with the perceptually uniform 'viridis' colours."""
    import cv2

    v = np.clip(np.nan_to_num(np.asarray(values, dtype=np.float64)), 0.0, 1.0)
    bgr = cv2.applyColorMap(np.round(v * 255).astype(np.uint8), cv2.COLORMAP_VIRIDIS)
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


META = "__meta__"


def bundle_bytes(kind: str, version: int, arrays: Mapping[str, np.ndarray], meta: dict) -> bytes:
    """A stage's output as one ``.npz`` file: its arrays by name (their own dtypes) and a JSON
    record (``format``, ``version`` and ``meta``) under ``__meta__``; no pickled objects."""
    record = json.dumps({"format": kind, "version": version, **meta}, sort_keys=True).encode()
    buf = io.BytesIO()
    np.savez_compressed(buf, **{META: np.frombuffer(record, np.uint8)}, **{k: np.asarray(v) for k, v in arrays.items()})
    return buf.getvalue()


def load_bundle(path: str | os.PathLike, kind: str, version: int, *, what: str) -> tuple[dict[str, np.ndarray], dict]:
    """The arrays and the JSON record of a bundle made by :func:`bundle_bytes` (``what`` names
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
