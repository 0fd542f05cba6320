"""Reading knowledge files, directories, includes and styles into a :class:`Knowledge`.

A knowledge base is a list of paths; a directory stands for the ``*.yaml`` files in it
(sorted by name; its ``styles/`` folder holds the styles). ``include`` entries load
first, relative to the including file, and must stay inside its knowledge root (the
directory given, or the file's own folder): an absolute path, a ``..`` or a symlink out
of it is an error and is never read; a file reached twice loads once; a cycle is an
error. Every file is read through :func:`kbpaint.engine.files.read_text` (regular files
within a size limit). A style is found by name in the ``styles/`` folders of the given directories
(the last directory wins) or given as a path; its ``extends`` load before it.
Problems go to a :class:`ProblemLog`; items with schema problems are skipped.
"""
from __future__ import annotations

from pathlib import Path

from ..errors import KbpaintError, Location, ProblemLog, did_you_mean
from ..files import LIMITS, read_text
from .expressions import ExpressionError, parse_expression
from .model import DEFAULT_OPERATORS, Block, Fact, Knowledge, Parameter, Rule, Setting, Src, Term, Variable
from .rule_text import RuleSyntaxError, parse_antecedent, parse_consequents, parse_rule
from .schema import validate
from .yaml_source import SourceMap, load_yaml

MAX_FILE_BYTES = LIMITS["knowledge file"]


def knowledge_files(path: Path) -> list[Path]:
    if path.is_dir():
        return sorted(p for p in path.iterdir() if p.suffix in (".yaml", ".yml") and p.is_file())
    return [path]


def style_names(dirs: list[Path]) -> dict[str, Path]:
    """Style name -> file, from the ``styles/`` folders of ``dirs`` (later ones win)."""
    out: dict[str, Path] = {}
    for d in dirs:
        sd = d / "styles"
        if sd.is_dir():
            for f in sorted(sd.glob("*.y*ml")):
                out[f.stem] = f
    return out


class Reader:
    def __init__(self, log: ProblemLog):
        self.log = log
        self.kb = Knowledge()
        self.loaded: set[Path] = set()
        self.rule_ids: dict[str, Location] = {}
        self.style_meta: dict[Path, dict] = {}

    # -- files -------------------------------------------------------------
    def read_path(self, path: Path, stack: tuple[Path, ...] = (), where: Location | None = None,
                  root: Path | None = None) -> None:
        if not (path.exists() or path.is_symlink()):
            self.log.error(f"no such knowledge file or directory: {path}", where)
            return
        root = root or (path if path.is_dir() else path.parent)
        for f in knowledge_files(path):
            self.read_file(f, stack, where, root)

    def read_file(self, file: Path, stack: tuple[Path, ...] = (), where: Location | None = None,
                  root: Path | None = None) -> dict | None:
        real = file.resolve()
        if real in stack:
            chain = " -> ".join(p.name for p in stack[stack.index(real):] + (real,))
            self.log.error(f"circular include: {chain}", where, "remove one of the includes")
            return None
        if real in self.loaded:
            return None
        self.loaded.add(real)
        name = str(file)
        try:
            text = read_text(file, "knowledge file")
        except KbpaintError as exc:
            self.log.error(exc.problems[0].message.removeprefix(f"{file}: "), Location(name))
            return None
        self.kb.files.append(name)
        data, smap = load_yaml(text, name, self.log)
        if data is None:
            return None
        if not isinstance(data, dict):
            self.log.error("a knowledge file is a mapping of variables, parameters, blocks, include, ...",
                           Location(name, 1, 1))
            return None
        bad = {_item(p) for p in validate(data, smap, self.log)}
        self._read_data(data, smap, file, stack + (real,), bad, root or file.parent)
        return data

    # -- sections ----------------------------------------------------------
    def _read_data(self, data: dict, smap: SourceMap, file: Path, stack, bad: set, root: Path) -> None:
        for i, inc in _sequence(data, "include", bad):
            where = smap.at(("include", i))
            target = file.parent / inc
            inside = not Path(inc).is_absolute() and _within(target, root)
            if not inside:
                self.log.error(f"include '{inc}' leaves the knowledge folder {root}", where,
                               "include files inside the knowledge folder, by a relative path")
                continue
            self.read_path(target, stack, where, root)
        variables = data.get("variables") if ("variables",) not in bad else None
        for name, spec in (variables.items() if isinstance(variables, dict) else []):
            if ("variables", name) in bad:
                self.kb.broken_variables.add(name)
            else:
                self._variable(name, spec, Src(smap, ("variables", name)), bad)
        for name, spec in _mapping(data, "parameters", bad):
            self._parameter(name, spec, Src(smap, ("parameters", name)))
        for i, spec in _sequence(data, "blocks", bad):
            self._block(spec, Src(smap, ("blocks", i)), bad)
        for name, value in _mapping(data, "set", bad):
            self.kb.settings.append(Setting(name, float(value), smap.at(("set", name), key=True)))
        for i, rid in _sequence(data, "disable", bad):
            self.kb.disabled.append((rid, smap.at(("disable", i))))
        for i, spec in _sequence(data, "facts", bad):
            src = Src(smap, ("facts", i))
            if spec["id"] in self.kb.facts:
                self.log.error(f"duplicate fact id '{spec['id']}' (first at {self.kb.facts[spec['id']].src.at('id')})",
                               src.at("id"))
                continue
            self.kb.facts[spec["id"]] = Fact(spec["id"], spec["section"], spec["fact"], list(spec.get("rules", [])),
                                             spec.get("not_encoded"), src)
        for name, ops in _mapping(data, "operators", bad):
            self.kb.operator_overrides.append((name, ops, smap.at(("operators", name), key=True)))

    def _number(self, raw, src: Src, *sub):
        if isinstance(raw, str):
            try:
                return parse_expression(raw)
            except ExpressionError as exc:
                self.log.error(exc.message, src.inside(*sub, offset=exc.offset))
                return None
            except RecursionError:
                self.log.error("the expression is nested too deeply", src.at(*sub))
                return None
        return float(raw)

    def _variable(self, name: str, spec: dict, src: Src, bad: set) -> None:
        if name in self.kb.variables:
            first = self.kb.variables[name].src.at(key=True)
            self.log.error(f"variable '{name}' is already defined at {first}", src.at(key=True),
                           "give it another name, or change the first definition")
            return
        lo, hi = (float(v) for v in spec["range"])
        if not lo < hi:
            self.log.error(f"range [{lo:g}, {hi:g}] of '{name}' is empty: the low end must be below the high end",
                           src.at("range"))
            self.kb.broken_variables.add(name)
            return
        terms = {}
        for tname, tspec in spec["terms"].items():
            fns = [k for k in tspec if k != "doc"]
            tsrc = Src(src.smap, src.path + ("terms", tname))
            if tsrc.path in bad:
                self.kb.broken_terms.add((name, tname))
                continue
            if len(fns) != 1:
                self.log.error(f"term '{tname}' needs exactly one membership function, got {len(fns)}",
                               tsrc.at(), "e.g. {trimf: [0, 0.5, 1]}")
                self.kb.broken_terms.add((name, tname))
                continue
            raw = [self._number(v, tsrc, fns[0], i) for i, v in enumerate(tspec[fns[0]])]
            if None in raw:
                self.kb.broken_terms.add((name, tname))
                continue
            terms[tname] = Term(tname, fns[0], raw, tsrc, tspec.get("doc"))
        var = Variable(name, spec["kind"], (lo, hi), terms, src, spec.get("resolution"),
                       spec.get("defuzzify"), None, spec.get("doc"))
        if "default" in spec:
            var.raw_default = self._number(spec["default"], src, "default")
        if var.kind == "input":
            for key in ("resolution", "defuzzify", "default"):
                if key in spec:
                    self.log.error(f"'{key}' belongs to outputs; '{name}' is an input", src.at(key, key=True))
        elif "default" not in spec:
            self.log.error(f"output '{name}' needs a 'default': its value where no rule fires", src.at(key=True))
        self.kb.variables[name] = var

    def _parameter(self, name: str, spec: dict, src: Src) -> None:
        if name in self.kb.parameters:
            first = self.kb.parameters[name].src.at(key=True)
            self.log.error(f"parameter '{name}' is already defined at {first}", src.at(key=True))
            return
        rng = tuple(float(v) for v in spec["range"]) if "range" in spec else None
        param = Parameter(name, float(spec["default"]), src, rng, dict(spec.get("combines", {})), spec.get("doc"),
                          spec.get("unit"))
        if rng and not rng[0] <= param.default <= rng[1]:
            self.log.error(f"default {param.default:g} of '{name}' lies off its range [{rng[0]:g}, {rng[1]:g}]",
                           src.at("default"))
        self.kb.parameters[name] = param

    def _block(self, spec: dict, src: Src, bad: set) -> None:
        name = spec["name"]
        ops = dict(DEFAULT_OPERATORS, **spec.get("operators", {}))
        block = self.kb.blocks.get(name)
        if block is None:
            block = self.kb.blocks[name] = Block(name, ops, [], src, spec.get("doc"))
        elif "operators" in spec and ops != block.operators:
            self.log.error(f"block '{name}' was declared with other operators at {block.src.at('name')}",
                           src.at("operators"), "set operators once, or override them in a style's 'operators'")
        for j, rspec in enumerate(spec["rules"]):
            rule = None
            if src.path + ("rules", j) not in bad:
                rule = self._rule(rspec, Src(src.smap, src.path + ("rules", j)), name)
            if rule is None:
                self.kb.failed_rules += 1
            else:
                block.rules.append(rule)

    def _rule(self, spec: dict, src: Src, block: str) -> Rule | None:
        rid = spec["id"]
        if rid in self.rule_ids:
            self.log.error(f"duplicate rule id '{rid}' (first used at {self.rule_ids[rid]})", src.at("id"))
            return None
        self.rule_ids[rid] = src.at("id")
        try:
            if "rule" in spec:
                if "if" in spec or "then" in spec:
                    self.log.error("give either 'rule' or 'if'/'then', not both", src.at("rule", key=True))
                    return None
                key = "rule"
                antecedent, consequents, _ = parse_rule(spec["rule"])
            else:
                key = "if"
                antecedent = parse_antecedent(spec["if"])
                key = "then"
                consequents = parse_consequents(spec["then"])
        except RuleSyntaxError as exc:
            self.log.error(f"rule '{rid}': {exc.message}", src.inside(key, offset=exc.offset), exc.hint)
            return None
        except RecursionError:
            self.log.error(f"rule '{rid}': the condition is nested too deeply", src.at(key),
                           "fewer parentheses or 'not's")
            return None
        weight = self._number(spec.get("weight", 1.0), src, "weight")
        if weight is None:
            return None
        form = ("rule", "rule") if "rule" in spec else ("if", "then")
        return Rule(rid, block, antecedent, consequents, src, *form, weight, spec.get("source"), spec.get("why"))

    # -- styles ------------------------------------------------------------
    def read_style(self, style: str, dirs: list[Path], seen: tuple[str, ...] = ()) -> None:
        styles = style_names(dirs)
        path = Path(style)
        if style in styles:
            path = styles[style]
        elif not (path.suffix in (".yaml", ".yml") and path.exists()):
            self.log.error(f"unknown style '{style}'", None, did_you_mean(style, styles))
            return
        if style in seen:
            self.log.error(f"style '{style}' extends itself: {' -> '.join(seen + (style,))}", None)
            return
        header = _peek_style(path) or {}
        for parent in header.get("extends", []) if isinstance(header.get("extends"), list) else []:
            self.read_style(parent, dirs, seen + (style,))
        data = self.read_file(path)
        if data is not None and "style" not in data:
            self.log.warning("style file has no 'style:' header (name, description)", Location(str(path), 1, 1))
        self.kb.style = style


def _within(path: Path, root: Path) -> bool:
    """``path`` (symlinks followed) lies inside ``root``."""
    try:
        path.resolve().relative_to(root.resolve())
    except (ValueError, OSError, RuntimeError):
        return False
    return True


def _peek_style(path: Path) -> dict | None:
    """The ``style`` header of a style file, read without reporting (the full read reports)."""
    log = ProblemLog()
    try:
        data, _ = load_yaml(read_text(path, "knowledge file"), str(path), log)
    except KbpaintError:
        return None
    header = data.get("style") if isinstance(data, dict) else None
    return header if isinstance(header, dict) else None


def list_styles(dirs: list[Path]) -> list[tuple[str, str, Path]]:
    """(name, one-line description, file) of the styles in the ``styles/`` folders of ``dirs``."""
    out = []
    for name, path in sorted(style_names(dirs).items()):
        header = _peek_style(path) or {}
        out.append((name, str(header.get("description", "(no description)")), path))
    return out


def _mapping(data: dict, key: str, bad: set):
    section = data.get(key)
    if (key,) in bad or not isinstance(section, dict):
        return []
    return [(k, v) for k, v in section.items() if (key, k) not in bad]


def _sequence(data: dict, key: str, bad: set):
    """(index, item) of a list section, leaving out what the schema found wrong."""
    section = data.get(key)
    if (key,) in bad or not isinstance(section, list):
        return []
    return [(i, v) for i, v in enumerate(section) if (key, i) not in bad]


def _item(path: tuple) -> tuple:
    """The item a schema error disqualifies: a rule, a block, a term, a variable, a parameter."""
    if len(path) >= 4 and (path[0], path[2]) in (("blocks", "rules"), ("variables", "terms")):
        return path[:4]
    return path[:2]
