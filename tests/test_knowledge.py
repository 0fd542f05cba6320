"""The shipped knowledge does what its rules say, on synthetic percepts and on real photos."""
from __future__ import annotations

import re

import numpy as np
import pytest
from skimage import data

from kbpaint.cli.main import main
from kbpaint.engine import load_knowledge, shipped_knowledge
from kbpaint.engine.perception.analysis import analyze
from kbpaint.engine.perception.photo import Photo

from conftest import FIXTURES, SHARED_PHOTOS

N = 64
STYLES = ["realist", "impressionistic", "expressionistic", "alla-prima", "low-key"]


@pytest.fixture(scope="module")
def kb():
    return load_knowledge([shipped_knowledge()])


def percepts(kb, **over):
    """A neutral region (mid value, halftone, figure, no edge) with some percepts changed."""
    base = {v.name: np.full(N, (v.range[0] + v.range[1]) / 2) for v in kb.inputs}
    base.update({"skin": np.ones(N), "background": np.zeros(N), "object": np.ones(N),
                 "tone_light": np.zeros(N), "tone_halftone": np.zeros(N), "tone_shadow": np.zeros(N),
                 "tone_cast_shadow": np.zeros(N), "tone_reflected_light": np.zeros(N),
                 "tone_highlight": np.zeros(N), "tone_core": np.zeros(N), "plane_turn": np.zeros(N), "down_facing": np.zeros(N),
                 "edge_value_difference": np.full(N, 0.3),
                 "coi_distance": np.full(N, 0.5), "light_warmth": np.ones(N), "chroma": np.full(N, 0.2),
                 "shadow_contrast": np.zeros(N), "chroma_to_light": np.full(N, 1.5)})
    base.update({k: np.broadcast_to(np.asarray(v, float), (N,)).copy() for k, v in over.items()})
    return base


def lit(kb, **over):
    return kb.infer(percepts(kb, tone_light=1.0, value=0.8, **over)).outputs


def shadowed(kb, value=0.2, **over):
    return kb.infer(percepts(kb, tone_shadow=1.0, value=value, **over)).outputs


@pytest.mark.parametrize("light,sign", [(1.0, 1), (-1.0, -1)])
def test_shadows_take_the_temperature_opposite_to_the_light(kb, light, sign):
    warm_lit = lit(kb, light_warmth=light)["temperature"].mean()
    cool_shadow = shadowed(kb, light_warmth=light)["temperature"].mean()
    assert sign * warm_lit > 0.3 and sign * cool_shadow < -0.3


def test_equal_values_lose_the_edge(kb):
    from kbpaint.engine.fuzzy import explain

    inf = kb.infer(percepts(kb, edge_value_difference=0.0))
    assert inf.outputs["edge_hardness"].mean() < 0.25 and inf.outputs["lift_off"].mean() > 0.7
    out = {o["name"]: o for o in explain.trace(inf, (0,))["outputs"]}
    assert out["edge_hardness"]["dominating_rule"] == "equal-values-lose-the-edge"
    found = kb.infer(percepts(kb, edge_value_difference=0.4)).outputs["edge_hardness"].mean()
    assert found > inf.outputs["edge_hardness"].mean() + 0.25


def test_edge_hardness_falls_with_distance_from_the_centre(kb):
    d = np.linspace(0, 1, N)
    h = kb.infer(percepts(kb, coi_distance=d, edge_value_difference=0.4)).outputs["edge_hardness"]
    assert h[0] > 0.85 and h[-1] < h[0] - 0.35
    assert np.all(np.diff(h) <= 1e-9)  # never harder further away


def test_found_lines_start_pressed_and_lost_edges_lift_off(kb):
    found = kb.infer(percepts(kb, coi_distance=0.0, edge_value_difference=0.4)).outputs
    lost = kb.infer(percepts(kb, coi_distance=0.0, edge_value_difference=0.0)).outputs
    assert found["start_pressure"].mean() > 0.75 and found["lift_off"].mean() < 0.25
    assert lost["lift_off"].mean() > found["lift_off"].mean() + 0.5


def test_the_core_is_stressed_where_halftone_meets_shadow(kb):
    """The core rule fires on the core percept (halftone next to the shadow mass)."""
    core = kb.infer(percepts(kb, tone_halftone=1.0, tone_core=1.0)).outputs["core_emphasis"]
    light = kb.infer(percepts(kb, tone_light=1.0, tone_core=0.0)).outputs["core_emphasis"]
    back = kb.infer(percepts(kb, tone_halftone=1.0, tone_core=1.0, background=1.0, skin=0.0)).outputs
    assert core.mean() > 0.7 and light.mean() < 0.1 and back["core_emphasis"].mean() < 0.1
    weak = load_knowledge([shipped_knowledge()], params={"core.emphasis": 0.3})
    assert weak.infer(percepts(weak, tone_halftone=1.0, tone_core=1.0)).outputs["core_emphasis"].mean() < core.mean()


def test_the_background_recedes_and_the_figure_does_not(kb):
    fig = kb.infer(percepts(kb)).outputs["background_treatment"]
    plain = kb.infer(percepts(kb, background=1.0, skin=0.0, busyness=0.0, coi_distance=0.5)).outputs
    busy = kb.infer(percepts(kb, background=1.0, skin=0.0, busyness=1.0, coi_distance=0.5)).outputs
    assert fig.mean() < 0.25
    assert 0.4 < plain["background_treatment"].mean() < busy["background_treatment"].mean()


def test_the_shadow_side_is_darkened_only_where_the_photo_has_not_modelled_it_already(kb):
    """About 40% darker than the lit side: a photo whose shadows are already that dark keeps them."""
    flat = shadowed(kb, shadow_contrast=0.0)["value_scale"].mean()
    modelled = shadowed(kb, shadow_contrast=0.6)["value_scale"].mean()
    assert flat < 0.8 and modelled == pytest.approx(1.0, abs=0.05)


def test_planes_turned_from_the_light_are_darker_and_down_planes_borrow_colour(kb):
    lit_plane = lit(kb, n_dot_l=0.95)["value_scale"].mean()
    turned = kb.infer(percepts(kb, tone_halftone=1.0, n_dot_l=0.05)).outputs["value_scale"].mean()
    facing = kb.infer(percepts(kb, tone_halftone=1.0, n_dot_l=0.95)).outputs["value_scale"].mean()
    assert turned < facing - 0.1 and lit_plane == pytest.approx(1.0, abs=0.05)
    down = kb.infer(percepts(kb, tone_shadow=1.0, down_facing=1.0)).outputs["borrowed_colour"].mean()
    front = kb.infer(percepts(kb, tone_shadow=1.0, down_facing=0.0)).outputs["borrowed_colour"].mean()
    assert down > 0.6 > 0.2 > front


def test_shadows_get_less_detail_and_chroma_than_the_light(kb):
    a, b = lit(kb, coi_distance=0.5), shadowed(kb, value=0.4, coi_distance=0.5)
    assert b["detail"].mean() < a["detail"].mean()
    assert b["chroma_scale"].mean() < 0.6 < a["chroma_scale"].mean()


def test_only_a_shadow_as_strong_as_the_light_is_greyed(kb):
    """No strong colour in the shadows (§3), judged against the flesh in the light: a shadow
    whose chroma is 1.6 times the lit skin's is greyed (chroma_scale measured x0.37), one at
    0.4 times keeps most of its colour (x0.82, the harmony's discord greying it a little);
    colour.strong_shadow_chroma at its least (0.35) greys that one too (x0.57)."""
    strong, quiet = (shadowed(kb, value=0.4, chroma_to_light=r)["chroma_scale"].mean() for r in (1.6, 0.4))
    assert strong < 0.45 and quiet > 0.75, (strong, quiet)
    every = load_knowledge([shipped_knowledge()], params={"colour.strong_shadow_chroma": 0.35})
    assert shadowed(every, value=0.4, chroma_to_light=0.4)["chroma_scale"].mean() < quiet - 0.15


def test_the_deepest_shadow_keeps_part_of_its_quiet_colour(kb):
    """Greyed again, a dark quiet colour turns to black: in the deepest shadow (value deep)
    a colour that is not vivid keeps more chroma (measured x0.61) than a vivid one there or
    a quiet one in a shadow that is not deep (x0.37 both); still less than in the light."""
    deep_quiet, deep_vivid, mid_quiet = (shadowed(kb, value=v, chroma=c)["chroma_scale"].mean()
                                         for v, c in ((0.2, 0.1), (0.2, 0.45), (0.4, 0.1)))
    assert deep_vivid < 0.45 and mid_quiet < 0.45 and deep_quiet > 0.55, (deep_quiet, deep_vivid, mid_quiet)
    assert deep_quiet < lit(kb, chroma=0.1)["chroma_scale"].mean()


def test_shadow_side_painted_about_forty_percent_darker(kb):
    """The shadow side's value factor sits near 1 - shadow_darkening (0.6), within 0.12."""
    v = shadowed(kb)["value_scale"].mean()
    assert v == pytest.approx(0.6, abs=0.12)  # the 'darker' term peaks at 1 - 0.4
    assert v < lit(kb)["value_scale"].mean() - 0.2
    darker = load_knowledge([shipped_knowledge()], params={"value_plan.shadow_darkening": 0.55})
    assert shadowed(darker)["value_scale"].mean() < v


def test_highlights_are_marked_and_opposite_to_the_light(kb):
    out = kb.infer(percepts(kb, tone_highlight=1.0, tone_light=1.0, value=0.95, light_warmth=1.0)).outputs
    assert out["highlight"].mean() > 0.6 and out["temperature"].mean() < 0
    assert kb.infer(percepts(kb)).outputs["highlight"].mean() < 0.2
    # white hair, a white collar: local colour in its mass, not a highlight
    on_hair = kb.infer(percepts(kb, tone_highlight=1.0, tone_light=1.0, value=0.95, light_warmth=1.0,
                                skin=0.0, object=2.0)).outputs
    assert on_hair["highlight"].mean() < 0.2


@pytest.fixture(scope="module")
def astronaut():
    return analyze(Photo(data.astronaut().astype(np.float32) / 255, "astronaut", 8, False, False, False))


def test_on_the_astronaut_detail_is_highest_at_the_face(kb, astronaut):
    out = kb.infer(astronaut.percepts).outputs
    x, y, w, h = astronaut.faces[0].box
    face = out["detail"][y:y + h, x:x + w].mean()
    assert face > out["detail"].mean() + 0.15
    hl = out["highlight"] > 0.5
    skin = astronaut.percepts["skin"] > 0.5
    assert (hl & skin).sum() < 0.05 * skin.sum()  # highlights are sparse


def test_painted_values_have_one_unequal_dominant_on_the_astronaut(kb, astronaut):
    """One of dark / middle / light covers at least 70% (value_plan.dominance) of the painted
    values, so the other two together cover less than half of it; values fall on nine steps
    except on the features to be drawn, whose gradations stay inside their band."""
    from kbpaint.engine.annotations import annotate
    from kbpaint.engine.painted import shares

    ann = annotate(astronaut, kb.infer(astronaut.percepts))
    report = ann.meta["value_plan"]
    got = shares(ann.values["painted_value"], tuple(astronaut.plan["value_plan"]["thresholds"]))
    top = max(got.values())
    assert top >= 0.7 and sum(got.values()) - top < 0.5 * top
    assert got == pytest.approx(report["shares_after"], abs=1e-6) and report["dominant"] == max(got, key=got.get)
    pv, feature = ann.values["painted_value"], astronaut.percepts["feature"]
    assert np.unique(pv[feature == 0]).size <= 9
    drawn = feature > 0
    assert np.unique(pv[drawn]).size > 100  # the lids' and the lips' modelling kept
    snapped = annotate(astronaut, load_knowledge([shipped_knowledge()], params={"value_plan.drawn_gradation": 0})
                       .infer(astronaut.percepts)).values["painted_value"]
    assert np.unique(snapped).size <= 9
    lo, hi = astronaut.plan["value_plan"].get("painted_range", (0.0, 1.0))
    cuts = lo + (hi - lo) * np.asarray(astronaut.plan["value_plan"]["thresholds"])
    assert (np.digitize(pv[drawn], cuts) == np.digitize(snapped[drawn], cuts)).all()  # each in its mass


@pytest.mark.parametrize("style", STYLES)
def test_every_style_loads_clean(style, capsys):
    assert main(["rules", "check", "--style", style]) == 0


def test_styles_move_the_annotations(kb, astronaut):
    base = kb.infer(astronaut.percepts).outputs
    expr = load_knowledge([shipped_knowledge()], style="expressionistic").infer(astronaut.percepts).outputs
    low = load_knowledge([shipped_knowledge()], style="low-key").infer(astronaut.percepts).outputs
    sketch = load_knowledge([shipped_knowledge()], style="alla-prima").infer(astronaut.percepts).outputs
    assert expr["chroma_scale"].mean() > base["chroma_scale"].mean() + 0.1
    assert expr["opposing_strokes"].mean() > base["opposing_strokes"].mean()
    assert low["value_scale"].mean() < base["value_scale"].mean() - 0.05
    assert sketch["detail"].mean() < base["detail"].mean()


def test_styles_command_lists_each_with_one_line(capsys):
    assert main(["styles"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert [line.split()[0] for line in lines] == sorted(STYLES)


def test_coverage_accounts_for_every_fact_and_the_doc_is_current(capsys):
    from conftest import FIXTURES

    assert main(["rules", "coverage"]) == 0
    table = capsys.readouterr().out
    assert table.strip().endswith("0 neither")
    doc = (FIXTURES.parents[1] / "docs" / "coverage.md").read_text()
    assert table in doc, "docs/coverage.md is stale: regenerate it with 'kbpaint rules coverage'"


def test_a_fact_naming_an_unknown_rule_is_an_error(write):
    from kbpaint.engine import KbpaintError

    path = write("k.yaml", """
variables:
  v: {kind: input, range: [0, 1], terms: {hi: {trimf: [0, 1, 1]}}}
  o: {kind: output, range: [0, 1], default: 0, terms: {up: {trimf: [0, 1, 1]}}}
blocks: [{name: b, rules: [{id: lift, if: v is hi, then: o is up}]}]
facts:
  - {id: f, section: §1, fact: Something true., rules: [lfit]}
""")
    with pytest.raises(KbpaintError, match="fact 'f' names unknown rule 'lfit'"):
        load_knowledge([path])


def test_every_output_is_documented_in_annotations_md(kb):
    from conftest import FIXTURES

    doc = (FIXTURES.parents[1] / "docs" / "annotations.md").read_text()
    for v in kb.outputs:
        assert f"| `{v.name}` | [{v.range[0]:g}, {v.range[1]:g}] | {v.default:g} |" in doc, v.name


def test_low_key_lowers_the_dominant_painted_value(kb, astronaut):
    from kbpaint.engine.annotations import annotate

    low = load_knowledge([shipped_knowledge()], style="low-key")
    base = annotate(astronaut, kb.infer(astronaut.percepts))
    dark = annotate(astronaut, low.infer(astronaut.percepts))
    d = dark.meta["value_plan"]
    assert d["dominant"] == "dark" and d["shares_after"]["dark"] >= 0.7
    assert np.median(dark.values["painted_value"]) < np.median(base.values["painted_value"]) - 0.2


def test_the_dominants_complement_is_greyed_except_as_an_accent_at_the_centre(kb):
    vivid = dict(chroma=0.5, tone_light=1.0)
    far = kb.infer(percepts(kb, hue_offset=1.0, coi_distance=0.5, **vivid)).outputs["chroma_scale"]
    near = kb.infer(percepts(kb, hue_offset=1.0, coi_distance=0.0, **vivid)).outputs["chroma_scale"]
    analogous = kb.infer(percepts(kb, hue_offset=0.0, coi_distance=0.5, **vivid)).outputs["chroma_scale"]
    assert far.mean() < analogous.mean() - 0.05 and near.mean() > analogous.mean() + 0.05


def test_hue_offset_uses_munsell_like_complements():
    """Red's complement is blue-green rather than the red-yellow-blue wheel's green, yellow's
    purple-blue rather than violet."""
    from kbpaint.engine.perception.features import colour, hue_offset

    red, yellow = (0.8, 0.1, 0.15), (0.9, 0.85, 0.1)
    blue_green, green, purple_blue, violet = (0.0, 0.55, 0.5), (0.1, 0.6, 0.1), (0.35, 0.3, 0.8), (0.5, 0.2, 0.8)
    hue = colour(np.array([[blue_green, green, purple_blue, violet]], np.float32), saturation=30)[1]
    from_red, from_yellow = hue_offset(hue, red)[0], hue_offset(hue, yellow)[0]
    assert from_red[0] > from_red[1] + 0.2 and from_red[0] > 0.8
    assert from_yellow[2] > from_yellow[3] and from_yellow[2] > 0.85


SHARED = ["side-lit-shadowed-cheek.jpg", "warm-key-light-dark-background.jpg", "elderly-overcast-soft.jpg",
          "smiling-outdoor-daylight.jpg", "studio-official-portrait.jpg"]


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
@pytest.mark.parametrize("name", SHARED)
def test_on_shared_photos_shadows_take_the_opposite_temperature_and_one_value_dominates(kb, name):
    from kbpaint.engine.annotations import annotate
    from kbpaint.engine.painted import shares
    from kbpaint.engine.perception.photo import read_photo

    a = analyze(read_photo(SHARED_PHOTOS / name))
    result = kb.infer(a.percepts)
    out = result.outputs
    skin = a.percepts["skin"] > 0.5
    lit = skin & (a.percepts["tone_light"] > 0.7)
    dark = skin & (a.percepts["tone_shadow"] > 0.7)
    sign = {"warm": 1, "cool": -1, "neutral": 0}[a.plan["colour"]["light_temperature"]]
    if sign and lit.sum() > 100 and dark.sum() > 100:
        assert sign * (out["temperature"][lit].mean() - out["temperature"][dark].mean()) > 0.3
    got = shares(annotate(a, result).values["painted_value"], tuple(a.plan["value_plan"]["thresholds"]))
    top = max(got.values())
    assert sum(got.values()) - top < 0.5 * top
    assert out["detail"][skin].mean() > out["detail"][~skin].mean()  # detail at the sitter, not around


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_on_the_side_lit_photo_the_rules_fire_where_a_painter_would_expect(kb):
    """Shadow rules lean to the shadowed (image-right) side of the face box, light rules to
    the lit side, centre rules around the eye, background rules off the figure."""
    from kbpaint.engine.perception.photo import read_photo

    a = analyze(read_photo(SHARED_PHOTOS / "side-lit-shadowed-cheek.jpg"))
    inf = kb.infer(a.percepts)
    x, y, w, h = a.faces[0].box
    face = (slice(y, y + h), slice(x, x + w))
    half = w // 2

    def share_right(rule):
        f = inf.firing[rule][face]
        return f[:, half:].sum() / max(f.sum(), 1e-9)

    lit = share_right("warm-light-warms-the-lights")        # measured 0.39
    assert lit < 0.45
    assert share_right("warm-light-cools-the-shadows") > lit + 0.08   # 0.54
    assert share_right("grey-the-shadows") > lit + 0.08
    coi = a.plan["centre_of_interest"]
    hh, ww = inf.shape
    fired = inf.firing["detail-at-centre"] > 0.5
    ys, xs = np.nonzero(fired)
    assert abs(xs.mean() / ww - coi["x"]) < 0.1 and abs(ys.mean() / hh - coi["y"]) < 0.15
    back = a.percepts["background"] > 0.5
    assert inf.firing["background-recedes"][back].mean() > 0.5 > inf.firing["background-recedes"][~back].mean()


def test_every_rule_source_names_a_section_of_the_painters_knowledge_and_every_fact_is_stated(kb):
    doc = (FIXTURES.parents[1] / "docs" / "painter-knowledge.md").read_text()
    sections = {}
    for part in doc.split("\n## ")[1:]:
        head, _, body = part.partition("\n")
        sections[head.split()[0]] = body
    for rule in kb.knowledge.rules:
        refs = re.findall(r"docs/painter-knowledge\.md ((?:§\d+(?:, )?)+)", rule.source or "")
        assert refs, f"{rule.id}: source {rule.source!r} names no section of docs/painter-knowledge.md"
        for ref in refs[0].split(", "):
            assert ref in sections, f"{rule.id}: {ref} is not a section of docs/painter-knowledge.md"
    for fact in kb.knowledge.facts.values():
        assert f"- {fact.text} (`{fact.id}`)" in sections[fact.section], fact.id
