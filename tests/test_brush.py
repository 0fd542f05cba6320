"""The brush obeys the knowledge: every annotation the renderer reads and every higher-level
parameter shows in the painting, measured on the picture (never on the annotation); the
renderer's choices are parameters; the SVG matches the PNG."""
from __future__ import annotations

import io
import json

import cv2
import numpy as np
import pytest
from skimage import data

import kbpaint
from kbpaint.cli.main import main
from kbpaint.engine.critique import critique, detail, sharpness
from kbpaint.engine.fuzzy.knowledge_base import shipped_knowledge, shipped_parameters
from kbpaint.renderer.brush import GROUND, PARAMETERS, Brush
from kbpaint.renderer.colours import to_lab as _lab
from kbpaint.renderer.model import StrokeList
from kbpaint.renderer.raster import render

from conftest import SHARED_PHOTOS, critique_checks, default_painting, default_strokes, shared_analysis
from hand_made import H, W, paint, scene

def test_every_renderer_choice_is_a_documented_bounded_parameter():
    kb = kbpaint.knowledge_base()
    params = kb.knowledge.parameters
    for name in (*PARAMETERS.values(), *GROUND):
        p = params[name]
        assert p.range and p.doc and p.unit, name
    assert set(PARAMETERS.values()) | set(GROUND) <= set(kb.parameters)
    b = Brush.from_parameters(kb.parameters)
    assert b.layers == round(kb.parameters["layers.count"]) and b.ground == tuple(kb.parameters[g] for g in GROUND)


def test_a_style_or_set_reaches_the_brush(tmp_path):
    low = Brush.from_parameters(kbpaint.knowledge_base(set={"layers.count": 2, "brush.segments": 3}).parameters)
    assert (low.layers, low.segments) == (2, 3)
    rgb, percepts = _noise()
    _, strokes = paint({"detail": 1.0}, rgb, percepts, parameters={"layers.count": 2})
    assert {s.layer for s in strokes.strokes if s.brush != "highlight"} == {0, 1}


def _noise():
    """A photo of grey texture everywhere: only the annotations decide where detail goes."""
    rng = np.random.default_rng(0)
    rgb = np.clip(0.5 + 0.25 * rng.standard_normal((H, W, 1)) * np.ones(3), 0, 1).astype(np.float32)
    return cv2.GaussianBlur(rgb, (0, 0), 2), scene()[1]


def test_detail_asks_for_finer_marks_in_the_painting():
    rgb, percepts = _noise()
    coarse, few = paint({"detail": 0.0}, rgb, percepts)
    fine, many = paint({"detail": 1.0}, rgb, percepts)
    assert detail(_lab(fine)[..., 0]).mean() > 1.3 * detail(_lab(coarse)[..., 0]).mean()
    finer = lambda strokes: sum(s.layer > 0 for s in strokes.strokes)  # noqa: E731
    assert finer(few) == 0 and finer(many) > 50


#: The shadow's own treatments, all off: its strokes painted as in the light.
LOUD_SHADOW = {"texture.shadow_loss": 0, "edges.shadow_melt": 0, "brush.shadow_dry": 1, "layers.shadow_cover": 0.5}


def test_the_figures_shadows_are_painted_quiet():
    """The same textured photo, detail asked for everywhere: laid as a shadow (percept
    tone_shadow 1) its strokes lose their bristle marks (texture.shadow_loss) and melt
    (edges.shadow_melt); the painting's fine detail falls with each, and with the shadow's
    treatments off it is as in the light. On the features to be drawn (percept feature) only
    the bristle marks go. Its strokes run less dry (brush.shadow_dry)."""
    rgb, percepts = _noise()
    d = lambda img, **p: detail(_lab(paint({"detail": 1.0}, rgb, img, parameters=p)[0])[..., 0]).mean()  # noqa: E731
    lit = d({**percepts, "tone_shadow": np.zeros((H, W), np.float32)})
    shadow = {**percepts, "tone_shadow": np.ones((H, W), np.float32)}
    plain = d(shadow, **LOUD_SHADOW)
    assert plain == pytest.approx(lit)
    for name, value in (("texture.shadow_loss", 1), ("edges.shadow_melt", 1)):
        assert d(shadow, **{**LOUD_SHADOW, name: value}) < 0.9 * plain, name
    calm = d(shadow)
    assert calm < 0.75 * plain
    drawn = d({**shadow, "feature": np.ones((H, W), np.float32)})  # the features keep their edges
    assert drawn > 1.05 * calm and drawn == pytest.approx(d(shadow, **{**LOUD_SHADOW, "texture.shadow_loss": 1}))
    background = {**shadow, "background": np.ones((H, W), np.float32)}  # a dark background recedes by its own rules
    assert d(background) == pytest.approx(d({**background, "tone_shadow": np.zeros((H, W), np.float32)}))
    # the strokes run brush.shadow_dry as dry in the shadow as in the light
    dry = lambda img, **p: max(s.dryness for s in paint(  # noqa: E731
        {"detail": 1.0, "lift_off": 1.0, "edge_hardness": 0.0}, rgb, img, parameters=p)[1].strokes)
    lit_dry = dry({**percepts, "tone_shadow": np.zeros((H, W), np.float32)})
    assert lit_dry > 0 and dry(shadow) == pytest.approx(shipped_parameters()["brush.shadow_dry"] * lit_dry, abs=1e-3)
    assert dry(shadow, **{"brush.shadow_dry": 0}) == 0 and dry(shadow, **{"brush.shadow_dry": 1}) == lit_dry


def _shadow_detail(analysis, seeds=range(3), **brush):
    """The critique's no-detail-in-shadow figure of the painting, the median of three seeds
    (one painting's figure moves by a tenth from seed to seed)."""
    return float(np.median([critique_checks(analysis, default_painting(analysis, seed, **brush).image, likeness=False)[
        "no-detail-in-shadow"].painting for seed in seeds]))


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
@pytest.mark.parametrize("name, treatment, off", [
    ("studio-official-portrait", "texture.shadow_loss", 0), ("studio-official-portrait", "edges.shadow_melt", 0),
    ("elderly-overcast-soft", "layers.shadow_cover", 0.5), ("elderly-overcast-soft", "texture.light_gain", 0)])
def test_each_of_the_shadows_treatments_quiets_the_painted_shadow(name, treatment, off):
    """On the elderly sitter's face (much of it in shadow) and the studio sitter's, the
    painting's detail in the shadow's planes against their light (:func:`_shadow_detail`)
    rises by a tenth when one of the shadow's treatments (or the texture in the light) is
    turned off, on the face where that treatment matters (measured: the bristle marks 1.26
    times and the melt 1.38 on the studio face; the cover 1.19 and the light's texture 1.44
    on the elderly face). The dry brush's broken ends are too faint on dark paint to move
    this figure (0.98 and 1.02 times); test_the_figures_shadows_are_painted_quiet shows them
    on the strokes."""
    a = shared_analysis(name)
    assert _shadow_detail(a, **{treatment: off}) > 1.1 * _shadow_detail(a)


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
@pytest.mark.parametrize("name", ["elderly-overcast-soft", "studio-official-portrait"])
def test_the_shadows_treatments_together_quiet_the_painted_shadow(name):
    """With all of them off, the default's figure is under 0.7 of what it is then (measured:
    0.62 of it on the elderly face and 0.44 on the studio face)."""
    a = shared_analysis(name)
    assert _shadow_detail(a) < 0.7 * _shadow_detail(a, seeds=[0], **LOUD_SHADOW, **{"texture.light_gain": 0})


def test_the_paints_texture_goes_in_the_light():
    """On lit skin (percepts skin and tone_light) a stroke's bristle marks show as if the
    detail were higher by texture.light_gain: the painting's fine detail rises with it."""
    rgb, percepts = _noise()
    lit = {**percepts, "skin": np.ones((H, W), np.float32), "tone_light": np.ones((H, W), np.float32)}
    d = lambda p: detail(_lab(paint({"detail": 0.3}, rgb, lit, parameters=p)[0])[..., 0]).mean()  # noqa: E731
    flat, textured = d({"texture.light_gain": 0}), d({"texture.light_gain": 2})
    assert textured > 1.1 * flat, (flat, textured)
    assert d({"texture.light_gain": 0}) == pytest.approx(
        detail(_lab(paint({"detail": 0.3}, rgb, percepts)[0])[..., 0]).mean())  # not on skin: as without


def _lengths(strokes):
    return np.array([np.linalg.norm(np.diff(s.nodes, axis=0), axis=1).sum() for s in strokes.strokes
                     if s.brush != "highlight" and s.layer == 0])


def test_stroke_length_and_opposing_strokes_show_in_the_marks():
    short = _lengths(paint({"stroke_length": 0.0})[1]).mean()
    long = _lengths(paint({"stroke_length": 1.0})[1]).mean()
    assert long > 2 * short
    img_along, s_along = paint({"stroke_length": 1.0, "opposing_strokes": 0.0})
    img_across, s_across = paint({"stroke_length": 1.0, "opposing_strokes": 1.0})

    def vertical_share(strokes):
        d = np.array([s.nodes[-1] - s.nodes[0] for s in strokes.strokes if s.layer == 0 and len(s.nodes) > 2])
        return np.mean(np.abs(d[:, 1]) > np.abs(d[:, 0]))

    assert vertical_share(s_along) < 0.2 and vertical_share(s_across) > 0.8  # the orientation field is horizontal


def test_brush_pull_back_sets_which_way_the_strokes_are_pulled():
    def rightwards(share):  # the orientation field is horizontal: a stroke runs left or right
        d = np.array([s.nodes[-1, 0] - s.nodes[0, 0] for s in paint({"stroke_length": 1.0, "opposing_strokes": 0.0},
                      parameters={"brush.pull_back": share})[1].strokes if s.layer == 0 and len(s.nodes) > 2])
        return np.mean(d > 0)

    assert rightwards(0.0) == 1.0 and rightwards(1.0) == 0.0 and 0.3 < rightwards(0.5) < 0.7


def test_found_edges_are_crisp_and_lost_edges_melt_at_equal_photo_contrast():
    rgb, percepts = scene((0.55, 0.45, 0.4), (0.7, 0.6, 0.55))
    found, _ = paint({"edge_hardness": 1.0, "stroke_length": 1.0}, rgb, percepts)
    lost, lost_strokes = paint({"edge_hardness": 0.0, "stroke_length": 1.0}, rgb, percepts)
    band = slice(W // 2 - 8, W // 2 + 8)
    crisp = sharpness(_lab(found)[..., 0])[:, band].max(axis=1).mean()
    melted = sharpness(_lab(lost)[..., 0])[:, band].max(axis=1).mean()
    assert crisp > 1.5 * melted
    crossing = [s for s in lost_strokes.strokes if (s.nodes[:, 0].min() * W < W // 2 - 4 < s.nodes[:, 0].max() * W)]
    assert crossing  # a lost edge is crossed by the strokes


def _dragged(pickup, *, patch=True, **paint):
    """A red stroke pulled from left to right, its second half over a blue patch, rendered
    without texture: its sRGB (0..255) where it starts, on the bare ground, and where it ends."""
    from kbpaint.renderer.model import Stroke

    marks = {**Brush.from_parameters(shipped_parameters()).marks(), **paint}
    blue = Stroke(0, 0, 0, "flat", np.array([[0.55, 0.5], [0.95, 0.5]]), np.array([0.3, 0.3]), np.ones(2),
                  (0.0, 0.0, 1.0), -1, 1.0)
    red = Stroke(1, 1, 1, "round", np.stack([np.linspace(0.1, 0.9, 9), np.full(9, 0.5)], axis=1), np.full(9, 0.08),
                 np.ones(9), (1.0, 0.0, 0.0), -1, 1.0, pickup=pickup)
    img = render(StrokeList(200, 200, (1.0, 1.0, 1.0), [blue, red] if patch else [red], paint=marks), 200,
                 texture=False)[..., :3].astype(int)
    return img[100, 24], img[100, 178], img


def test_a_wet_stroke_drags_the_paint_beneath_along_and_starts_in_its_own_colour():
    start, end, _ = _dragged(0.0)
    assert tuple(start) == tuple(end) == (255, 0, 0)           # no pickup: its own colour end to end
    start, end, _ = _dragged(0.8)
    assert tuple(start) == (255, 0, 0)                           # loaded, on bare ground: its own colour
    assert end[2] > 60 and end[0] < 220                          # by its end it carries the blue it was pulled over
    assert _dragged(0.4)[1][2] < end[2] < _dragged(1.0)[1][2]    # brush.pickup: how much
    assert _dragged(0.8, pickup_length=0.5)[1][2] > end[2]       # brush.pickup_length: how soon
    assert np.array_equal(_dragged(0.8, patch=False)[2], _dragged(0.0, patch=False)[2])  # bare ground gives nothing


def test_strokes_pick_up_the_wet_paint_on_lost_edges_not_on_found_ones():
    rgb, percepts = scene((0.55, 0.45, 0.4), (0.7, 0.6, 0.55))
    for hardness, least, most in ((1.0, 0.0, 0.0), (0.0, 0.75, 0.8)):  # brush.pickup 0.8 times the softness
        _, strokes = paint({"edge_hardness": hardness, "stroke_length": 1.0}, rgb, percepts)
        laid = [s.pickup for s in strokes.strokes if s.brush != "highlight" and s.layer < strokes.meta["layers"]]
        assert least <= min(laid) and max(laid) <= most
    _, strokes = paint({"edge_hardness": 0.0, "stroke_length": 1.0}, rgb, percepts, parameters={"brush.pickup": 0.0})
    assert {s.pickup for s in strokes.strokes} == {0.0}


def test_pressure_and_lift_off_show_as_width_and_dry_ends():
    """One sparse layer on a black ground: thin strokes that run dry let more of it show."""
    sparse = {"canvas.ground_red": 0.0, "canvas.ground_green": 0.0, "canvas.ground_blue": 0.0,
              "layers.count": 1, "layers.spacing": 2.5}
    lifting, _ = paint({"start_pressure": 0.0, "lift_off": 1.0, "edge_hardness": 0.0, "stroke_length": 1.0},
                       parameters=sparse)
    pressed, _ = paint({"start_pressure": 1.0, "lift_off": 0.0, "edge_hardness": 0.0, "stroke_length": 1.0},
                       parameters=sparse)
    assert _lab(pressed)[..., 0].mean() - _lab(lifting)[..., 0].mean() > 3


def test_a_small_change_to_the_knowledge_changes_the_painting_only_where_it_applies(astronaut):
    """Each candidate stroke's random draws are its own (renderer/tracing.py:draws), and so are
    its bristle streaks: a stroke left out or added changes no other stroke's chances. A
    slightly wetter shadow, a slightly stronger temperature shift or a slightly looser
    economy each move L* by more than 5 on at most 4% of the astronaut's painting
    (measured 3.2%, 0.09% and 0.31%)."""
    def lightness(p):
        return _lab(p.image[..., :3].astype(np.float32) / 255)[..., 0]

    base = lightness(default_painting(astronaut))
    for change in ({"edges.shadow_melt": 0.6}, {"colour.temperature_shift": 9.5}, {"layers.economy": 9}):
        moved = np.abs(lightness(kbpaint.paint(astronaut, set=change)) - base) > 5
        assert 0 < moved.mean() < 0.04, (change, moved.mean())


def test_wet_into_wet_softens_the_seams_between_the_strokes_on_the_skin(astronaut):
    """The share of the skin (away from the features) where the painting steps by more than
    6 ΔE over 0.4% of the long side: on seeds 0 and 1, 0.292 and 0.283 dry, 0.276 and 0.269
    at brush.pickup 0.4, 0.264 and 0.253 at 0.8 (the photo's 0.341)."""
    p = astronaut.percepts
    calm = cv2.erode(((p["skin"] > 0.5) & (p["feature"] < 0.5)).astype(np.uint8), np.ones((9, 9), np.uint8)) > 0
    dry, wet = (_seams(default_painting(astronaut, **{"brush.pickup": v}).image, calm) for v in (0.0, 0.8))
    assert wet < dry - 0.02


def _seams(image, where) -> float:
    """The share of ``where`` at which the painting steps by more than 6 ΔE over 0.4% of the
    long side: the hard seams between strokes."""
    lab = _lab(cv2.GaussianBlur(image[..., :3].astype(np.float32) / 255, (0, 0), 0.7))
    k = max(1, round(0.004 * max(lab.shape[:2])))
    step = np.max([np.linalg.norm(lab - np.roll(lab, shift, axis), axis=2) for shift, axis in ((k, 0), (k, 1))], axis=0)
    return float((step[where] > 6).mean())


def test_impasto_and_canvas_show_as_relief_and_can_be_turned_off(astronaut):
    flat = default_painting(astronaut, **{"texture.impasto": 0, "texture.canvas": 0}).image[..., :3] / 255
    relief = default_painting(astronaut, **{"texture.impasto": 1, "texture.canvas": 0}).image[..., :3] / 255
    assert np.abs(relief - flat).mean() > 0.002
    assert detail(_lab(relief.astype(np.float32))[..., 0]).mean() > 1.05 * detail(_lab(flat.astype(np.float32))[..., 0]).mean()
    sparse = {"layers.count": 1, "layers.spacing": 2, "texture.impasto": 0}  # bare ground between the strokes
    bare = default_painting(astronaut, **sparse, **{"texture.canvas": 0}).image[..., :3] / 255
    woven = default_painting(astronaut, **sparse, **{"texture.canvas": 1}).image[..., :3] / 255
    assert np.abs(woven - bare).mean() > 0.002


def test_highlights_are_painted_where_the_annotation_peaks():
    spot = np.zeros((H, W), np.float32)
    spot[40, 40] = spot[120, 100] = 1.0
    with_, _ = paint({"highlight": spot}, parameters={"highlights.size": 0.04})
    without, _ = paint({"highlight": 0.0}, parameters={"highlights.size": 0.04})
    assert _lab(with_)[36:45, 36:45, 0].max() > _lab(without)[36:45, 36:45, 0].max() + 3


def test_a_highlight_is_centred_on_its_peak_pixel():
    """Pixel (x, y) covers [x, x + 1) x [y, y + 1) of the canvas: the touch laid on a peak
    of the highlight annotation is centred at (x + 0.5, y + 0.5), not on the pixel's corner,
    and its light is spread evenly over the pixels either side."""
    spot = np.zeros((H, W), np.float32)
    spot[40, 60] = 1.0
    image, strokes = paint({"highlight": spot}, parameters={"highlights.size": 0.03, "texture.impasto": 0,
                                                           "texture.canvas": 0})
    touch, = [s for s in strokes.strokes if s.brush == "highlight"]
    assert np.allclose(touch.nodes.mean(axis=0) * max(H, W), (60.5, 40.5), atol=1e-3)
    light = _lab(image)[..., 0] - _lab(paint({"highlight": 0.0})[0])[..., 0]
    assert light[40, 60] > 3 and abs(light[40, 58] - light[40, 62]) < 1 and abs(light[38, 60] - light[42, 60]) < 1


def test_a_glint_is_one_touch_not_a_cluster_of_dots():
    """Peaks of the highlight annotation within ``highlights.spacing`` of a stronger one are
    left to it: the painting is lighter at the strongest and not at its neighbours."""
    spot = np.zeros((H, W), np.float32)
    for (y, x), v in {(40, 40): 1.0, (40, 56): 0.9, (56, 40): 0.8, (56, 56): 0.7, (120, 100): 0.9, (120, 30): 0.8}.items():
        spot[y, x] = v
    params = {"highlights.size": 0.03, "highlights.spacing": 0.15}
    apart, strokes = paint({"highlight": spot}, parameters=params)
    every, all_strokes = paint({"highlight": spot}, parameters={**params, "highlights.spacing": 0})
    none, _ = paint({"highlight": 0.0}, parameters=params)
    count = lambda s: sum(x.brush == "highlight" for x in s.strokes)  # noqa: E731
    assert count(strokes) == 3 and count(all_strokes) == 6
    light = lambda im, y, x: _lab(im)[y - 3:y + 4, x - 3:x + 4, 0].max()  # noqa: E731
    assert light(apart, 40, 40) > light(none, 40, 40) + 3
    assert light(apart, 56, 56) < light(none, 56, 56) + 1 < light(every, 56, 56)


@pytest.fixture(scope="module")
def astronaut():
    return kbpaint.analyze(data.astronaut())


def _light_shadow_difference(analysis, image):
    p = analysis.percepts
    fig = p["background"] < 0.5
    L = _lab(image[..., :3].astype(np.float32) / 255)[..., 0]
    return L[fig & (p["tone_light"] > 0.5)].mean() - L[fig & (p["tone_shadow"] > 0.5)].mean()


def test_drama_changes_the_light_shadow_difference_by_15_lstar(astronaut):
    low = _light_shadow_difference(astronaut, kbpaint.paint(astronaut, set={"drama": -1}).image)
    high = _light_shadow_difference(astronaut, kbpaint.paint(astronaut, set={"drama": 1}).image)
    assert high - low >= 15


def test_looseness_and_finish_show_in_the_painting(astronaut):
    loose = kbpaint.paint(astronaut, set={"looseness": 1})
    tight = kbpaint.paint(astronaut, set={"looseness": -1})
    fig = astronaut.percepts["background"] < 0.5
    d = lambda p: detail(_lab(p.image[..., :3].astype(np.float32) / 255)[..., 0])[fig].mean()  # noqa: E731
    assert d(tight) > 1.1 * d(loose) and len(tight.strokes.strokes) > len(loose.strokes.strokes)
    rough = kbpaint.paint(astronaut, set={"finish": -1})
    finished = kbpaint.paint(astronaut, set={"finish": 1})
    assert d(finished) > d(rough)


def test_a_melted_stroke_stays_a_mark_of_paint(astronaut):
    """However many reasons a stroke off the skin has to melt, its outline is melted at most
    edges.most_melt half-widths: the receding background keeps the marks of its strokes
    (finer local contrast than with the melting unbounded) and still recedes."""
    unbounded = default_painting(astronaut, **{"edges.most_melt": 2})
    bounded = default_painting(astronaut)
    skin = astronaut.percepts["skin"] > 0.5
    h, w = skin.shape

    def off_skin(painting):
        return [s.softness for s in painting.strokes.strokes
                if not skin[min(h - 1, int(s.nodes[0][1] * max(h, w))), min(w - 1, int(s.nodes[0][0] * max(h, w)))]]
    assert max(off_skin(unbounded)) > 1
    assert max(off_skin(bounded)) <= shipped_parameters()["edges.most_melt"] + 1e-3
    bg = astronaut.percepts["background"] > 0.5
    d = {k: detail(_lab(p.image[..., :3].astype(np.float32) / 255)[..., 0]) for k, p in
         (("unbounded", unbounded), ("bounded", bounded))}
    assert d["bounded"][bg].mean() > 1.2 * d["unbounded"][bg].mean()
    assert d["bounded"][bg].mean() < 0.5 * d["bounded"][~bg].mean()


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
@pytest.mark.parametrize("name", ["side-lit-shadowed-cheek", "elderly-overcast-soft"])
def test_found_edges_are_crisper_than_lost_ones_at_equal_photo_contrast(name):
    """The painting's contrast across the photo's edges (L* range in 5 px) where edge_hardness
    is in its top third against its bottom third, among edges of one photo contrast (15..35 L*)."""
    a = shared_analysis(name)
    p = default_painting(a)
    k = np.ones((5, 5), np.uint8)
    span = lambda L: cv2.dilate(L, k) - cv2.erode(L, k)  # noqa: E731
    photo, painting = span(_lab(a.rgb)[..., 0]), span(_lab(p.image[..., :3].astype(np.float32) / 255)[..., 0])
    hardness = p.annotations.values["edge_hardness"]
    edges = (photo > 15) & (photo < 35)
    lo, hi = np.quantile(hardness[edges], [1 / 3, 2 / 3])
    found, lost = edges & (hardness >= hi), edges & (hardness <= lo)
    assert abs(photo[found].mean() / photo[lost].mean() - 1) < 0.1  # equal photo contrast
    assert painting[found].mean() > 1.2 * painting[lost].mean()


def test_svg_rendered_by_resvg_matches_the_png(tmp_path):
    resvg = pytest.importorskip("resvg_py", reason="resvg-py (the test extra) renders the SVG")
    from PIL import Image

    # the SVG carries the strokes in their own colours, not the relief nor the wet paint they drag along
    flat = ["--set", "texture.impasto=0", "--set", "texture.canvas=0", "--set", "brush.pickup=0"]
    assert main(["paint", "--demo", "-o", str(tmp_path / "p.png"), "--svg", str(tmp_path / "p.svg"), *flat]) == 0
    svg = np.asarray(Image.open(io.BytesIO(bytes(resvg.svg_to_bytes(svg_path=str(tmp_path / "p.svg"))))).convert("RGB"))
    png = np.asarray(Image.open(tmp_path / "p.png").convert("RGB"))
    assert svg.shape == png.shape
    assert np.abs(svg.astype(float) - png.astype(float)).mean() < 3


def test_every_paint_option_once(tmp_path, capsys):
    out = lambda n: str(tmp_path / n)  # noqa: E731
    assert main(["paint", "--demo", "-o", out("g.png"), "--ground", "#203040", "--size", "256", "--seed", "3",
                 "--no-planes", "--strokes", out("g.json"), "--svg", out("g.svg"), "--xml", out("g.xml"),
                 "--timelapse", out("g.gif"), "--workers", "1", "--style", "alla-prima",
                 "--set", "looseness=0.5", "--long-side", "256", "--coi", "eyes", "--faces", "opencv"]) == 0
    doc = json.loads((tmp_path / "g.json").read_text())
    assert doc["canvas"]["ground"] == pytest.approx([0x20 / 255, 0x30 / 255, 0x40 / 255], abs=1e-4)
    assert doc["meta"]["style"] == "alla-prima" and doc["meta"]["seed"] == 3
    assert cv2.imread(out("g.png")).shape[:2] == (256, 256)
    for f in ("g.svg", "g.xml", "g.gif"):
        assert (tmp_path / f).stat().st_size > 0
    with pytest.raises(SystemExit) as exc:
        main(["paint", "--demo", "-o", out("x.png"), "--ground", "teal"])
    assert exc.value.code == 2 and "expected a colour as #rrggbb" in capsys.readouterr().err


def test_the_stroke_list_has_a_schema_and_every_output_obeys_it(tmp_path, capsys):
    jsonschema = pytest.importorskip("jsonschema")
    assert main(["strokes", "schema"]) == 0
    schema = json.loads(capsys.readouterr().out)
    assert "sRGB" in schema["description"]
    _, strokes = paint()
    jsonschema.Draft202012Validator(schema).validate(json.loads(strokes.to_json()))
    doc = json.loads(strokes.to_json())
    doc["strokes"][3]["colour"] = [0.1, 2.0, 0.3]
    with pytest.raises(kbpaint.KbpaintError, match=r"at \$\.strokes\[3\]\.colour: 2 lies outside \[0, 1\]"):
        StrokeList.from_json(json.dumps(doc))
    assert (shipped_knowledge() / "brush.yaml").is_file()


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_dark_marks_on_lit_skin_are_restored_to_the_sitters_light():
    """On the studio sitter, with the shadows painted as the light is (their strokes crisp,
    LOUD_SHADOW), the layers leave 0.1-0.4% of the lit skin > 15 L* darker than the photo
    (at the brush's scale; seeds 0-2); the drawing brush restores it. By default it is
    restored too."""
    a = shared_analysis("studio-official-portrait")

    def checks(**values):
        image = default_painting(a, **values).image[..., :3].astype(np.float32) / 255
        return {c.checks: c for c in critique(a.rgb, image, a.percepts, a.plan, likeness=False)}

    crisp = {**LOUD_SHADOW, "texture.shadow_loss": 1}
    restored, left = checks(**crisp), checks(**crisp, **{"features.restore_light": 100})
    darker = "respect for the sitter"
    assert restored[darker].painting <= 0.0005 < 0.001 <= left[darker].painting
    assert restored["skin tone kept"].painting <= left["skin tone kept"].painting + 0.1
    assert checks()[darker].painting <= 0.002


def test_a_rule_that_finds_the_far_edges_shows_in_the_painting(astronaut, tmp_path):
    """The issue's experiment: ``soft-away-from-centre`` made to conclude ``hard``. The painting's
    contrast across the photo's edges far from the centre of interest (L* range in 5 px,
    among edges of 15..35 L* in the photo) must rise by a fifth."""
    overlay = tmp_path / "hard.yaml"
    overlay.write_text("disable: [soft-away-from-centre]\nblocks:\n  - name: hard_far\n    rules:\n"
                       "      - id: hard-away-from-centre\n        if: coi_distance is far\n"
                       "        then: edge_hardness is hard\n        weight: 0.8\n")
    k = np.ones((5, 5), np.uint8)
    span = lambda L: cv2.dilate(L, k) - cv2.erode(L, k)  # noqa: E731
    photo = span(_lab(astronaut.rgb)[..., 0])
    far = (astronaut.percepts["coi_distance"] > 0.6) & (photo > 15) & (photo < 35)

    def contrast(p):
        return span(_lab(p.image[..., :3].astype(np.float32) / 255)[..., 0])[far].mean()

    soft, hard = default_painting(astronaut), kbpaint.paint(astronaut, extend=[overlay])
    assert hard.annotations.values["edge_hardness"][far].mean() > soft.annotations.values["edge_hardness"][far].mean() + 0.15
    assert contrast(hard) > 1.2 * contrast(soft)


def _near_photo(analysis, painting, mask, channels=slice(0, 3)):
    """Mean CIELAB difference (or of ``channels``) between painting and photo in ``mask``, both seen at 1.5 px."""
    blur = lambda x: cv2.GaussianBlur(_lab(x), (0, 0), 1.5)[..., channels]  # noqa: E731
    d = blur(painting.image[..., :3].astype(np.float32) / 255) - blur(analysis.rgb)
    return float(np.linalg.norm(d.reshape(*d.shape[:2], -1), axis=2)[mask].mean())


def test_features_are_drawn_where_the_feature_percept_and_detail_ask(astronaut):
    """Drawn features keep the photo's own modelling: inside the features the painting comes
    nearer the photo (its lids, irises, nostrils, the line of the lips); away from them
    nothing changes."""
    drawn = default_painting(astronaut, **{"features.restore_light": 100})  # the features alone, no light restored
    left = default_painting(astronaut, **{"features.draw": 0})
    f = astronaut.percepts["feature"]
    inside, far = f > 0.5, cv2.dilate((f > 0.01).astype(np.uint8), np.ones((25, 25), np.uint8)) == 0
    assert inside.mean() > 0.005  # the astronaut's eyes, brows, nose and mouth
    # measured 6.3 -> 5.3 (seed 0; 5.5 -> 5.0 on seed 1)
    assert _near_photo(astronaut, drawn, inside) < _near_photo(astronaut, left, inside) - 0.5
    on, off = (p.image[..., :3].astype(np.int16) for p in (drawn, left))
    assert np.abs(on - off)[far].max() == 0
    last = max(s.layer for s in drawn.strokes.strokes)
    finest = lambda p: sum(s.layer == last and s.brush == "round" for s in p.strokes.strokes)  # noqa: E731
    assert finest(drawn) - finest(left) > 50  # the features' own strokes, beside the hair's strands


def test_drawn_features_keep_the_photos_gradations_inside_their_steps(astronaut):
    """value_plan.drawn_gradation: on the features the painting follows the photo's modelling
    within each of the nine steps (the painting's departure from the snapped value,
    correlated with the photo's; measured 0.06 -> 0.12 over seeds 0 and 1, and higher on
    each of seeds 0-3), not one flat
    value per step."""
    from skimage import color

    f = astronaut.percepts["feature"] >= 0.5
    snapped = kbpaint.annotate(astronaut, set={"value_plan.drawn_gradation": 0}).values["painted_value"] * 100
    within = (kbpaint.annotate(astronaut).values["painted_value"] * 100 - snapped)[f]

    def follows(gradation):
        return np.mean([np.corrcoef(within, (cv2.GaussianBlur(color.rgb2lab(kbpaint.paint(
            astronaut, set={"value_plan.drawn_gradation": gradation}, seed=seed).image[..., :3] / 255.0)[..., 0],
            (0, 0), 1.0) - snapped)[f])[0, 1] for seed in (0, 1)])
    assert np.abs(within).max() > 5  # the photo has modelling inside the steps there
    assert follows(1) > follows(0) + 0.05


def _one_mark(brush, **paint):
    """A single black horizontal stroke (radius 20 px on a 200 px canvas, its end node at x 120),
    as rendered without texture: the ink's darkness, 0..1."""
    from kbpaint.renderer.model import Stroke

    marks = {**Brush.from_parameters(shipped_parameters()).marks(), **paint}
    s = Stroke(0, 0, 0, brush, np.array([[0.3, 0.5], [0.6, 0.5]]), np.array([0.2, 0.2]), np.array([1.0, 1.0]),
               (0.0, 0.0, 0.0), -1, 1.0)
    img = render(StrokeList(200, 200, (1.0, 1.0, 1.0), [s], paint=marks), 200, texture=False)
    return 1 - img[..., 0].astype(np.float32) / 255


def test_flat_filbert_and_round_brushes_leave_their_own_ends():
    corner, tip = (int(100 - 0.85 * 20), int(120 + 0.85 * 20)), (100, int(120 + 0.55 * 20))  # (y, x)
    short_flat, filbert, round_ = _one_mark("flat", flat_end=0.3), _one_mark("filbert"), _one_mark("round")
    assert short_flat[tip] < 0.1 and filbert[tip] > 0.9 and round_[tip] > 0.9  # brush.flat_end: how far it reaches
    long_flat = _one_mark("flat", flat_end=0.95)
    assert long_flat[corner] > 0.9 and round_[corner] < 0.1              # a flat's corners are kept, a round cap's not
    assert _one_mark("filbert", filbert_end=0.3)[tip] < 0.1              # brush.filbert_end sets how far the oval reaches
    for mark in (short_flat, filbert, round_):
        assert mark[100, 110] > 0.9 and mark[100, 60] > 0.9                # the body between the nodes is the same


def test_the_layers_use_flat_then_filbert_then_round_brushes(astronaut):
    kinds = {}
    for s in default_strokes(astronaut).strokes:
        kinds.setdefault(s.layer, set()).add(s.brush)
    assert kinds[0] == {"flat"} and kinds[2] == {"filbert"} and "round" in kinds[4]


def test_the_ground_does_not_show_through_holes_in_the_paint(astronaut):
    """A broad brush narrowed to a small mass (an eye, a highlight) leaves holes; the finer
    layers fill them (layers.cover). Measured on a pure green ground: the share of pixels
    still more than half ground, 0.0004% against 0.12% without (seeds 1 and 2: 0.004%
    against 0.36%, 0.0008% against 0.19%)."""
    def bare(**values):
        green = {"canvas.ground_red": 0, "canvas.ground_green": 1, "canvas.ground_blue": 0}
        rgb = kbpaint.paint(astronaut, set={**green, **values}).image[..., :3].astype(int)
        return float(np.mean(rgb[..., 1] - np.maximum(rgb[..., 0], rgb[..., 2]) > 128))

    assert bare() <= 0.0001 < 0.0008 <= bare(**{"layers.cover": 0, "layers.shadow_cover": 0})


def _dark_thirds(analysis, image):
    """The median L* (seen at 4 px) of the figure's darkest and lightest thirds of its dark
    group (the squinted value below the plan's first threshold): in the photo, painted."""
    def lightness(rgb):
        return cv2.GaussianBlur(_lab(np.asarray(rgb[..., :3], np.float32))[..., 0], (0, 0), 4)

    photo, painted = lightness(analysis.rgb), lightness(image[..., :3].astype(np.float32) / 255)
    dark = ((analysis.percepts["squinted_value"] < analysis.plan["value_plan"]["thresholds"][0])
            & (analysis.percepts["background"] < 0.5))
    deep, upper = (dark & (photo < np.percentile(photo[dark], 33)), dark & (photo > np.percentile(photo[dark], 67)))
    return {k: (float(np.median(photo[m])), float(np.median(painted[m]))) for k, m in (("deep", deep), ("upper", upper))}


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_the_dark_steps_a_broad_brush_would_average_are_kept_apart():
    """On the frontal-flat sitter a broad brush's blur mixes his black beard (photo L* 7)
    with the shadowed skin around it into the dark group's upper step; the dark steps lie
    closer together than the finer layers' repaint criterion, which would not restore them.
    A stroke's value is the step nearest to the painted value at its level's squint, which
    keeps the beard's edge, and the finer layers lay in a step the brush sees nearer the
    photo (layers.step_cut_in): the figure's darkest third of its darks is painted L* 7.9-8.0
    on seeds 0 and 1 (photo 7.1; with the value of the brush's blur and no laying in,
    11.4-12.0), 13.4-13.5 below its lightest third (photo 14.6; averaged, 11.0-11.8)."""
    a = shared_analysis("frontal-flat-daylight-busy-background")
    for seed in (0, 1):
        thirds = _dark_thirds(a, default_painting(a, seed).image)
        assert thirds["deep"][1] - thirds["deep"][0] < 2, thirds
        assert thirds["upper"][1] - thirds["deep"][1] > 12.5, thirds


def test_a_plane_beside_darks_is_painted_in_its_own_value_not_in_the_blur_of_both():
    """A stroke takes the step of its level mass nearest to the painted value at the level's
    squint (edge-keeping), not the value its brush's blur sees: on a light plane (L* 79, a
    step of the plan) beside a dark band (hair) and dotted with small darks (an eye, a
    freckle), the first, broad layer's strokes starting on the plane are painted in the
    plane's step. The blur of the plane with the darks near it chooses the band's lower
    step (65) for the strokes within a brush of them: dabs of the wrong value on the plane,
    the mosaic of a lit cheek."""
    steps = [0.078, 0.147, 0.216, 0.342, 0.438, 0.534, 0.652, 0.791, 0.930]  # the astronaut's value plan
    value = np.full((H, W), 0.791, np.float32)
    value[:, :36] = 0.078
    spots = ((50, 90), (80, 120), (110, 70), (130, 130))
    for y, x in spots:
        value[y - 2:y + 3, x - 2:x + 3] = 0.078
    rgb, percepts = scene()
    _, strokes = paint({"painted_value": value}, rgb, percepts,
                       meta={"value_plan": {"cuts": [0.2943, 0.582], "steps": steps}})
    starts = {s.id: np.clip(s.nodes[0] * W, 0, W - 1) for s in strokes.strokes if s.layer == 0}
    on = [s for s in strokes.strokes if s.id in starts and value[int(starts[s.id][1]), int(starts[s.id][0])] > 0.5]
    near = [s for s in on if starts[s.id][0] < 48
            or any(abs(starts[s.id][0] - x) < 10 and abs(starts[s.id][1] - y) < 10 for y, x in spots)]
    lightness = [float(_lab(np.array([[s.colour]], np.float32))[0, 0, 0]) for s in on]
    assert len(near) >= 5 and len(on) >= 20, (len(near), len(on))
    assert all(abs(v - 79.1) < 2 for v in lightness), sorted(lightness)


def test_a_finer_layer_does_not_lay_the_same_stroke_twice(astronaut):
    """layers.economy: fewer strokes on the face's planes, over seeds 0-2 (measured 522 -> 519,
    602 -> 498 and 505 -> 361 per 10,000 px²)."""
    from kbpaint.renderer.stats import stroke_stats

    assert shipped_parameters()["layers.economy"] == 8
    every, economic = ([stroke_stats(default_strokes(astronaut, seed, **values), astronaut.percepts)[-1]
                        for seed in (0, 1, 2)] for values in ({"layers.economy": 0}, {}))
    assert sum(r["plane_density"] for r in economic) < 0.92 * sum(r["plane_density"] for r in every)
    assert sum(r["strokes"] for r in economic) < 0.92 * sum(r["strokes"] for r in every)


def test_the_planes_away_from_the_centre_of_interest_are_left_simplified(astronaut):
    """layers.repaint_spare: where less detail is asked, a finer layer lets the planes laid
    before stand further from the photo. Over seeds 0 and 1 the finer layers (1-4) lay 0.94
    times as many strokes on the face's planes (measured 349 -> 334 and 385 -> 354 per
    10,000 px²), the painting has 0.97 times as many strokes, and the skin's seams do not
    multiply (the share of hard steps 0.275 -> 0.264 and 0.248 -> 0.253)."""
    from kbpaint.renderer.stats import stroke_stats

    calm = cv2.erode(((astronaut.percepts["skin"] > 0.5) & (astronaut.percepts["feature"] < 0.5)).astype(np.uint8),
                     np.ones((9, 9), np.uint8)) > 0

    def figures(**spare):
        out = []
        for seed in (0, 1):
            p = default_painting(astronaut, seed, **spare)
            rows = stroke_stats(p.strokes, astronaut.percepts)
            out.append((sum(r["plane_density"] for r in rows[1:5]), rows[-1]["strokes"], _seams(p.image, calm)))
        return np.sum(out, axis=0)

    assert shipped_parameters()["layers.repaint_spare"] > 0
    every, spared = figures(**{"layers.repaint_spare": 0.0}), figures()
    assert spared[0] < 0.96 * every[0] and spared[1] < 0.985 * every[1], (every, spared)
    assert spared[2] <= every[2] + 0.01, (every, spared)


def test_each_level_paints_inside_the_masses_of_its_own_squint(astronaut):
    """The level loop paints inside the gross masses recomputed at each level's squint
    (planner.level_masses_at): the first layer's broad strokes stay inside its own masses
    (measured on the astronaut: 4.0% cross one) where they would cross the photo's finer gross
    map often (30%); the finer layers' strokes cross their own masses at most 7% of the time.
    A dab at a mass's edge turns back rather than cross it (13% of the first layer's strokes
    crossed one when every dab ran forwards, 78 of its 340 dabs)."""
    from kbpaint.renderer.planner import level_masses
    from kbpaint.renderer.stats import stroke_stats

    p = default_painting(astronaut)
    levels = level_masses(p.annotations)
    own = stroke_stats(p.strokes, astronaut.percepts, levels)[:len(levels)]
    photo = stroke_stats(p.strokes, astronaut.percepts)
    assert len(levels) == p.strokes.meta["layers"] and all(r["crossing"] <= 0.12 for r in own), own
    assert own[0]["crossing"] < 0.07 and photo[0]["crossing"] > 4 * own[0]["crossing"]
    # each level's masses are seen at its own squint, the finer the more of them, down to perception's fine size
    edges = [np.count_nonzero(np.diff(m.astype(int), axis=1)) for m in levels]
    assert edges[0] < edges[1] < edges[2] == edges[-1]
