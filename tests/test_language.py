"""The knowledge language means what it says: the issue's example, rule text, includes, parameters, styles."""
from __future__ import annotations

import numpy as np
import pytest

from kbpaint.engine import KbpaintError, load_knowledge, shipped_knowledge
from kbpaint.engine.fuzzy.rule_text import And, Is, Not, Or, RuleSyntaxError, parse_antecedent, parse_rule

from conftest import FIXTURES

EXAMPLE = FIXTURES / "example.yaml"


def test_example_loads_as_written():
    kb = load_knowledge([EXAMPLE])
    k = kb.knowledge
    assert [v.name for v in kb.inputs] == ["coi_distance", "value"]
    out = k.variables["edge_hardness"]
    assert (out.range, out.resolution, out.defuzzify, out.default) == ((0, 1), 101, "centroid", 0.5)
    assert k.variables["value"].terms["dark"].params == (0, 0, 0.25, 0.45)
    assert k.variables["coi_distance"].terms["near"].function == "zmf"
    r1, r2 = kb.rules
    assert (r1.id, r1.source, r1.weight) == ("sharp-at-centre", "docs/painter-knowledge.md §6", 1.0)
    assert r1.text == "if coi_distance is near and value is not mid then edge_hardness is hard"
    assert r2.weight == 0.8 and r2.why.startswith("Away from")
    assert k.blocks["edges"].operators == {"and": "min", "or": "max", "implication": "min", "aggregation": "max"}


def test_example_means_what_it_says():
    kb = load_knowledge([EXAMPLE])
    # at the centre of interest on a dark value: only sharp-at-centre fires, fully -> the centroid of 'hard'
    res = kb.infer({"coi_distance": np.array([0.0, 1.0, 0.0]), "value": np.array([0.1, 0.5, 0.5])})
    assert res.firing["sharp-at-centre"][0] == 1.0
    assert res.firing["soft-away-from-centre"][0] == 0.0
    hard_centroid = (0.7 + 1 + 1) / 3
    assert res.outputs["edge_hardness"][0] == pytest.approx(hard_centroid, abs=1e-9)
    # far away: soft at weight 0.8 -> the clipped soft triangle, symmetric about 0.35
    assert res.firing["soft-away-from-centre"][1] == pytest.approx(0.8)
    assert res.outputs["edge_hardness"][1] == pytest.approx(0.35, abs=1e-9)
    # at the centre on a mid value nothing fires: the default, and it is counted
    assert res.outputs["edge_hardness"][2] == 0.5
    assert res.unfired["edge_hardness"] == 1


def test_precedence_and_over_or_and_parentheses():
    e = parse_antecedent("a is x or b is y and c is z")
    assert isinstance(e, Or) and isinstance(e.items[1], And)
    e = parse_antecedent("(a is x or b is y) and not c is very z")
    assert isinstance(e, And) and isinstance(e.items[0], Or) and isinstance(e.items[1], Not)
    cond = e.items[1].item
    assert isinstance(cond, Is) and [h.text for h in cond.hedges] == ["very"] and cond.term.text == "z"


def test_rule_form_with_several_consequents(write):
    path = write("k.yaml", """
variables:
  v: {kind: input, range: [0, 1], terms: {lo: {trimf: [0, 0, 1]}, hi: {trimf: [0, 1, 1]}}}
  a: {kind: output, range: [0, 1], default: 0, terms: {up: {trimf: [0, 1, 1]}}}
  b: {kind: output, range: [0, 1], default: 0, terms: {up: {trimf: [0, 1, 1]}}}
blocks:
  - name: x
    rules:
      - {id: both, rule: "if v is hi then a is up and b is very up"}
""")
    kb = load_knowledge([path])
    res = kb.infer({"v": np.array([1.0, 0.5])})
    assert res.outputs["a"][0] == pytest.approx(2 / 3)
    # 'very up' = up^2 clipped at 0.5: heavier towards 1 than plain 'up' clipped at 0.5
    assert res.outputs["b"][1] > 0.5


@pytest.mark.parametrize("text,offset", [("if a is x then", 14), ("if a is x and then b is y", 14),
                                         ("if a x then b is y", 5), ("if (a is x then b is y", 11)])
def test_rule_syntax_errors_have_offsets(text, offset):
    with pytest.raises(RuleSyntaxError) as err:
        parse_rule(text)
    assert err.value.offset == offset


def test_includes_resolve_relative_and_load_once(write):
    write("sub/vars.yaml", """
variables:
  v: {kind: input, range: [0, 1], terms: {hi: {trimf: [0, 1, 1]}}}
  o: {kind: output, range: [0, 1], default: 0, terms: {up: {trimf: [0, 1, 1]}}}
""")
    write("sub/rules.yaml", "include: [vars.yaml]\nblocks: [{name: b, rules: [{id: r, if: v is hi, then: o is up}]}]\n")
    top = write("top.yaml", "include: [sub/vars.yaml, sub/rules.yaml]\n")
    kb = load_knowledge([top])
    assert [r.id for r in kb.rules] == ["r"]


def test_parameters_move_terms_and_higher_levels_combine_lower(write):
    path = write("k.yaml", """
parameters:
  mouth.corner_pull: {default: 0.0, range: [0, 1]}
  nostril.flare: {default: 0.0, range: [0, 1]}
  smile: {default: 0, range: [0, 1], combines: {mouth.corner_pull: 0.8, nostril.flare: 0.3}}
  joy: {default: 0, range: [0, 1], combines: {smile: 1.0}}
variables:
  v: {kind: input, range: [0, 1], terms: {hi: {trapmf: [0, "mouth.corner_pull", 1, 1]}}}
  o: {kind: output, range: [0, 1], default: 0, terms: {up: {trimf: [0, 1, 1]}}}
blocks: [{name: b, rules: [{id: r, if: v is hi, then: o is up, weight: "1 - 0.5 * nostril.flare"}]}]
""")
    kb = load_knowledge([path], params={"joy": 0.5})
    assert kb.parameters["smile"] == pytest.approx(0.5)
    assert kb.parameters["mouth.corner_pull"] == pytest.approx(0.4)
    assert kb.parameters["nostril.flare"] == pytest.approx(0.15)
    assert kb.knowledge.variables["v"].terms["hi"].params[1] == pytest.approx(0.4)
    assert kb.rules[0].weight == pytest.approx(1 - 0.075)
    with pytest.raises(KbpaintError, match="unknown parameter 'smiel'"):
        load_knowledge([path], params={"smiel": 1})


def test_styles_set_disable_add_and_override(write, tmp_path):
    base = write("kb/base.yaml", """
parameters:
  tone.split: {default: 0.5, range: [0, 1]}
variables:
  v: {kind: input, range: [0, 1], terms: {lo: {trapmf: [0, 0, "tone.split", 1]}, hi: {trimf: [0, 1, 1]}}}
  o: {kind: output, range: [0, 1], default: 0.5, terms: {down: {trimf: [0, 0, 1]}, up: {trimf: [0, 1, 1]}}}
blocks:
  - {name: b, rules: [{id: lo-down, if: v is lo, then: o is down}, {id: hi-up, if: v is hi, then: o is up}]}
""")
    write("kb/styles/calm.yaml", """
style: {name: calm, description: Lower values go further down.}
set: {tone.split: 0.8}
""")
    write("kb/styles/stark.yaml", """
style: {name: stark, description: "Only the lights speak, summed.", extends: [calm]}
disable: [lo-down]
operators: {b: {aggregation: sum}}
blocks:
  - {name: extra, operators: {aggregation: sum}, rules: [{id: hi-up-again, if: v is very hi, then: o is up}]}
""")
    kbdir = base.parent
    plain = load_knowledge([kbdir])
    calm = load_knowledge([kbdir], style="calm")
    stark = load_knowledge([kbdir], style="stark")
    assert plain.parameters["tone.split"] == 0.5 and calm.parameters["tone.split"] == 0.8
    assert stark.parameters["tone.split"] == 0.8  # inherited from calm
    assert [r.id for r in stark.rules] == ["hi-up", "hi-up-again"]
    assert stark.knowledge.blocks["b"].operators["aggregation"] == "sum"
    v = np.array([0.6])
    assert calm.infer({"v": v}).outputs["o"][0] < plain.infer({"v": v}).outputs["o"][0]
    with pytest.raises(KbpaintError, match="unknown style 'stak'"):
        load_knowledge([kbdir], style="stak")


def test_user_directory_extends_the_shipped_knowledge(write):
    extra = write("mine/extra.yaml", """
blocks:
  - name: edges
    rules:
      - {id: my-rule, if: value is dark, then: edge_hardness is found, source: my notes, why: testing}
""")
    kb = load_knowledge([shipped_knowledge(), extra.parent])
    assert "my-rule" in [r.id for r in kb.rules]
    assert len(kb.rules) == len(load_knowledge([shipped_knowledge()]).rules) + 1


def test_redefining_a_variable_is_an_error(write):
    a = write("a.yaml", "variables: {v: {kind: input, range: [0, 1], terms: {hi: {trimf: [0, 1, 1]}}}}\n")
    b = write("b.yaml", "variables: {v: {kind: input, range: [0, 2], terms: {hi: {trimf: [0, 1, 1]}}}}\n")
    with pytest.raises(KbpaintError, match=r"variable 'v' is already defined at .*a.yaml:1:13"):
        load_knowledge([a, b])
