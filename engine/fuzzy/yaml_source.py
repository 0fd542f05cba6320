"""Safe YAML loading that remembers where every key and value came from.

PyYAML composes a node graph with marks; we build plain Python data from it ourselves
(no object-constructing tags are honoured) and keep, for each path into the data,
the location of the value and of its key. Errors then point at file:line:column.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import yaml

from ..errors import Location, ProblemLog

Path = tuple  # of str keys and int indices

_PLAIN_TAGS = {
    "tag:yaml.org,2002:str",
    "tag:yaml.org,2002:int",
    "tag:yaml.org,2002:float",
    "tag:yaml.org,2002:bool",
    "tag:yaml.org,2002:null",
}


@dataclass
class ScalarSpan:
    """Where a scalar's text starts, and whether columns inside it map one to one."""

    location: Location
    exact: bool  # single-line plain or quoted scalar: offset n in the text is column + n


@dataclass
class SourceMap:
    """Locations of the values and keys of one YAML file, by path."""

    file: str
    lines: list[str]
    values: dict[Path, ScalarSpan] = field(default_factory=dict)
    keys: dict[Path, Location] = field(default_factory=dict)

    def at(self, path: Path, *, key: bool = False) -> Location:
        """The location of ``path`` (its key when ``key``), else of its nearest parent."""
        path = tuple(path)
        while True:
            if key and path in self.keys:
                return self.keys[path]
            if path in self.values:
                return self.values[path].location
            if not path:
                return Location(self.file, 1, 1)
            path = path[:-1]

    def inside(self, path: Path, offset: int) -> Location:
        """The location of character ``offset`` of the scalar at ``path``."""
        span = self.values.get(tuple(path))
        if span is None:
            return self.at(path)
        return span.location.shifted(offset) if span.exact else span.location

    def line(self, location: Location) -> str | None:
        if location.file == self.file and 0 < location.line <= len(self.lines):
            return self.lines[location.line - 1]
        return None


def _loc(file: str, mark) -> Location:
    return Location(file, mark.line + 1, mark.column + 1)


def _compose(text: str):
    """The YAML node tree with its marks: by libyaml when PyYAML has it (several times
    faster), else, or when the text has a problem, by PyYAML's own parser, whose messages
    and marks the problems report."""
    fast = getattr(yaml, "CSafeLoader", None)
    if fast is not None:
        try:
            return yaml.compose(text, Loader=fast)
        except yaml.YAMLError:
            pass
    return yaml.compose(text, Loader=yaml.SafeLoader)


def load_yaml(text: str, file: str, log: ProblemLog) -> tuple[Any, SourceMap]:
    """Parse ``text``; problems go to ``log``. Returns (data or None, source map)."""
    smap = SourceMap(file, text.splitlines())
    try:
        node = _compose(text)
    except RecursionError:
        log.error("nested more deeply than a knowledge file may be", Location(file, 1, 1),
                  "flatten the lists and mappings")
        return None, smap
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        where = _loc(file, mark) if mark else Location(file)
        message = exc.problem or str(exc)
        if exc.context:
            message = f"{message} ({exc.context})"
        log.error(f"YAML syntax error: {message}", where)
        return None, smap
    except yaml.YAMLError as exc:
        log.error(f"YAML error: {exc}", Location(file))
        return None, smap
    if node is None:
        return {}, smap
    constructor = yaml.SafeLoader("")
    before = len(log.problems)
    data = _build(node, (), smap, constructor, log, [0])
    if len(log.problems) > before:  # a disallowed tag or node: the file is not read further
        return None, smap
    return data, smap


MAX_NODES = 1_000_000


def _build(node, path: Path, smap: SourceMap, constructor, log: ProblemLog, count: list):
    loc = _loc(smap.file, node.start_mark)
    count[0] += 1
    if count[0] > MAX_NODES:
        if count[0] == MAX_NODES + 1:
            log.error(f"more than {MAX_NODES:,} YAML nodes (aliases expanding?)", loc)
        return None
    if isinstance(node, yaml.ScalarNode):
        exact = node.style in (None, "", "'", '"') and node.start_mark.line == node.end_mark.line  # libyaml: ""
        quote = 1 if node.style in ("'", '"') else 0
        smap.values[path] = ScalarSpan(loc.shifted(quote), exact and not (node.style == '"' and "\\" in node.value))
        if node.tag not in _PLAIN_TAGS:
            log.error(f"YAML tag '{node.tag}' is not allowed in knowledge files", loc,
                      "only plain scalars, lists and mappings are read")
            return None
        try:
            return constructor.construct_object(node)
        except ValueError as exc:  # e.g. an integer of more digits than Python converts
            log.error(f"not a usable number ({str(exc).split(';')[0]})", loc)
            return None
    smap.values[path] = ScalarSpan(loc, False)
    if isinstance(node, yaml.SequenceNode):
        if node.tag != "tag:yaml.org,2002:seq":
            log.error(f"YAML tag '{node.tag}' is not allowed in knowledge files", loc)
        return [_build(item, path + (i,), smap, constructor, log, count) for i, item in enumerate(node.value)]
    if isinstance(node, yaml.MappingNode):
        if node.tag != "tag:yaml.org,2002:map":
            log.error(f"YAML tag '{node.tag}' is not allowed in knowledge files", loc)
        out: dict = {}
        for key_node, value_node in node.value:
            if not isinstance(key_node, yaml.ScalarNode):
                log.error("mapping keys must be plain names", _loc(smap.file, key_node.start_mark))
                continue
            key = str(constructor.construct_object(key_node)) if key_node.tag in _PLAIN_TAGS else key_node.value
            key_loc = _loc(smap.file, key_node.start_mark)
            if key in out:
                first = smap.keys[path + (key,)]
                log.error(f"duplicate key '{key}' (first defined at line {first.line})", key_loc)
                continue
            smap.keys[path + (key,)] = key_loc
            out[key] = _build(value_node, path + (key,), smap, constructor, log, count)
        return out
    log.error("unsupported YAML node", loc)  # aliases resolve to the node types above
    return None
