"""Studies at scale: every combination of photos x knowledge variants x seeds, painted as
pure tasks whose outputs are files, on a local process pool or a Dask cluster.

A batch is planned in the calling process (:func:`plan_batch`): each photo is hashed, each
variant's knowledge is compiled once and checked, and every painting gets a key, a
content hash of (photo bytes, knowledge, options, seed, kbpaint version). Perception runs
once per photo and perception settings and is saved as a percepts bundle; every
painting of that photo reuses it. A painting task writes its PNG (and stroke list), then
its record, each atomically; a task whose record is there is done, so running the same
batch again skips it. :func:`run_batch` executes the plan with an executor from
:mod:`kbpaint.executors`; :func:`write_results` writes the table and the sheet.
"""
from __future__ import annotations

import hashlib
import itertools
import json
import re
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence

from kbpaint.engine.errors import KbpaintError, Problem

PHOTO_SUFFIXES = (".jpg", ".jpeg", ".png", ".tif", ".tiff")
#: Paintings a batch may plan (photos x variants x seeds); more is a mistake in a sweep.
MAX_PAINTINGS = 100_000


# -- what to paint ------------------------------------------------------------------------
@dataclass(frozen=True)
class Variant:
    """One knowledge variant: a style (None for none) and parameter values."""

    style: str | None = None
    settings: tuple[tuple[str, float], ...] = ()

    @property
    def label(self) -> str:
        parts = [self.style or "default"] + [f"{n}={v:g}" for n, v in self.settings]
        return " ".join(parts)

    @property
    def slug(self) -> str:
        return re.sub(r"[^A-Za-z0-9.=+-]+", "_", self.label.replace(" ", "_"))[:120]


def sweep(text: str) -> tuple[str, list[float]]:
    """``NAME=V1,V2,...`` or ``NAME=START:STOP:COUNT`` (COUNT values from START to STOP)."""
    name, sep, values = text.partition("=")
    name = name.strip()
    if not sep or not name:
        raise KbpaintError(f"--set {text!r}: expected NAME=V1,V2,... or NAME=START:STOP:COUNT")
    try:
        if ":" in values:
            start, stop, count = values.split(":")
            n = int(count)
            if not 1 <= n <= 1000:
                raise ValueError
            a, b = float(start), float(stop)
            numbers = [a] if n == 1 else [a + (b - a) * i / (n - 1) for i in range(n)]
        else:
            numbers = [float(v) for v in values.split(",")]
    except ValueError:
        raise KbpaintError(f"--set {text!r}: expected numbers as V1,V2,... or START:STOP:COUNT "
                           "(a whole COUNT in 1..1000)") from None
    if any(v != v or v in (float("inf"), float("-inf")) for v in numbers):
        raise KbpaintError(f"--set {text!r}: values must be finite numbers")
    return name, [round(v, 12) for v in numbers]


def variants(styles: Sequence[str | None], sweeps: Sequence[tuple[str, Sequence[float]]]) -> list[Variant]:
    """Every combination of the styles and the swept parameter values, in order."""
    names = [n for n, _ in sweeps]
    if len(set(names)) != len(names):
        raise KbpaintError(f"--set: a parameter is swept twice ({', '.join(sorted({n for n in names if names.count(n) > 1}))})")
    out = []
    for style in styles or [None]:
        for values in itertools.product(*[v for _, v in sweeps]):
            out.append(Variant(None if style in (None, "", "default") else style, tuple(zip(names, values))))
    return list(dict.fromkeys(out))


def photo_files(paths: Iterable[Path]) -> list[Path]:
    """The photos named: files as given, folders as the photos directly inside them."""
    out: list[Path] = []
    for p in paths:
        p = Path(p)
        if p.is_dir():
            out += sorted(f for f in p.iterdir() if f.suffix.lower() in PHOTO_SUFFIXES and f.is_file())
        else:
            out.append(p)
    return list(dict.fromkeys(out))


@dataclass(frozen=True)
class Options:
    """What every painting of the batch shares."""

    long_side: int = 1024
    size: int | None = None
    faces: str = "auto"
    face: int = 0
    require_face: bool = False
    follow_planes: bool = True
    strokes: bool = False

    def perception(self) -> dict:
        return {"long_side": self.long_side, "faces": self.faces, "face": self.face}


# -- tasks: pure functions of their fields, whose results are files -----------------------
@dataclass(frozen=True)
class PerceptionTask:
    photo: str              # the path as given
    key: str                # content hash of photo, perception settings, options, version
    bundle: str             # where the percepts bundle goes
    knowledge_base: object  # compiled; only its perception.* parameters are read
    options: Options


@dataclass(frozen=True)
class PaintTask:
    photo: str
    key: str
    percepts: str           # the perception task's bundle
    knowledge_base: object  # the variant's, compiled once in the planning process
    variant: Variant
    seed: int
    options: Options
    out: str                # OUT/, the batch's folder
    painting: str           # relative to out
    strokes: str | None
    record: str


def _threads_one() -> None:
    """A task on a pool or cluster shares the machine with other tasks: one thread each."""
    import cv2

    cv2.setNumThreads(1)


def perceive_task(task: PerceptionTask) -> dict:
    """Perception of one photo, saved as a percepts bundle; a record of what happened."""
    from kbpaint.engine.perception.analysis import Options as PerceptionOptions
    from kbpaint.engine.perception.analysis import analyze
    from kbpaint.engine.perception.photo import read_photo
    from kbpaint.engine.perception.settings import Perception

    _threads_one()
    start = time.perf_counter()
    try:
        photo = read_photo(task.photo, long_side=task.options.long_side)
        o = task.options
        analysis = analyze(photo, options=PerceptionOptions(long_side=o.long_side, face_index=o.face, faces=o.faces),
                           settings=Perception.from_parameters(task.knowledge_base.parameters))
        if o.require_face and not analysis.faces:
            raise KbpaintError(f"{task.photo}: no face found (--require-face)")
        analysis.save(task.bundle)
    except KbpaintError as exc:
        return {"key": task.key, "ok": False, "error": "; ".join(p.message for p in exc.problems)}
    record = {"key": task.key, "ok": True, "seconds": round(time.perf_counter() - start, 3),
              "faces": len(analysis.faces), "notes": analysis.notes}
    from kbpaint.engine.files import write_atomic

    write_atomic(task.bundle + ".json", json.dumps(record).encode())
    return record


def paint_task(task: PaintTask) -> dict:
    """One painting from saved percepts: PNG (and stroke list), critique, then its record."""
    from kbpaint.engine.annotations import annotate
    from kbpaint.engine.critique import of_painting
    from kbpaint.engine.files import write_atomic
    from kbpaint.engine.perception.analysis import Analysis
    from kbpaint.renderer.brush import Brush
    from kbpaint.renderer.planner import plan_strokes
    from kbpaint.renderer.raster import encode_png, render

    _threads_one()
    seconds = {}
    clock = time.perf_counter()

    def lap(stage):
        nonlocal clock
        now = time.perf_counter()
        seconds[stage] = round(now - clock, 3)
        clock = now

    kb, o = task.knowledge_base, task.options
    analysis = Analysis.load(task.percepts)
    lap("load")
    annotations = annotate(analysis, kb.infer(analysis.percepts, workers=1), style=task.variant.style)
    lap("infer")
    brush = Brush.from_parameters(annotations.parameters, follow_planes=o.follow_planes)
    strokes = plan_strokes(annotations, seed=task.seed, brush=brush)
    strokes.meta["style"] = task.variant.style or "default"
    lap("plan")
    size = o.size or max(annotations.shape)
    image = render(strokes, size)
    out = Path(task.out)
    write_atomic(out / task.painting, encode_png(image))
    if task.strokes:
        write_atomic(out / task.strokes, strokes.to_json().encode())
    lap("render")
    checks = of_painting(analysis, image)
    lap("critique")
    row = {"status": "done", "key": task.key, "photo": task.photo, "variant": task.variant.label,
           "style": task.variant.style or "default", **{f"set.{n}": v for n, v in task.variant.settings},
           "seed": task.seed, "painting": task.painting, "strokes_file": task.strokes or "",
           "width": int(image.shape[1]), "height": int(image.shape[0]), "strokes": len(strokes.strokes),
           "layers": strokes.meta.get("layers"), **{f"seconds.{k}": v for k, v in seconds.items()},
           "critique.met": sum(c.ok for c in checks), "critique.checks": len(checks)}
    for c in checks:
        name = critique_column(c.checks)
        row[f"critique.{name}"] = c.painting
        if c.photo is not None:
            row[f"critique.{name}.photo"] = c.photo
        row[f"critique.{name}.ok"] = c.ok
    write_atomic(out / task.record, json.dumps(row).encode())
    return row


def critique_column(checks: str) -> str:
    """A check's column name: the rule or fact it checks, without its section, e.g. ``detail-at-centre``."""
    return re.sub(r"[^a-z0-9]+", "-", re.sub(r"\(.*?\)", "", checks).lower()).strip("-")


# -- the plan ---------------------------------------------------------------------------
@dataclass
class Batch:
    """Every task of a batch, and what was refused before any task (unreadable photos)."""

    out: Path
    photos: list[str]
    variants: list[Variant]
    seeds: list[int]
    perceptions: list[PerceptionTask]
    paintings: list[PaintTask]
    refused: dict[str, str] = field(default_factory=dict)   # photo -> why it was not planned

    def done(self, task: PaintTask) -> dict | None:
        """The record of a painting an earlier run finished, if its files are all there."""
        record = self.out / task.record
        try:
            row = json.loads(record.read_text())
        except (OSError, ValueError):
            return None
        files = [task.painting] + ([task.strokes] if task.strokes else [])
        return row if row.get("status") == "done" and all((self.out / f).is_file() for f in files) else None


def _digest(data) -> str:
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode()).hexdigest()


def knowledge_fingerprint(kb) -> str:
    """A hash of what decides a knowledge base: its files' contents in order and its
    parameter values (after the style and the settings)."""
    h = hashlib.sha256()
    for f in kb.knowledge.files:
        h.update(hashlib.sha256(Path(f).read_bytes()).digest())
    h.update(json.dumps(kb.parameters, sort_keys=True).encode())
    h.update(json.dumps(kb.knowledge.style or "").encode())
    return h.hexdigest()


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("kbpaint")
    except PackageNotFoundError:
        return "unknown"


def plan_batch(photos: Sequence[Path], out: Path, *, variants: Sequence[Variant], seeds: Sequence[int] = (0,),
               options: Options = Options(), knowledge: Sequence[Path] = (), extend: Sequence[Path] = ()) -> Batch:
    """Hash the photos, compile each variant's knowledge once, and key every task.

    Raises :class:`KbpaintError` for what makes the whole batch meaningless (a variant
    whose knowledge does not compile, no photos, too many paintings); a photo that cannot
    be read is only left out, with the reason, in :attr:`Batch.refused`."""
    import kbpaint
    from kbpaint.engine.files import read_bytes

    files = photo_files(photos)
    if not files:
        raise KbpaintError("no photos given", hint="kbpaint batch PHOTO... -o OUT/ (files or folders of photos)")
    total = len(files) * len(variants) * len(seeds)
    if total > MAX_PAINTINGS:
        raise KbpaintError(f"the batch would paint {total:,} paintings, more than {MAX_PAINTINGS:,}",
                           hint="sweep fewer values")
    bases = list(knowledge) or None
    kbs = {}
    for v in variants:
        try:
            kbs[v] = kbpaint.knowledge_base(bases, extend=list(extend), style=v.style, set=dict(v.settings))
        except KbpaintError as exc:
            if len(variants) > 1:
                exc.problems.append(Problem(f"(in the variant '{v.label}')", severity="note"))
            raise
    version = _version()
    fingerprints = {v: knowledge_fingerprint(kb) for v, kb in kbs.items()}
    percepts_dir, paintings_dir, records_dir = out / "percepts", out / "paintings", out / "records"
    batch = Batch(out, [str(f) for f in files], list(variants), list(seeds), [], [])
    for f in files:
        try:
            photo_hash = hashlib.sha256(read_bytes(f, "photo")).hexdigest()
        except KbpaintError as exc:  # its paintings are planned, to be recorded as failed
            batch.refused[str(f)] = exc.problems[0].message
            photo_hash = f"unreadable {f}"
        stem = re.sub(r"[^A-Za-z0-9_-]+", "_", f.stem)[:60]
        perceptions: dict[str, PerceptionTask] = {}
        for v in variants:
            kb = kbs[v]
            pset = {k: val for k, val in kb.parameters.items() if k.startswith("perception.")}
            pkey = _digest({"photo": photo_hash, "perception": pset, "options": options.perception(),
                            "require_face": options.require_face, "version": version})
            if pkey not in perceptions:
                perceptions[pkey] = PerceptionTask(str(f), pkey, str(percepts_dir / f"{stem}-{pkey[:12]}.npz"),
                                                   kb, options)
            for seed in seeds:
                key = _digest({"photo": photo_hash, "knowledge": fingerprints[v], "options": options.__dict__,
                               "seed": seed, "version": version})
                name = f"{stem}__{v.slug}__seed{seed}__{key[:10]}"
                batch.paintings.append(PaintTask(
                    str(f), key, perceptions[pkey].bundle, kb, v, seed, options, str(out),
                    str(Path("paintings") / f"{name}.png"),
                    str(Path("paintings") / f"{name}.json") if options.strokes else None,
                    str(Path("records") / f"{key}.json")))
        if str(f) not in batch.refused:
            batch.perceptions += perceptions.values()
    for d in (out, percepts_dir, paintings_dir, records_dir):
        d.mkdir(parents=True, exist_ok=True)
    return batch


# -- running it -------------------------------------------------------------------------
@dataclass
class Outcome:
    """What a run of a batch gave: a row per painting, in the plan's order."""

    rows: list[dict]
    skipped: int          # done by an earlier run
    perceived: int        # perception tasks run now
    perception_seconds: float
    seconds: float
    interrupted: bool = False

    @property
    def failed(self) -> list[dict]:
        return [r for r in self.rows if r["status"] == "failed"]


def _row(task: PaintTask, status: str, error: str = "") -> dict:
    return {"status": status, "key": task.key, "photo": task.photo, "variant": task.variant.label,
            "style": task.variant.style or "default", **{f"set.{n}": v for n, v in task.variant.settings},
            "seed": task.seed, "painting": "", "error": error}


def run_batch(batch: Batch, executor, *, progress: Callable[[int, int, int, dict | None], None] | None = None,
              paint: Callable[[PaintTask], dict] = paint_task) -> Outcome:
    """Run the batch's tasks on ``executor`` (see :mod:`kbpaint.executors`): first the
    perception each painting needs, then the paintings; skips what an earlier run finished.
    ``progress(done, total, failed, row)`` is called after each painting. Ctrl-C stops the
    executor and returns what finished, with ``interrupted`` set."""
    start = time.perf_counter()
    rows: dict[str, dict] = {}
    for t in batch.paintings:
        if t.photo in batch.refused:
            rows[t.key] = _row(t, "failed", batch.refused[t.photo])
        elif (row := batch.done(t)) is not None:
            rows[t.key] = row
    skipped = sum(r["status"] == "done" for r in rows.values())
    todo = [t for t in batch.paintings if t.key not in rows]
    needed = {t.percepts for t in todo}
    perceptions = [p for p in batch.perceptions if p.bundle in needed and not _perceived(p)]
    total, done, failed = len(batch.paintings), len(rows), sum(r["status"] == "failed" for r in rows.values())
    if progress:
        progress(done, total, failed, None)
    interrupted = False
    perception_seconds = 0.0
    try:
        broken: dict[str, str] = {}
        for task, result in executor.run(perceive_task, perceptions):
            if isinstance(result, BaseException) or not result.get("ok"):
                broken[task.bundle] = result.get("error") if isinstance(result, dict) else _why(result)
            else:
                perception_seconds += result["seconds"]
        for t in todo:
            if t.percepts in broken:
                rows[t.key] = _row(t, "failed", f"perception: {broken[t.percepts]}")
                done, failed = done + 1, failed + 1
                if progress:
                    progress(done, total, failed, rows[t.key])
        for task, result in executor.run(paint, [t for t in todo if t.key not in rows]):
            row = _row(task, "failed", _why(result)) if isinstance(result, BaseException) else result
            rows[task.key] = row
            done, failed = done + 1, failed + (row["status"] == "failed")
            if progress:
                progress(done, total, failed, row)
    except KeyboardInterrupt:
        interrupted = True
        executor.stop()
    # a task may have finished its files while the interruption was on its way here
    ordered = [rows.get(t.key) or batch.done(t) or _row(t, "not run") for t in batch.paintings]
    return Outcome(ordered, skipped, len(perceptions), perception_seconds, time.perf_counter() - start, interrupted)


def _perceived(task: PerceptionTask) -> bool:
    return Path(task.bundle).is_file() and Path(task.bundle + ".json").is_file()


def _why(exc: BaseException) -> str:
    if isinstance(exc, KbpaintError):
        return "; ".join(p.message for p in exc.problems)
    return f"{type(exc).__name__}: {exc}".rstrip(": ")


# -- results ----------------------------------------------------------------------------
def columns(rows: Sequence[Mapping]) -> list[str]:
    """Every column of the rows, in first-seen order."""
    return list(dict.fromkeys(k for r in rows for k in r))


def table_csv(rows: Sequence[Mapping]) -> bytes:
    import csv
    import io

    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=columns(rows), lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({k: ("" if v is None else v) for k, v in r.items()})
    return buf.getvalue().encode()


def table_parquet(rows: Sequence[Mapping]) -> bytes | None:
    """The rows as Parquet, or None when pyarrow is not installed."""
    try:
        import pyarrow as pa
        import pyarrow.parquet as pq
    except ImportError:
        return None
    import io

    cols = columns(rows)
    table = pa.Table.from_pylist([{k: r.get(k) for k in cols} for r in rows])
    buf = io.BytesIO()
    pq.write_table(table, buf)
    return buf.getvalue()


def write_results(batch: Batch, outcome: Outcome, *, cell: int = 256) -> list[Path]:
    """``results.csv`` (and ``results.parquet`` with pyarrow) and ``sheet.png``; the paths written."""
    from kbpaint.engine.files import write_atomic

    out = []
    write_atomic(batch.out / "results.csv", table_csv(outcome.rows))
    out.append(batch.out / "results.csv")
    parquet = table_parquet(outcome.rows)
    if parquet is not None:
        write_atomic(batch.out / "results.parquet", parquet)
        out.append(batch.out / "results.parquet")
    from kbpaint.engine.files import png_bytes

    write_atomic(batch.out / "sheet.png", png_bytes(contact_sheet(batch, outcome.rows, cell=cell)))
    out.append(batch.out / "sheet.png")
    return out


def contact_sheet(batch: Batch, rows: Sequence[Mapping], *, cell: int = 256):
    """The grid of paintings, a row per photo and a column per variant and seed, labelled."""
    import numpy as np
    from PIL import Image, ImageDraw, ImageFont

    columns_ = [(v, s) for v in batch.variants for s in batch.seeds]
    by = {(r["photo"], r["variant"], r["seed"]): r for r in rows}
    font = ImageFont.load_default(size=max(10, cell // 18))
    head, side, pad = cell // 5, cell // 2, 4
    sheet = Image.new("RGB", (side + len(columns_) * (cell + pad), head + len(batch.photos) * (cell + pad)),
                      (250, 248, 244))
    draw = ImageDraw.Draw(sheet)
    for j, (v, s) in enumerate(columns_):
        label = v.label + (f" seed {s}" if len(batch.seeds) > 1 else "")
        draw.text((side + j * (cell + pad) + 2, 2), _fit(draw, label, font, cell), fill=(30, 30, 30), font=font)
    for i, photo in enumerate(batch.photos):
        y = head + i * (cell + pad)
        draw.text((2, y + 2), _fit(draw, Path(photo).stem, font, side - 4), fill=(30, 30, 30), font=font)
        for j, (v, s) in enumerate(columns_):
            x = side + j * (cell + pad)
            row = by.get((photo, v.label, s))
            if row and row["status"] == "done":
                with Image.open(batch.out / row["painting"]) as im:
                    im = im.convert("RGB")
                    im.thumbnail((cell, cell))
                    sheet.paste(im, (x + (cell - im.width) // 2, y + (cell - im.height) // 2))
                if "critique.met" in row:
                    draw.text((x + 2, y + cell - font.size - 4), f"{row['critique.met']}/{row['critique.checks']}",
                              fill=(255, 255, 255), font=font, stroke_width=2, stroke_fill=(0, 0, 0))
            else:
                draw.rectangle((x, y, x + cell - 1, y + cell - 1), fill=(200, 196, 190))
                draw.text((x + 4, y + 4), row["status"] if row else "not run", fill=(120, 0, 0), font=font)
    return np.asarray(sheet)


def _fit(draw, text: str, font, width: int) -> str:
    """``text`` cut short with an ellipsis to fit ``width`` pixels."""
    if draw.textlength(text, font=font) <= width:
        return text
    while text and draw.textlength(text + "…", font=font) > width:
        text = text[:-1]
    return text + "…"


def summary(batch: Batch, outcome: Outcome) -> str:
    """A few lines: counts, time, perception reuse, and per variant the critique checks met."""
    done = [r for r in outcome.rows if r["status"] == "done"]
    lines = [f"{len(outcome.rows)} paintings: {len(done)} done ({outcome.skipped} by an earlier run), "
             f"{len(outcome.failed)} failed"
             + (f", {sum(r['status'] == 'not run' for r in outcome.rows)} not run (interrupted)"
                if outcome.interrupted else "") + f", in {outcome.seconds:.1f} s"]
    if outcome.perceived:
        lines.append(f"perception: {outcome.perceived} run{'s' * (outcome.perceived != 1)} ({outcome.perception_seconds:.1f} s), each reused by "
                     f"{len(batch.paintings) / max(1, len(batch.perceptions)):.1f} paintings on average")
    for v in batch.variants:
        mine = [r for r in done if r["variant"] == v.label]
        if mine:
            met = sum(r.get("critique.met", 0) for r in mine)
            of = sum(r.get("critique.checks", 0) for r in mine)
            lines.append(f"  {v.label}: critique {met}/{of} checks met over {len(mine)} paintings")
    why: dict[tuple[str, str], int] = {}
    for r in outcome.failed:
        why[(r["photo"], r["error"])] = why.get((r["photo"], r["error"]), 0) + 1
    for (photo, error), n in why.items():
        lines.append(f"  failed: {photo} ({n} painting{'s' * (n > 1)}): {error}")
    return "\n".join(lines)
