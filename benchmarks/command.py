"""What a user waits for: the whole ``kbpaint paint PHOTO -o OUT --long-side N`` command,
start-up, imports and output included, at 540 and 1024 px; the median of several runs,
this code's and a baseline revision's in turn (A B A B ...), their ratio pair by pair, and
each command's peak memory (its main process).

The baseline is the package of git revision BASELINE, unpacked beside this one and put
first on the import path, run with the same Python.

Run: python benchmarks/command.py [PHOTO] [--baseline REV] [--runs N]
     (default: the shared side-lit photo, else scikit-image's astronaut (--demo); the
     previous commit; 5 runs)
"""
from __future__ import annotations

import argparse
import io
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SIDE_LIT = ROOT.parent / "shared" / "photos" / "side-lit-shadowed-cheek.jpg"


def baseline_package(rev: str, into: Path) -> Path | None:
    """``rev``'s kbpaint package laid out under ``into`` (its pyproject's package-dir
    mapping), for PYTHONPATH; None when the revision is not in this repository."""
    try:
        tar = subprocess.run(["git", "-C", str(ROOT), "archive", rev], capture_output=True, check=True).stdout
    except (subprocess.CalledProcessError, FileNotFoundError):
        return None
    src = into / "src"
    with tarfile.open(fileobj=io.BytesIO(tar)) as t:
        t.extractall(src, filter="data")
    mapping = tomllib.loads((src / "pyproject.toml").read_text())["tool"]["setuptools"]["package-dir"]
    pkg = into / "pkg"
    for name, folder in sorted(mapping.items()):  # "kbpaint" before "kbpaint.engine"
        target = pkg.joinpath(*name.split("."))
        if name == "kbpaint":
            target.mkdir(parents=True)
            for f in (src / folder).iterdir():
                (target / f.name).symlink_to(f)
        else:
            target.symlink_to(src / folder)
    return pkg


def run_once(argv: list[str], env: dict) -> tuple[float, float]:
    """Wall seconds and peak RSS (MiB) of one command."""
    t = time.perf_counter()
    proc = subprocess.Popen(argv, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode:
        raise SystemExit(f"{' '.join(argv)} exited with {proc.returncode}")
    return wall, usage.ru_maxrss / 1024


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("photo", nargs="?", type=Path)
    ap.add_argument("--baseline", default="HEAD~1")
    ap.add_argument("--runs", type=int, default=5)
    args = ap.parse_args()
    photo = args.photo or (SIDE_LIT if SIDE_LIT.is_file() else None)
    source = [str(photo)] if photo else ["--demo"]
    with tempfile.TemporaryDirectory() as tmp:
        pkg = baseline_package(args.baseline, Path(tmp))
        if pkg is None:
            raise SystemExit(f"baseline {args.baseline}: not found in this repository's history")
        env_a = dict(os.environ)
        env_b = {**os.environ, "PYTHONPATH": os.pathsep.join(filter(None, [str(pkg), os.environ.get("PYTHONPATH")]))}
        print(f"kbpaint paint {source[0]}: this code against {args.baseline}, {args.runs} runs each, in turn")
        for side in (540, 1024):
            argv = [sys.executable, "-m", "kbpaint.cli", "paint", *source, "--long-side", str(side), "-o"]
            for env in (env_a, env_b):  # a first run fills the caches (compiled modules, numba's, the disk)
                run_once(argv + [f"{tmp}/warm.png"], env)
            a, b, ratios = [], [], []
            for _ in range(args.runs):
                a.append(run_once(argv + [f"{tmp}/a.png"], env_a))
                b.append(run_once(argv + [f"{tmp}/b.png"], env_b))
                ratios.append(a[-1][0] / b[-1][0])
            med = {k: statistics.median(w for w, _ in v) for k, v in (("a", a), ("b", b))}
            print(f"{side:5d} px: {med['a']:.3f} s (peak {max(m for _, m in a):.0f} MiB)  "
                  f"baseline {med['b']:.3f} s (peak {max(m for _, m in b):.0f} MiB)  "
                  f"ratio {statistics.median(ratios):.3f}")


if __name__ == "__main__":
    main()
