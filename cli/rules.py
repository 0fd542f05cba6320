"""``kbpaint rules``: check a knowledge base, print its schema, list its rules."""
from __future__ import annotations

import json
import sys
from pathlib import Path

from kbpaint.engine import check_knowledge, load_knowledge, shipped_knowledge
from kbpaint.engine.fuzzy.schema import schema_text


def check(args) -> int:
    paths = args.paths or [shipped_knowledge()]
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
    sys.stdout.write(schema_text())
    return 0


def show(args) -> int:
    kb = load_knowledge(args.paths or [shipped_knowledge()], style=args.style, params=dict(args.set))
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


def coverage(args) -> int:
    from kbpaint.engine.fuzzy.resolve import coverage as facts_coverage

    kb = load_knowledge(args.paths or [shipped_knowledge()], style=args.style, params=dict(args.set))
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


def styles(args) -> int:
    from kbpaint.engine.fuzzy.loader import list_styles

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
    rs = p.add_subparsers(dest="rules_command", required=True, metavar="{check,show,coverage,schema}")
    for name, fn, text in (("check", check, "load the knowledge and report every problem (exit 2 on errors)"),
                           ("show", show, "print the rules back as text, by block, with parameter values"),
                           ("coverage", coverage, "print which facts of KNOWLEDGE.md the rules encode (Markdown)")):
        c = rs.add_parser(name, help=text, description=text)
        c.add_argument("paths", nargs="*", type=Path, metavar="PATH",
                       help="knowledge files or directories (default: the shipped knowledge)")
        c.add_argument("--style", help="also load this style")
        c.add_argument("--set", metavar="NAME=VALUE", action="append", type=setting, default=[])
        if name == "check":
            c.add_argument("--format", choices=["text", "json"], default="text")
        c.set_defaults(func=fn)
    s = rs.add_parser("schema", help="print the JSON Schema of the knowledge language")
    s.set_defaults(func=schema)
