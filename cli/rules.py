"""``kbpaint rules``: check a knowledge base, print its schema, list its rules."""
from __future__ import annotations

import json
import sys
from pathlib import Path



def _paths(args) -> list[Path]:
    """The named knowledge (default: the shipped one), then the ``--extend`` overlays."""
    from kbpaint.engine.fuzzy.knowledge_base import shipped_knowledge

    return list(args.paths or [shipped_knowledge()]) + list(args.extend or [])


def _load(args):
    from kbpaint.engine.fuzzy.knowledge_base import load_knowledge

    return load_knowledge(_paths(args), style=args.style, params=dict(args.set))


def check(args) -> int:
    from kbpaint.engine.fuzzy.knowledge_base import check_knowledge

    paths = _paths(args)
    result = check_knowledge(paths, style=args.style, params=dict(args.set))
    problems, errors = result.problems, result.errors
    if args.format == "json":
        print(json.dumps([{"file": p.location.file if p.location else None,
                           "line": p.location.line if p.location else None,
                           "column": p.location.column if p.location else None,
                           "severity": p.severity, "message": p.message, "hint": p.hint} for p in problems],
                         indent=2))
    else:
        for p in problems:
            print(p.format())
        if problems:
            print(f"{len(errors)} error(s), {len(problems) - len(errors)} warning(s)")
        if not errors:
            kb = result.knowledge_base
            k = kb.knowledge
            print(f"{', '.join(str(p) for p in paths)}: {len(k.files)} file(s), {len(k.inputs())} inputs, "
                  f"{len(k.outputs())} outputs, {len(kb.rules)} rules, {len(k.parameters)} parameters"
                  + ("" if problems else ": no problems"))
    return 2 if errors else 0


def schema(args) -> int:
    from kbpaint.engine.fuzzy.schema import schema_text

    sys.stdout.write(schema_text())
    return 0


def show(args) -> int:
    kb = _load(args)
    if args.parameters:
        return _parameters(kb)
    for block in kb.knowledge.blocks.values():
        ops = ", ".join(f"{k}: {v}" for k, v in block.operators.items())
        print(f"block {block.name} ({ops})")
        for r in block.rules:
            flag = "" if r.enabled else "  [disabled]"
            weight = f" (weight {r.weight:g})" if r.weight != 1 else ""
            src = f"  [{r.source}]" if r.source else ""
            print(f"  {r.id}: {r.text}{weight}{src}{flag}")
    if kb.parameters:
        print("parameters")
        for name, value in sorted(kb.parameters.items()):
            print(f"  {name} = {value:g}")
    return 0


def _parameters(kb) -> int:
    """Every parameter as a Markdown table: group, name, value (and its default when a style or
    --set moved it), range, unit and meaning; a higher-level parameter also says what it combines."""
    params = sorted(kb.knowledge.parameters.values(), key=lambda p: (p.group or "~", p.name))
    print("| group | parameter | value | range | unit | meaning |")
    print("|---|---|---|---|---|---|")
    for p in params:
        value = kb.parameters[p.name]
        moved = f" (default {p.default:g})" if value != p.default else ""
        rng = f"[{p.range[0]:g}, {p.range[1]:g}]" if p.range else ""
        combines = ("; combines " + ", ".join(f"`{c}` x {k:g}" for c, k in p.combines.items())) if p.combines else ""
        doc = (p.doc or "").replace("|", "\\|")
        print(f"| {p.group or 'higher-level'} | `{p.name}` | {value:g}{moved} | {rng} | {p.unit or ''} | {doc}{combines} |")
    return 0


def coverage(args) -> int:
    from kbpaint.engine.fuzzy.resolve import coverage as facts_coverage

    kb = _load(args)
    rows = facts_coverage(kb.knowledge)
    encoded = sum(1 for r in rows if r["rules"])
    justified = sum(1 for r in rows if not r["rules"] and r["not_encoded"])
    print("| fact | § | what the painter knows | encoded by | or why not |")
    print("|---|---|---|---|---|")
    for r in rows:
        by = ", ".join(f"`{x}`" for x in r["rules"]) + (f" (disabled: {', '.join(r['disabled'])})"
                                                          if r["disabled"] else "")
        print(f"| {r['id']} | {r['section']} | {r['fact']} | {by} | {r['not_encoded'] or ''} |")
    print(f"\n{len(rows)} facts: {encoded} encoded by rules, {justified} not encoded with a reason, "
          f"{len(rows) - encoded - justified} neither")
    return 0 if encoded + justified == len(rows) else 2


def export(args) -> int:
    """The knowledge (after --extend, --style and --set) in fuzzylite's FLL."""
    from kbpaint.engine.errors import KbpaintError
    from kbpaint.engine.files import Outputs
    from kbpaint.engine.fuzzy.fll import to_fll

    from kbpaint.engine.fuzzy.fis import to_fis

    fmt = args.format or args.output.suffix.lower().lstrip(".")
    if fmt not in ("fll", "fis"):
        raise KbpaintError(f"{args.output}: give a .fll or .fis file, or --format fll|fis")
    with Outputs(_paths(args)) as out:
        out.check(args.output, "FILE", suffix=f".{fmt}")
        kb = _load(args)
        text, notes = (to_fll if fmt == "fll" else to_fis)(kb, name=args.output.stem)
        out.add(args.output, text.encode())
        out.commit()
    for note in notes:
        print(f"  not said exactly in {fmt.upper()}: {note}", file=sys.stderr)
    print(f"{args.output}: {len(kb.rules)} rules in {fmt.upper()}")
    return 0


def import_(args) -> int:
    """An FLL engine as a kbpaint knowledge file, checked after it is written."""
    import yaml

    from kbpaint.engine.errors import KbpaintError
    from kbpaint.engine.files import Outputs, read_text
    from kbpaint.engine.fuzzy.fll import from_fll
    from kbpaint.engine.fuzzy.knowledge_base import check_knowledge

    from kbpaint.engine.fuzzy.fis import from_fis

    kind = args.file.suffix.lower()
    if kind not in (".fll", ".fis"):
        raise KbpaintError(f"{args.file}: expected an .fll (fuzzylite) or .fis (MATLAB) file")
    data, notes = (from_fll if kind == ".fll" else from_fis)(read_text(args.file, "knowledge file"), str(args.file))
    text = f"# imported from {args.file.name} by 'kbpaint rules import'\n" + yaml.safe_dump(
        data, sort_keys=False, allow_unicode=True, width=120)
    with Outputs([args.file]) as out:
        out.check(args.output, "-o", suffix=".yaml")
        out.add(args.output, text.encode())
        check = check_knowledge([Path(out.pending[0][0])])
        if check.errors:
            raise KbpaintError(check.errors)
        out.commit()
    for note in notes:
        print(f"  note: {note}", file=sys.stderr)
    kb = check.knowledge_base
    print(f"{args.output}: {len(kb.inputs)} inputs, {len(kb.outputs)} outputs, {len(kb.rules)} rules")
    return 0


def styles(args) -> int:
    from kbpaint.engine.fuzzy.loader import list_styles

    from kbpaint.engine.fuzzy.knowledge_base import shipped_knowledge

    dirs = [p for p in (args.paths or [shipped_knowledge()]) if p.is_dir()]
    found = list_styles(dirs)
    if not found:
        print("no styles found (a knowledge directory keeps them in styles/*.yaml)")
    width = max((len(n) for n, _, _ in found), default=0)
    for name, description, _ in found:
        print(f"{name:<{width}}  {description}")
    return 0


def register(sub) -> None:
    st = sub.add_parser("styles", help="list the styles, one line each")
    st.add_argument("paths", nargs="*", type=Path, metavar="DIR",
                    help="knowledge directories (default: the shipped knowledge)")
    st.set_defaults(func=styles)
    from .options import setting

    p = sub.add_parser("rules", help="check, show or describe knowledge files")
    rs = p.add_subparsers(dest="rules_command", required=True, metavar="{check,show,coverage,export,import,schema}")
    for name, fn, text in (("check", check, "load the knowledge and report every problem (exit 2 on errors)"),
                           ("show", show, "print the rules back as text, by block, with parameter values"),
                           ("coverage", coverage, "print which facts of docs/painter-knowledge.md the rules encode (Markdown)")):
        c = rs.add_parser(name, help=text, description=text)
        c.add_argument("paths", nargs="*", type=Path, metavar="PATH",
                       help="knowledge files or directories instead of the shipped knowledge (default: the shipped one)")
        c.add_argument("--extend", metavar="PATH", action="append", type=Path,
                       help="an overlay to load after the knowledge, e.g. your own rule file (repeatable)")
        c.add_argument("--style", help="also load this style")
        c.add_argument("--set", metavar="NAME=VALUE", action="append", type=setting, default=[])
        if name == "check":
            c.add_argument("--format", choices=["text", "json"], default="text")
        if name == "show":
            c.add_argument("--parameters", action="store_true",
                           help="list every parameter with its group, value, range, unit and meaning (Markdown)")
        c.set_defaults(func=fn)
    e = rs.add_parser("export", help="write the knowledge in fuzzylite's FLL or MATLAB's FIS",
                      description="Write the knowledge (parameters resolved) as a fuzzylite FLL engine or a MATLAB "
                                  "FIS (by the file's suffix or --format); what the format cannot say exactly is "
                                  "named on stderr.")
    e.add_argument("output", type=Path, metavar="FILE.fll|FILE.fis")
    e.add_argument("paths", nargs="*", type=Path, metavar="PATH", help="knowledge instead of the shipped one")
    e.add_argument("--format", choices=["fll", "fis"], help="default: the file's suffix")
    e.add_argument("--extend", metavar="PATH", action="append", type=Path)
    e.add_argument("--style")
    e.add_argument("--set", metavar="NAME=VALUE", action="append", type=setting, default=[])
    e.set_defaults(func=export)
    i = rs.add_parser("import", help="turn a fuzzylite FLL or MATLAB FIS file into a kbpaint knowledge file",
                      description="Read an FLL engine or a FIS (Mamdani) and write it as kbpaint YAML, checked.")
    i.add_argument("file", type=Path, metavar="FILE.fll|FILE.fis")
    i.add_argument("-o", "--output", type=Path, required=True, metavar="OUT.yaml")
    i.set_defaults(func=import_)
    s = rs.add_parser("schema", help="print the JSON Schema of the knowledge language")
    s.set_defaults(func=schema)
