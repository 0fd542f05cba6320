"""Whether work may be shared out to forked processes (the inference's chunks, the
rasteriser drawing while the planner plans)."""
from __future__ import annotations

import multiprocessing as mp


def can_fork() -> bool:
    """Forked processes are possible: the platform forks, and this process is no daemon (a
    ``multiprocessing.Pool`` worker, say, which may not have children)."""
    return "fork" in mp.get_all_start_methods() and not mp.current_process().daemon


def started(procs) -> None:
    """Start forked ``procs`` with the interpreter's objects frozen out of the collector's
    reach (:func:`gc.freeze`): a child's collections would otherwise write to every object
    it inherited, copying the parent's pages one by one. OpenCV's worker threads are
    stopped for the fork and restarted after it: a child inherits their locks but not the
    threads, and one taken by a worker at the instant of the fork is never released (the
    child's next parallel OpenCV call waits on it for ever). The children run OpenCV on
    their one thread."""
    import gc

    import cv2

    threads = cv2.getNumThreads()
    cv2.setNumThreads(1)  # joins the pool's workers: no lock of theirs is held
    gc.freeze()
    try:
        for proc in procs:
            proc.start()
    finally:
        gc.unfreeze()
        cv2.setNumThreads(threads)
