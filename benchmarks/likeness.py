"""Likeness: the face mesh (kbpaint[mesh]) run on the paintings of portraits, against its
landmarks on the photos. Per photo, on how many seeds it finds the painting's face, and
its feature landmarks' distance from the photo's (the median over the landmarks, in % of
the inter-ocular distance), overall and per feature group: the median of the seeds'
figures, and their mean over the photos. With --baseline, the same for git revision
BASELINE's package, run beside this one (as benchmarks/command.py unpacks it), photo by
photo. With --set (a knowledge parameter, as ``kbpaint paint --set``), this code runs with
those values and, without --baseline, is set against its own shipped values: what a
parameter costs or buys in likeness. The mesh's figure moves by a few tenths of a per
cent per photo with any change to the strokes; judge a change on the mean over the
photos, and on more seeds.

Run: python benchmarks/likeness.py [PHOTO ...] [--seeds N] [--baseline REV] [--set NAME=VALUE ...]
     (default: every shared photo on which the mesh finds a face; seeds 0-2)
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

from kbpaint.cli.options import setting
from kbpaint.engine.errors import KbpaintError

HERE = Path(__file__).resolve().parent
PHOTOS = HERE.parents[1] / "shared" / "photos"
#: Feature groups, by the mesh's region names.
GROUPS = {"brows": ("left_brow", "right_brow"), "eyes": ("left_eye", "right_eye"), "nose": ("nose",),
          "lips": ("lips",), "oval": ("oval",)}


def measure(photos: list[str], seeds: int, settings: dict[str, float] | None = None) -> list[dict]:
    """One record per photo: ``found`` (seeds on which the painting's face is found),
    ``median`` and each group's figure (% of the inter-ocular distance; None when the
    mesh finds no face on the photo or on any painting), the knowledge's parameters moved
    by ``settings``."""
    import numpy as np

    import kbpaint
    from kbpaint.engine.perception import face_mesh

    if not face_mesh.available():
        raise SystemExit("the likeness needs the face mesh: pip install 'kbpaint[mesh]'")
    regions = face_mesh._regions()
    groups = {g: np.unique(np.concatenate([regions[r] for r in names])) for g, names in GROUPS.items()}
    features = face_mesh.feature_landmarks()
    kb = kbpaint.knowledge_base(set=settings)
    out = []
    for path in photos:
        analysis = kbpaint.analyze(path, knowledge=kb, faces="mesh")
        annotations = kbpaint.annotate(analysis, knowledge=kb)
        photo8 = np.ascontiguousarray(np.round(np.clip(analysis.rgb, 0, 1) * 255).astype(np.uint8))
        ours = face_mesh.detect(photo8, max_faces=1)
        record = {"photo": Path(path).stem, "found": 0, "median": None, **dict.fromkeys(GROUPS)}
        if ours:
            per_seed = []
            for seed in range(seeds):
                image = np.ascontiguousarray(kbpaint.render(annotations, seed=seed).image[..., :3])
                theirs = face_mesh.detect(image, max_faces=1)
                if theirs:
                    error = 100 * face_mesh.landmark_errors(ours[0], theirs[0])
                    per_seed.append({"median": float(np.median(error[features])),
                                     **{g: float(np.median(error[idx])) for g, idx in groups.items()}})
            record["found"] = len(per_seed)
            if per_seed:
                record.update({k: statistics.median(s[k] for s in per_seed) for k in per_seed[0]})
        else:
            record["found"] = None
        out.append(record)
        print(f"  {record['photo']}: done", file=sys.stderr, flush=True)
    return out


def table(records: list[dict], seeds: int) -> str:
    def cell(v):
        return "     -" if v is None else f"{v:6.2f}"

    head = f"{'photo':38s} found  median " + " ".join(f"{g:>6s}" for g in GROUPS)
    lines = [head]
    for r in records:
        found = "-" if r["found"] is None else f"{r['found']}/{seeds}"
        lines.append(f"{r['photo'][:38]:38s} {found:>5s}  {cell(r['median'])} "
                     + " ".join(cell(r[g]) for g in GROUPS))
    if any(r["found"] is None for r in records):
        lines.append("(found -: the mesh finds no face on the photo)")
    return "\n".join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("photos", nargs="*")
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--baseline")
    ap.add_argument("--json", action="store_true", help=argparse.SUPPRESS)  # the baseline's run, read back
    ap.add_argument("--set", metavar="NAME=VALUE", action="append", type=setting, default=[])
    args = ap.parse_args()
    photos = args.photos or [str(p) for p in sorted(PHOTOS.glob("*.jpg"))]
    if not photos:
        raise SystemExit(f"no photos given, and none in {PHOTOS}")
    settings = dict(args.set)
    try:
        if args.json:
            print(json.dumps(measure(photos, args.seeds)))
            return
        ours = measure(photos, args.seeds, settings)
    except KbpaintError as exc:
        raise SystemExit("\n".join(problem.format() for problem in exc.problems)) from None
    seeds = "seed 0" if args.seeds == 1 else f"seeds 0-{args.seeds - 1}"
    moved = "".join(f", {k}={v:g}" for k, v in settings.items())
    print(f"this code{moved}, {seeds} (% of the inter-ocular distance)\n{table(ours, args.seeds)}")
    theirs = None
    if settings and not args.baseline:
        theirs = measure(photos, args.seeds)
        print(f"\nthis code, its shipped values\n{table(theirs, args.seeds)}")
    if args.baseline:
        sys.path.insert(0, str(HERE))
        from command import baseline_package

        with tempfile.TemporaryDirectory() as tmp:
            pkg = baseline_package(args.baseline, Path(tmp))
            if pkg is None:
                raise SystemExit(f"baseline {args.baseline}: not found in this repository's history")
            env = {**os.environ, "PYTHONPATH": os.pathsep.join(filter(None, [str(pkg), os.environ.get("PYTHONPATH")]))}
            run = subprocess.run([sys.executable, __file__, *photos, "--seeds", str(args.seeds), "--json"],
                                 env=env, stdout=subprocess.PIPE, check=True, text=True)
        theirs = json.loads(run.stdout)
        print(f"\nbaseline {args.baseline}\n{table(theirs, args.seeds)}")
    if theirs is None:
        found = [a["median"] for a in ours if a["median"] is not None]
        if found:
            print(f"\nmean of the photos' medians: {statistics.mean(found):.2f} ({len(found)} photos)")
        return
    both = [(a["median"], b["median"]) for a, b in zip(ours, theirs) if a["median"] and b["median"]]
    if both:
        print(f"\nmean of the photos' medians: {statistics.mean(a for a, _ in both):.2f} against "
              f"{statistics.mean(b for _, b in both):.2f} ({len(both)} photos)")


if __name__ == "__main__":
    main()
