"""``kbpaint knowledge export DIR``: a copy of the shipped knowledge to edit."""
from __future__ import annotations

from pathlib import Path

from kbpaint.engine.errors import KbpaintError


def export(args) -> int:
    import shutil

    from kbpaint.engine.fuzzy.knowledge_base import shipped_knowledge

    src = shipped_knowledge()
    files = sorted(p.relative_to(src) for p in src.rglob("*.yaml"))
    out: Path = args.directory
    if out.exists() and not out.is_dir():
        raise KbpaintError(f"{out}: exists and is not a folder")
    clash = [f for f in files if (out / f).exists()]
    if clash:
        raise KbpaintError(f"{out}: would overwrite {len(clash)} file(s), e.g. {out / clash[0]}",
                           hint="export into a new or empty folder")
    for f in files:
        (out / f).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(src / f, out / f)
    print(f"{out}/: {len(files)} knowledge files; use them with --knowledge {out} "
          f"(or check them with 'kbpaint rules check {out}')")
    return 0


def register(sub) -> None:
    p = sub.add_parser("knowledge", help="copy the shipped knowledge out for editing")
    ks = p.add_subparsers(dest="knowledge_command", required=True, metavar="{export}")
    e = ks.add_parser("export", help="copy the shipped knowledge (rule files and styles) into a new folder",
                      description="Copy the shipped knowledge (rule files and styles) into DIR, refusing to "
                                  "overwrite any file; then edit it and pass it with --knowledge DIR.")
    e.add_argument("directory", type=Path, metavar="DIR")
    e.set_defaults(func=export)
