"""The knowledge language's JSON Schema: loading it and reporting violations by location.

``knowledge.schema.json`` is the single source of truth for the shape of a knowledge
file; messages are built from the schema and the offending data (allowed keys and
values give the did-you-mean hints), never from the validator's own wording.
"""
from __future__ import annotations

import json
from functools import lru_cache
from importlib import resources

import jsonschema

from ..errors import ProblemLog, did_you_mean
from .yaml_source import SourceMap


@lru_cache(maxsize=1)
def schema() -> dict:
    return json.loads(resources.files(__package__).joinpath("knowledge.schema.json").read_text("utf-8"))


def schema_text() -> str:
    return resources.files(__package__).joinpath("knowledge.schema.json").read_text("utf-8")


def enum_of(*path: str) -> list[str]:
    """Allowed values of an enum in the schema's definitions, e.g. ``enum_of('operators', 'and')``."""
    node = schema()["$defs"][path[0]]
    for key in path[1:]:
        node = node["properties"][key]
    return list(node["enum"])


def membership_names() -> list[str]:
    return [k for k in schema()["$defs"]["term"]["properties"] if k != "doc"]


@lru_cache(maxsize=1)
def _validator():
    return jsonschema.Draft202012Validator(schema())


def _resolve(node: dict) -> dict:
    while "$ref" in node:
        node = schema()["$defs"][node["$ref"].rsplit("/", 1)[1]]
    return node


def _type_name(value) -> str:
    return {bool: "true/false", int: "a number", float: "a number", str: "a string",
            list: "a list", dict: "a mapping", type(None): "nothing"}.get(type(value), type(value).__name__)


def validate(data, smap: SourceMap, log: ProblemLog) -> list[tuple]:
    """Report every schema violation in ``data``; returns the data paths they concern."""
    errors = sorted(_validator().iter_errors(data), key=lambda e: list(map(str, e.absolute_path)))
    for err in errors:
        _report(err, smap, log)
    return [tuple(e.absolute_path) for e in errors]


def _report(err, smap: SourceMap, log: ProblemLog) -> None:
    path = tuple(err.absolute_path)
    node = _resolve(err.schema) if isinstance(err.schema, dict) else {}
    kind = err.validator
    inst = err.instance
    if kind == "additionalProperties" and isinstance(inst, dict):
        allowed = list(err.schema.get("properties", {}))
        for key in inst:
            if key not in allowed:
                where = " in " + path_label(path) if path else ""
                log.error(f"unknown key '{key}'{where}", smap.at(path + (key,), key=True),
                          did_you_mean(key, allowed))
        return
    where = smap.at(path)
    if kind == "required":
        missing = [k for k in err.validator_value if k not in inst]
        for key in missing:
            log.error(f"missing key '{key}' in {path_label(path)}", where)
    elif kind == "enum":
        log.error(f"'{inst}' is not allowed for {path_label(path)}", where, did_you_mean(str(inst), err.validator_value))
    elif kind == "type":
        wanted = err.validator_value if isinstance(err.validator_value, list) else [err.validator_value]
        names = {"number": "a number", "string": "a string (expression)", "integer": "a whole number",
                 "object": "a mapping", "array": "a list"}
        log.error(f"expected {' or '.join(names.get(w, w) for w in wanted)} for {path_label(path)}, "
                  f"got {_type_name(inst)}", where)
    elif kind in ("minItems", "maxItems"):
        expected = err.schema.get("minItems")
        if expected == err.schema.get("maxItems"):
            log.error(f"{path_label(path)} takes {expected} values, got {len(inst)}", where,
                      err.schema.get("description"))
        else:
            log.error(f"{path_label(path)} has {len(inst)} values ({kind} {err.validator_value})", where)
    elif kind in ("minimum", "maximum"):
        op = ">=" if kind == "minimum" else "<="
        log.error(f"{path_label(path)} must be {op} {err.validator_value}, got {inst}", where)
    elif kind == "minProperties":
        log.error(f"{path_label(path)} is empty", where, node.get("x-message"))
    elif kind == "pattern":
        log.error(f"'{inst}' is not a valid {path_label(path) or 'name'}", where,
                  err.schema.get("x-message") or node.get("x-message"))
    elif kind == "propertyNames":
        log.error(f"'{inst}' is not a valid name", where, node.get("x-message"))
    elif kind in ("anyOf", "oneOf"):
        log.error(node.get("x-message") or f"{path_label(path)} does not match any allowed form", where)
    else:
        log.error(f"{path_label(path)}: {err.message}", where)


def path_label(path: tuple) -> str:
    """A readable name for a place in a knowledge file, e.g. ``variables.value.range``."""
    parts = []
    for p in path:
        parts.append(f"[{p}]" if isinstance(p, int) else ("." if parts else "") + str(p))
    return "".join(parts) or "the file"
