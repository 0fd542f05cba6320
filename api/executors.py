"""Where a batch's tasks run: in this process, on a local process pool, or on a Dask cluster.

Each executor's ``run(fn, tasks)`` yields ``(task, result)`` as tasks finish, ``result``
being ``fn(task)`` or the exception that task ended with; ``stop()`` ends the work under
way (on Ctrl-C) and ``close()`` releases the workers. A task is a picklable value and
``fn`` a module-level function, so the same tasks run anywhere; what a task makes is
files, written atomically, so a task cut short leaves nothing half-written.

A worker process that dies takes only its tasks with it: they are run again, up to
``retries`` times, and otherwise reported as :class:`WorkerDied`.
"""
from __future__ import annotations

import os
from typing import Callable, Iterable, Iterator

from kbpaint.engine.errors import KbpaintError


class WorkerDied(RuntimeError):
    """A task's worker process died (killed, out of memory) on every attempt."""


class Serial:
    """One task after another in this process (``--workers 1``)."""

    name = "this process"

    def run(self, fn: Callable, tasks: Iterable) -> Iterator[tuple[object, object]]:
        for task in tasks:
            try:
                yield task, fn(task)
            except Exception as exc:  # recorded as the task's failure; the batch goes on
                yield task, exc

    def stop(self) -> None:
        pass

    def close(self) -> None:
        pass


def _worker_start() -> None:
    """A pool worker leaves Ctrl-C to the batch, and ends a task it is told to stop (SIGTERM)
    by an exception, so that the task's temporary files are removed on the way out."""
    import signal
    import sys

    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))


class Pool:
    """A local pool of ``workers`` processes (started fresh, not forked, so no thread or
    lock of this process is copied into them). At most ``workers`` tasks are in flight, so
    when a worker dies only the tasks then running are charged an attempt."""

    def __init__(self, workers: int, retries: int = 2):
        self.workers, self.retries = workers, retries
        self.name = f"a pool of {workers} processes"
        self._pool = None

    def _executor(self):
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        if self._pool is None:
            self._pool = ProcessPoolExecutor(self.workers, mp_context=mp.get_context("spawn"),
                                             initializer=_worker_start)
        return self._pool

    def run(self, fn: Callable, tasks: Iterable) -> Iterator[tuple[object, object]]:
        from concurrent.futures import FIRST_COMPLETED, wait
        from concurrent.futures.process import BrokenProcessPool

        queue = [(t, 0) for t in tasks]
        queue.reverse()
        flying: dict = {}
        while queue or flying:
            while queue and len(flying) < self.workers:
                task, attempts = queue.pop()
                flying[self._executor().submit(fn, task)] = (task, attempts)
            finished, _ = wait(flying, return_when=FIRST_COMPLETED)
            broken = False
            for future in finished:
                task, attempts = flying.pop(future)
                exc = future.exception()
                if isinstance(exc, BrokenProcessPool):
                    broken = True
                    if attempts < self.retries:
                        queue.append((task, attempts + 1))
                    else:
                        yield task, WorkerDied(f"its worker died on all {attempts + 1} attempts")
                else:
                    yield task, exc if exc is not None else future.result()
            if broken:  # a dead worker breaks the whole pool: every task still in it goes again
                for future, (task, attempts) in list(flying.items()):
                    future.cancel()
                    queue.append((task, attempts + 1) if attempts < self.retries else (task, attempts))
                flying.clear()
                self._pool.shutdown(wait=True, cancel_futures=True)
                self._pool = None

    def stop(self) -> None:
        if self._pool is not None:
            for p in list(getattr(self._pool, "_processes", {}).values()):
                p.terminate()
            self._pool.shutdown(wait=True, cancel_futures=True)
            self._pool = None

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=True)
            self._pool = None


class Dask:
    """Tasks on a Dask distributed cluster: ``address`` is a scheduler's (``tcp://HOST:PORT``)
    or ``local`` for a :class:`distributed.LocalCluster` of ``workers`` processes here.
    Every worker needs kbpaint installed and the batch's folder and photos at the same
    paths (a shared filesystem). A task whose worker dies is run again by the scheduler,
    up to ``retries`` times (``distributed.scheduler.allowed-failures``)."""

    def __init__(self, address: str, workers: int, retries: int = 2):
        try:
            import dask
            from distributed import Client, LocalCluster
        except ImportError:
            raise KbpaintError("--scheduler needs Dask's distributed scheduler",
                               hint="pip install 'kbpaint[dask]'") from None
        self.retries = retries
        dask.config.set({"distributed.scheduler.allowed-failures": retries})
        self._cluster = None
        try:
            if address == "local":
                self._cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                             dashboard_address=None, silence_logs=50)
                self.client = Client(self._cluster)
                self.name = f"a local Dask cluster of {workers} workers"
            else:
                self.client = Client(address, timeout=5)
                self.name = f"the Dask cluster at {address}"
        except OSError as exc:
            raise KbpaintError(f"--scheduler {address}: cannot reach the scheduler ({exc})") from None
        self._futures: list = []

    def run(self, fn: Callable, tasks: Iterable) -> Iterator[tuple[object, object]]:
        from distributed import as_completed
        from distributed.client import FutureCancelledError

        tasks = list(tasks)
        if not tasks:
            return
        futures = [self.client.submit(fn, t, pure=False, key=f"{fn.__name__}-{t.key}-{os.getpid()}") for t in tasks]
        self._futures = futures
        owner = {f.key: t for f, t in zip(futures, tasks)}
        for future in as_completed(futures):
            task = owner[future.key]
            try:
                yield task, future.result()
            except FutureCancelledError as exc:
                yield task, exc
            except Exception as exc:
                if type(exc).__name__ == "KilledWorker":
                    exc = WorkerDied(f"its worker died on all {self.retries + 1} attempts")
                yield task, exc
        self._futures = []

    def stop(self) -> None:
        if self._futures:
            self.client.cancel(self._futures, force=True)
            self._futures = []

    def close(self) -> None:
        self.client.close()
        if self._cluster is not None:
            self._cluster.close()


def executor(workers: int, scheduler: str | None = None, retries: int = 2):
    """The executor the options name: Dask when ``scheduler`` is given, else a pool of
    ``workers`` processes, or this process alone for one worker."""
    if scheduler:
        return Dask(scheduler, workers, retries)
    return Serial() if workers <= 1 else Pool(workers, retries)
