"""Functions compiled by numba when first needed: numba and a kernel's cached machine code
take a few tenths of a second to load, so a command that never calls the kernel never
loads them, and one that will can load them in a background thread meanwhile."""
from __future__ import annotations

import threading
from typing import Callable


class LoadedOnce:
    """``function`` compiled with numba's ``njit(cache=True, **options)`` and called once on
    ``example()``'s arguments (which loads its machine code for those types), in this
    process on the first call; later calls, and calls from other threads while it loads,
    wait for it and return the same compiled function."""

    def __init__(self, function: Callable, example: Callable[[], tuple], name: str, **options):
        self._function, self._example, self._name, self._options = function, example, name, options
        self._lock = threading.Lock()
        self._compiled = None
        self._loading: threading.Thread | None = None

    def __call__(self):
        with self._lock:
            if self._compiled is None:
                from numba import njit

                k = njit(cache=True, **self._options)(self._function)
                k(*self._example())
                self._compiled = k
            return self._compiled

    def warm_up(self) -> None:
        """Start loading it in a background thread, once, while the caller goes on (best with
        work that mostly runs outside the interpreter, such as OpenCV calls)."""
        with self._lock:
            if self._compiled is None and self._loading is None:
                self._loading = threading.Thread(target=self, name=self._name, daemon=True)
                self._loading.start()
