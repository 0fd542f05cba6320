"""The JSON Schema is the single source of truth: the code's registries agree with it."""
from __future__ import annotations

import json

import jsonschema
import yaml

from kbpaint.cli.main import main
from kbpaint.engine.fuzzy.defuzzify import METHODS
from kbpaint.engine.fuzzy.operators import AND, OR
from kbpaint.engine.fuzzy.membership import MEMBERSHIP
from kbpaint.engine.fuzzy.schema import enum_of, membership_names, schema

from conftest import FIXTURES


def test_schema_names_match_the_code():
    s = schema()
    assert set(membership_names()) == set(MEMBERSHIP)
    for name, spec in MEMBERSHIP.items():
        prop = s["$defs"]["term"]["properties"][name]
        assert prop["minItems"] == prop["maxItems"] == spec.arity, name
    assert set(enum_of("operators", "and")) == set(AND)
    assert set(enum_of("operators", "or")) == set(OR)
    assert set(enum_of("variable", "defuzzify")) == set(METHODS)


def test_schema_is_valid_and_accepts_the_example():
    jsonschema.Draft202012Validator.check_schema(schema())
    jsonschema.validate(yaml.safe_load((FIXTURES / "example.yaml").read_text()), schema())


def test_schema_command_prints_it(capsys):
    assert main(["rules", "schema"]) == 0
    assert json.loads(capsys.readouterr().out)["$id"] == schema()["$id"]
