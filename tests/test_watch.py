"""``kbpaint paint --watch``: repaints on a save, reports a broken rule file and goes on."""
from __future__ import annotations

import importlib.util
import re
import signal
import subprocess
import sys
import threading
import time

import pytest

from kbpaint.cli.main import main

pytestmark = pytest.mark.skipif(importlib.util.find_spec("watchfiles") is None,
                                reason="watchfiles is not installed (pip install 'kbpaint[watch]')")
OVERLAY = "set:\n  drama: {drama}\n"


class Lines:
    """A process's output lines as they come, waited for by what they contain."""

    def __init__(self, stream):
        self.lines: list[str] = []
        self.cond = threading.Condition()
        threading.Thread(target=self._read, args=(stream,), daemon=True).start()

    def _read(self, stream):
        for line in stream:
            with self.cond:
                self.lines.append(line)
                self.cond.notify_all()

    def wait(self, pattern: str, after: int = 0, timeout: float = 120) -> int:
        """The index after the first line from ``after`` on that ``pattern`` (a regex) is found in."""
        end = time.monotonic() + timeout
        with self.cond:
            while True:
                for i, line in enumerate(self.lines[after:], after):
                    if re.search(pattern, line):
                        return i + 1
                left = end - time.monotonic()
                assert left > 0, f"no line matching {pattern!r} in {self.lines}"
                self.cond.wait(left)


def test_a_save_repaints_and_an_error_does_not_end_the_loop(tmp_path):
    assert main(["analyze", "--demo", "--long-side", "192", "-o", str(tmp_path / "an")]) == 0
    overlay = tmp_path / "mine.yaml"
    overlay.write_text(OVERLAY.format(drama=0))
    preview = tmp_path / "preview.png"
    # started as from a terminal, Ctrl-C at its default: an ignored SIGINT is inherited, and a
    # test run as a shell's background job (asynchronous commands ignore SIGINT) would hang here
    proc = subprocess.Popen([sys.executable, "-X", "faulthandler", "-m", "kbpaint.cli", "paint",
                             "--percepts", str(tmp_path / "an"), "-o", str(preview), "--watch", "--extend", str(overlay)],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        out = Lines(proc.stdout)
        seen = out.wait("^watching")
        first = preview.read_bytes()
        overlay.write_text(OVERLAY.format(drama=1))
        seen = out.wait("^painted ", seen)
        assert preview.read_bytes() != first           # drama moved the painting
        overlay.write_text("set:\n  drama: [1\n")       # a broken file: located, and the loop goes on
        seen = out.wait("not repainted", seen)
        assert any(re.match(rf"{re.escape(str(overlay))}:\d+:\d+: error: YAML syntax error", line)
                   for line in out.lines), out.lines
        assert proc.poll() is None
        overlay.write_text(OVERLAY.format(drama=0))
        seen = out.wait("^painted ", seen)
        assert preview.read_bytes() == first           # the same knowledge, the same painting
        proc.send_signal(signal.SIGINT)
        try:
            assert proc.wait(timeout=60) == 0, out.lines
        except subprocess.TimeoutExpired:  # where it hangs: faulthandler prints every thread's stack on SIGABRT
            proc.send_signal(signal.SIGABRT)
            proc.wait(timeout=10)
            time.sleep(1)
            pytest.fail("Ctrl-C did not end the watch; its output:\n" + "".join(out.lines))
    finally:
        if proc.poll() is None:
            proc.kill()


def test_watch_refuses_other_outputs(tmp_path, capsys):
    assert main(["paint", "--demo", "-o", str(tmp_path / "p.png"), "--watch", "--svg", str(tmp_path / "p.svg")]) == 2
    assert "--watch repaints the preview" in capsys.readouterr().err
