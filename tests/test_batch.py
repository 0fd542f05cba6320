"""``kbpaint batch``: the grid of photos x variants x seeds, on a pool and on Dask, resumed,
interrupted, with failures recorded and dead workers' tasks run again."""
from __future__ import annotations

import csv
import importlib.util
import io
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from kbpaint.batch import Options, Variant, plan_batch, run_batch, summary, sweep, variants, write_results
from kbpaint.engine.errors import KbpaintError
from kbpaint.executors import Pool, Serial, WorkerDied

LONG_SIDE = 160
GRID = variants(["default", "impressionistic"], [("drama", [0.0, 1.0])])
HAS_DASK = importlib.util.find_spec("distributed") is not None


@pytest.fixture(scope="module")
def photos(tmp_path_factory) -> list[Path]:
    from skimage import data

    d = tmp_path_factory.mktemp("photos")
    a = data.astronaut()
    Image.fromarray(a).save(d / "astronaut.png")
    Image.fromarray(np.ascontiguousarray(a[:, ::-1])).save(d / "mirrored.png")
    return [d / "astronaut.png", d / "mirrored.png"]


def _plan(photos, out, **kw):
    return plan_batch(photos, out, variants=kw.pop("variants", GRID), options=Options(long_side=LONG_SIDE, **kw))


def _comparable(rows):
    """The rows without what differs between two runs of the same batch: timings."""
    return [{k: v for k, v in r.items() if not k.startswith("seconds.")} for r in rows]


@pytest.fixture(scope="module")
def pooled(photos, tmp_path_factory):
    out = tmp_path_factory.mktemp("pooled")
    batch = _plan(photos, out)
    pool = Pool(2)
    try:
        outcome = run_batch(batch, pool)
    finally:
        pool.close()
    write_results(batch, outcome)
    return batch, outcome


def test_sweeps_lists_and_ranges():
    assert sweep("drama=-1:1:5") == ("drama", [-1.0, -0.5, 0.0, 0.5, 1.0])
    assert sweep("value_plan.contrast=0.2,0.4") == ("value_plan.contrast", [0.2, 0.4])
    for bad in ("drama", "drama=a,b", "drama=0:1:0", "drama=0:1", "=1,2", "drama=nan"):
        with pytest.raises(KbpaintError):
            sweep(bad)
    grid = variants(["default", "realist"], [("drama", [0, 1]), ("finish", [0.5])])
    assert [v.label for v in grid] == ["default drama=0 finish=0.5", "default drama=1 finish=0.5",
                                       "realist drama=0 finish=0.5", "realist drama=1 finish=0.5"]
    with pytest.raises(KbpaintError, match="swept twice"):
        variants([None], [("drama", [0]), ("drama", [1])])


def test_the_grid_on_a_pool(pooled, photos):
    batch, outcome = pooled
    assert len(outcome.rows) == 8 and {r["status"] for r in outcome.rows} == {"done"}
    # perception once per photo, reused by the four variants' paintings
    assert outcome.perceived == 2 and len(batch.perceptions) == 2
    assert {(Path(r["photo"]).name, r["variant"]) for r in outcome.rows} == {
        (p.name, v.label) for p in photos for v in GRID}
    for r in outcome.rows:
        with Image.open(batch.out / r["painting"]) as im:
            assert max(im.size) == LONG_SIDE
        assert r["strokes"] > 100 and r["critique.checks"] >= 5
    # drama moves the painting: the two values of one photo and style differ in their strokes
    by = {(Path(r["photo"]).name, r["variant"]): r for r in outcome.rows}
    assert by[("astronaut.png", "default drama=0")]["strokes"] != by[("astronaut.png", "default drama=1")]["strokes"]
    table = list(csv.DictReader(io.StringIO((batch.out / "results.csv").read_text())))
    assert len(table) == 8 and "critique.detail-at-centre" in table[0] and "seconds.infer" in table[0]
    assert {t["set.drama"] for t in table} == {"0.0", "1.0"}
    if importlib.util.find_spec("pyarrow"):
        import pyarrow.parquet as pq

        rows = pq.read_table(batch.out / "results.parquet").to_pylist()
        assert [r["key"] for r in rows] == [r["key"] for r in outcome.rows]
        assert [r["critique.met"] for r in rows] == [r["critique.met"] for r in outcome.rows]
    else:
        assert not (batch.out / "results.parquet").exists()
    sheet = np.asarray(Image.open(batch.out / "sheet.png"))
    assert sheet.shape[1] > 4 * 256 and sheet.shape[0] > 2 * 256  # a column per variant, a row per photo


def test_running_again_skips_what_is_done(pooled):
    batch, first = pooled

    def never(task):
        raise AssertionError(f"{task.painting} was painted again")

    again = run_batch(batch, Serial(), paint=never)
    assert again.skipped == 8 and again.perceived == 0
    assert _comparable(again.rows) == _comparable(first.rows)
    assert "8 done (8 by an earlier run), 0 failed" in summary(batch, again)


def test_a_changed_parameter_is_a_new_painting(pooled, photos):
    batch, _ = pooled
    other = _plan(photos, batch.out, variants=[Variant(None, (("drama", 0.5),))])
    assert not {t.key for t in other.paintings} & {t.key for t in batch.paintings}
    assert other.perceptions[0].bundle in {p.bundle for p in batch.perceptions}  # same perception settings


class _Interrupt:
    """A paint task that stops the batch (as Ctrl-C would) before its third painting."""

    def __init__(self):
        self.calls = 0

    def __call__(self, task):
        from kbpaint.batch import paint_task

        self.calls += 1
        if self.calls == 3:
            raise KeyboardInterrupt
        return paint_task(task)


def test_an_interrupted_batch_resumes_to_the_same_paintings(pooled, photos, tmp_path):
    batch = _plan(photos, tmp_path)
    cut = run_batch(batch, Serial(), paint=_Interrupt())
    assert cut.interrupted
    assert [r["status"] for r in cut.rows].count("done") == 2
    assert [r["status"] for r in cut.rows].count("not run") == 6
    write_results(batch, cut)
    assert "not run" in (tmp_path / "results.csv").read_text()
    rest = run_batch(batch, Serial())
    assert rest.skipped == 2 and not rest.failed
    reference, _ = pooled
    for mine, theirs in zip(rest.rows, pooled[1].rows):
        assert (tmp_path / mine["painting"]).read_bytes() == (reference.out / theirs["painting"]).read_bytes()
    assert _comparable(rest.rows) == _comparable(pooled[1].rows)


def test_failing_photos_are_recorded_and_the_batch_goes_on(photos, tmp_path):
    broken = tmp_path / "broken.jpg"
    broken.write_bytes(b"not a jpeg at all")
    faceless = tmp_path / "faceless.png"
    ramp = np.tile(np.linspace(0, 255, 200, dtype=np.uint8)[None, :, None], (160, 1, 3))
    Image.fromarray(ramp).save(faceless)
    batch = _plan([photos[0], broken, faceless, tmp_path / "missing.png"], tmp_path / "out",
                  variants=[Variant()], require_face=True)
    outcome = run_batch(batch, Serial())
    status = {Path(r["photo"]).name: (r["status"], r.get("error", "")) for r in outcome.rows}
    assert status["astronaut.png"][0] == "done"
    assert status["broken.jpg"][0] == "failed" and "not a readable image" in status["broken.jpg"][1]
    assert status["faceless.png"][0] == "failed" and "no face found" in status["faceless.png"][1]
    assert status["missing.png"][0] == "failed" and "missing.png" in status["missing.png"][1]
    write_results(batch, outcome)
    assert (tmp_path / "out" / "results.csv").read_text().count("failed") == 3


def crash_once(task):
    """The paint task, except that the worker running it dies the first time for each painting."""
    from kbpaint.batch import paint_task

    marker = Path(task.out) / f"crashed-{task.key}"
    if not marker.exists():
        marker.write_text("")
        os._exit(9)
    return paint_task(task)


def crash_always(task):
    os._exit(9)


def test_a_dead_workers_task_runs_again(photos, tmp_path):
    batch = _plan(photos[:1], tmp_path, variants=GRID[:2])
    pool = Pool(2, retries=2)
    try:
        outcome = run_batch(batch, pool, paint=crash_once)
    finally:
        pool.close()
    assert [r["status"] for r in outcome.rows] == ["done", "done"]
    assert len(list(tmp_path.glob("crashed-*"))) == 2


def test_a_task_whose_worker_always_dies_is_recorded_as_failed(photos, tmp_path):
    batch = _plan(photos[:1], tmp_path, variants=GRID[:1])
    pool = Pool(1 + 1, retries=1)
    try:
        outcome = run_batch(batch, pool, paint=crash_always)
    finally:
        pool.close()
    assert outcome.rows[0]["status"] == "failed" and "worker died on all 2 attempts" in outcome.rows[0]["error"]
    assert isinstance(WorkerDied("x"), RuntimeError)


def _kbpaint(*args, **kw):
    return subprocess.run([sys.executable, "-m", "kbpaint.cli", *map(str, args)], capture_output=True, text=True,
                          timeout=600, **kw)


def test_ctrl_c_leaves_whole_files_and_a_table(photos, tmp_path):
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "kbpaint.cli", "batch", *map(str, photos), "-o", str(out), "--style",
           "default,impressionistic", "--set", "drama=0,1", "--long-side", str(LONG_SIDE), "--workers", "2"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 300
    def records():
        return list((out / "records").glob("*.json")) if (out / "records").is_dir() else []

    while not records():
        assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
        time.sleep(0.05)
    proc.send_signal(signal.SIGINT)
    _, stderr = proc.communicate(timeout=120)
    if proc.returncode == 0:
        pytest.skip("the batch finished before it could be interrupted")
    assert proc.returncode == 130, stderr
    assert "interrupted: run the same command again" in stderr
    leftovers = [p for p in out.rglob(".*") if p.is_file()]
    assert not leftovers, leftovers
    table = list(csv.DictReader(io.StringIO((out / "results.csv").read_text())))
    statuses = [t["status"] for t in table]
    assert len(table) == 8 and "done" in statuses and "not run" in statuses
    for t in table:
        if t["status"] == "done":
            Image.open(out / t["painting"]).verify()
    again = _kbpaint(*cmd[3:])
    assert again.returncode == 0, again.stderr
    assert f"8 done ({statuses.count('done')} by an earlier run)" in again.stdout


@pytest.mark.skipif(not HAS_DASK, reason="Dask's distributed is not installed (pip install 'kbpaint[dask]')")
def test_the_grid_on_a_local_dask_cluster_matches_the_pool(pooled, photos, tmp_path):
    from kbpaint.executors import Dask

    batch = _plan(photos, tmp_path)
    cluster = Dask("local", 2)
    try:
        outcome = run_batch(batch, cluster)
    finally:
        cluster.close()
    reference, first = pooled
    assert _comparable(outcome.rows) == _comparable(first.rows)
    for mine, theirs in zip(outcome.rows, first.rows):
        assert (tmp_path / mine["painting"]).read_bytes() == (reference.out / theirs["painting"]).read_bytes()


@pytest.mark.skipif(not HAS_DASK, reason="Dask's distributed is not installed (pip install 'kbpaint[dask]')")
def test_dask_runs_a_dead_workers_task_again(photos, tmp_path):
    from kbpaint.executors import Dask

    batch = _plan(photos[:1], tmp_path, variants=GRID[:1])
    cluster = Dask("local", 2)
    try:
        outcome = run_batch(batch, cluster, paint=crash_once)
    finally:
        cluster.close()
    assert outcome.rows[0]["status"] == "done" and len(list(tmp_path.glob("crashed-*"))) == 1


@pytest.mark.parametrize("args, message", [
    (["--set", "drama=a,b"], "expected numbers"),
    (["--set", "no_such_parameter=0,1"], "no_such_parameter"),
    (["--style", "default,no-such-style"], "unknown style 'no-such-style'"),
    (["--seed", "1,-2"], "whole numbers >= 0"),
])
def test_bad_batch_options_exit_2(photos, tmp_path, args, message):
    r = _kbpaint("batch", photos[0], "-o", tmp_path / "out", "--long-side", LONG_SIDE, *args)
    assert r.returncode == 2 and message in r.stderr, r.stderr
    assert "Traceback" not in r.stderr


def test_an_unreachable_or_missing_scheduler_exits_2(photos, tmp_path):
    r = _kbpaint("batch", photos[0], "-o", tmp_path / "out", "--long-side", LONG_SIDE, "--scheduler",
                 "tcp://127.0.0.1:9")
    assert r.returncode == 2, r.stderr
    assert ("cannot reach the scheduler" if HAS_DASK else "pip install 'kbpaint[dask]'") in r.stderr
    assert "Traceback" not in r.stderr


def test_output_that_is_a_file_exits_2(photos, tmp_path):
    (tmp_path / "out").write_text("")
    r = _kbpaint("batch", photos[0], "-o", tmp_path / "out")
    assert r.returncode == 2 and "is not a folder" in r.stderr
