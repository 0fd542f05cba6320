"""Rasterising while the strokes are planned: the planner hands each layer's strokes to a
forked process (:class:`PipelinedRaster`), which draws them (:class:`.raster.Canvas`) while
the planner works out the next layer; the finished painting comes back through an
anonymous shared mapping (inherited over the fork: no named segment, and no resource
tracker process to clean one up). A thread writes the batches into the pipe, so that the
planner never waits for the drawing process to read a layer while it still draws an
earlier one. The same strokes are drawn in the same order as :func:`.raster.render` draws
them, so the pixels are the same. Where no process can be forked (a platform without
``fork``, or inside a daemonic worker such as a ``multiprocessing.Pool``'s) the strokes are
drawn here, as they come.
"""
from __future__ import annotations

import mmap
import multiprocessing as mp
import queue
import threading
from multiprocessing.reduction import ForkingPickler

import numpy as np

from kbpaint.engine.processes import can_fork, started

from . import melt, pickup
from .brush import Brush
from .model import StrokeList
from .planner import plan_strokes
from .raster import Canvas

#: Seconds between looks at whether the drawing process is still alive while waiting for it.
POLL = 0.5


def plan_and_render(annotations, long_side: int, *, seed: int = 0, brush: Brush | None = None,
                    progress=None) -> tuple[StrokeList, np.ndarray]:
    """:func:`.planner.plan_strokes` and the painting of its strokes at ``long_side``
    (:func:`.raster.render`'s pixels), drawn while they are planned."""
    b = brush or Brush.from_parameters(annotations.parameters)
    h, w = annotations.shape
    with PipelinedRaster(StrokeList(w, h, b.ground, [], paint=b.marks()), long_side) as raster:
        strokes = plan_strokes(annotations, seed=seed, brush=b, progress=progress, sink=raster.add)
        return strokes, raster.image()


class PipelinedRaster:
    """The painting of ``canvas`` (a stroke list giving the shape, ground and ``paint``
    record; its strokes are ignored) at ``long_side`` pixels: strokes are handed over with
    :meth:`add`, in painting order, and :meth:`image` returns the finished painting."""

    def __init__(self, canvas: StrokeList, long_side: int):
        self._local = None
        if not can_fork():
            self._local = Canvas(canvas, long_side, relief=True)
            return
        melt.kernel()  # loaded here, before the fork, so that the drawing process has them (and no lock held)
        pickup.kernel()
        aw, ah = canvas.aspect
        self._shape = (max(1, round(ah * long_side)), max(1, round(aw * long_side)), 4)
        self._shm = mmap.mmap(-1, int(np.prod(self._shape)))  # MAP_SHARED: the drawing process writes here
        ctx = mp.get_context("fork")
        self._conn, child = ctx.Pipe()
        self._proc = ctx.Process(target=_draw_all, args=(canvas, long_side, child, self._shm, self._shape),
                                 daemon=True)
        started([self._proc])
        child.close()
        self._outbox: queue.SimpleQueue = queue.SimpleQueue()
        self._stopped = False  # the drawing process stopped reading: the pipe is broken
        self._sender = threading.Thread(target=self._send_all, name="kbpaint-strokes", daemon=True)
        self._sender.start()

    def add(self, strokes) -> None:
        strokes = list(strokes)
        if self._local is not None:
            self._local.add(strokes)
        elif strokes:
            self._send(strokes)

    def image(self) -> np.ndarray:
        """RGBA uint8, as :func:`.raster.render` draws the strokes added."""
        if self._local is not None:
            return self._local.image()
        try:
            self._send(None)
            self._stop_sending(timeout=None)
            self._reply()
            return np.ndarray(self._shape, np.uint8, buffer=self._shm).copy()
        finally:
            self.close()

    def _send(self, message) -> None:
        """Queue ``message`` (pickled here, written by the sender thread) for the drawing process."""
        if self._stopped:  # the drawing process has stopped: say why
            self._reply()
            raise RuntimeError("the drawing process stopped")
        self._outbox.put(bytes(ForkingPickler.dumps(message)))

    def _send_all(self) -> None:
        """The sender thread: write each queued message into the pipe, until the end (None)."""
        while (data := self._outbox.get()) is not None:
            try:
                self._conn.send_bytes(data)
            except OSError:
                self._stopped = True
                return

    def _stop_sending(self, timeout: float | None) -> bool:
        """End the sender thread once what is queued is written; whether it ended in ``timeout``."""
        if self._sender.is_alive():
            self._outbox.put(None)
            self._sender.join(timeout)
        return not self._sender.is_alive()

    def _reply(self) -> None:
        """Wait for the drawing process's word; raise if it failed or died."""
        while not self._conn.poll(POLL):
            if not self._proc.is_alive():
                raise RuntimeError(f"the drawing process died (exit code {self._proc.exitcode})")
        try:
            status, message = self._conn.recv()
        except EOFError:
            raise RuntimeError(f"the drawing process died (exit code {self._proc.exitcode})") from None
        if status != "ok":
            raise RuntimeError(f"the drawing process failed: {message}")

    def close(self) -> None:
        """Stop the drawing process (if it still runs) and free the shared memory."""
        if self._local is not None or self._shm is None:
            return
        if not self._stop_sending(timeout=POLL):  # blocked on a drawing process that reads no more
            self._proc.kill()  # which ends the write
            self._sender.join()
        self._conn.close()
        self._proc.join(timeout=POLL)
        if self._proc.is_alive():
            self._proc.kill()
            self._proc.join()
        self._shm.close()
        self._shm = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def _draw_all(canvas: StrokeList, long_side: int, conn, shm, shape) -> None:
    """The forked process (it inherits ``canvas``, nothing is copied): draw each batch
    received until ``None``, then write the painting."""
    try:
        raster = Canvas(canvas, long_side, relief=True)
        while (batch := conn.recv()) is not None:
            raster.add(batch)
        np.ndarray(shape, np.uint8, buffer=shm)[:] = raster.image()
        conn.send(("ok", None))
    except EOFError:  # the planner gave up: nothing to draw
        pass
    except BaseException as exc:  # reported to the parent, which raises it
        conn.send(("error", f"{type(exc).__name__}: {exc}"))
    finally:
        conn.close()
