"""The stroke renderer: a deterministic stroke list, its exports, and the paint / render commands."""
from __future__ import annotations

import hashlib
import json
import xml.etree.ElementTree as ET

import cv2
import numpy as np
import pytest
from skimage import data

from kbpaint.cli.main import main
from kbpaint.engine import KbpaintError
from kbpaint.renderer.model import StrokeList
from kbpaint.engine.annotations import Annotations
from kbpaint.renderer.planner import plan_strokes as plan
from kbpaint.renderer.raster import render


def _fields(h=240, w=320):  # big enough that no brush hits the 1.5 px floor
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float32)
    stripes = 0.3 * ((xx // 3 + yy // 3) % 2)  # fine texture everywhere: only 'detail' decides
    rgb = np.dstack([xx / w, yy / h, 0.3 + stripes]).astype(np.float32)
    percepts = {"orientation": np.zeros((h, w), np.float32), "edge_strength": np.zeros((h, w), np.float32),
                "background": (xx > 0.8 * w).astype(np.float32)}
    ann = {"detail": (1 - xx / w).astype(np.float32), "stroke_length": np.full((h, w), 0.8, np.float32)}
    return rgb, percepts, ann


def plan_strokes(rgb, percepts, values, **kw):
    """The planner on annotations made by hand: the rest of the contract at its defaults."""
    return plan(Annotations.of(rgb, values, percepts), **kw)


def _melted():
    """:func:`_fields` on skin, edges lost and the background receding (few fine strokes): the
    first layer's bodies melted enough at 800 px to be drawn by renderer.melt's kernel."""
    rgb, p, a = _fields()
    soft = {**a, "detail": 0.6 * a["detail"], "edge_hardness": np.zeros_like(a["detail"]),
            "background_treatment": np.ones_like(a["detail"])}
    return Annotations.of(rgb, soft, {**p, "skin": np.ones_like(a["detail"])})


def test_same_seed_same_strokes_other_seed_other_strokes():
    annotations = _melted()
    one, two = plan(annotations, seed=3), plan(annotations, seed=3)
    assert one.to_json() == two.to_json()
    assert plan(annotations, seed=4).to_json() != one.to_json()


def test_coarse_to_fine_and_detail_where_asked():
    rgb, p, a = _fields()
    s = plan_strokes(rgb, p, a, seed=0)
    layers = [st.layer for st in s.strokes]
    assert layers == sorted(layers) and layers[0] == 0  # large brushes first
    fine = [st for st in s.strokes if st.layer >= 2]
    assert fine and np.mean([st.nodes[0, 0] for st in fine]) < 0.45  # fine strokes where detail is high (left)
    widths = {st.layer: st.widths.max() for st in s.strokes}
    assert all(widths[k] > widths[k + 1] for k in sorted(widths)[:-1])


def test_strokes_follow_the_orientation():
    rgb, p, a = _fields()
    p["orientation"][:] = np.pi / 2  # vertical structure
    rgb[:] = 0.5  # one colour: nothing stops a stroke
    s = plan_strokes(rgb, p, {"stroke_length": np.ones((240, 320), np.float32),
                              "opposing_strokes": np.zeros((240, 320), np.float32)}, seed=0)
    d = np.array([st.nodes[-1] - st.nodes[0] for st in s.strokes if len(st.nodes) > 2])
    assert np.mean(np.abs(d[:, 1]) > 3 * np.abs(d[:, 0])) > 0.9


def test_json_round_trip_renders_the_same_pixels():
    s = plan(_melted(), seed=1)
    back = StrokeList.from_json(s.to_json())
    assert back.to_json() == s.to_json()
    assert np.array_equal(render(s, 200), render(back, 200))
    big = render(back, 400)
    assert big.shape == (300, 400, 4)  # 240x320 canvas at 400 px long side


def test_strokes_drawn_while_they_are_planned_give_the_same_pixels(monkeypatch):
    """:func:`_melted`: the kernel draws too, in the forked process as here."""
    from kbpaint.renderer import melt, pipelined
    from kbpaint.renderer.geometry import marks
    from kbpaint.renderer.raster import _path

    annotations = _melted()
    strokes, image = pipelined.plan_and_render(annotations, 800, seed=1)
    assert strokes.to_json() == plan(annotations, seed=1).to_json()
    assert sum(melt.worth_it(_path((m := marks(s, 800, strokes.paint)).body), m.blur) for s in strokes.strokes) > 100
    assert np.array_equal(image, render(strokes, 800))           # drawn in a forked process
    monkeypatch.setattr(pipelined, "can_fork", lambda: False)
    assert np.array_equal(pipelined.plan_and_render(annotations, 800, seed=1)[1], image)  # drawn here


def test_a_failing_drawing_process_is_reported():
    from kbpaint.renderer.pipelined import PipelinedRaster

    raster = PipelinedRaster(plan(_melted()), 200)
    raster.add(["not a stroke"])
    with pytest.raises(RuntimeError, match="drawing process failed: AttributeError"):
        raster.image()


def test_bad_stroke_lists_are_clear_errors():
    with pytest.raises(KbpaintError, match="not valid JSON"):
        StrokeList.from_json("{not json")
    with pytest.raises(KbpaintError, match="not a kbpaint stroke list"):
        StrokeList.from_json(json.dumps({"format": "other"}))
    with pytest.raises(KbpaintError, match="version 99"):
        StrokeList.from_json(json.dumps({"format": "kbpaint-strokes", "version": 99}))


def test_paint_and_render_commands(tmp_path):
    src = tmp_path / "a.png"
    cv2.imwrite(str(src), cv2.resize(data.astronaut(), (256, 256))[:, :, ::-1])
    out, strokes, svg = tmp_path / "p.png", tmp_path / "s.json", tmp_path / "s.svg"
    args = ["paint", str(src), "-o", str(out), "--strokes", str(strokes), "--svg", str(svg), "--seed", "5"]
    assert main(args) == 0
    first = hashlib.sha256(out.read_bytes()).hexdigest()
    first_strokes = strokes.read_bytes()
    assert main(args) == 0  # byte-identical on a second run
    assert hashlib.sha256(out.read_bytes()).hexdigest() == first and strokes.read_bytes() == first_strokes
    doc = json.loads(first_strokes)
    assert doc["format"] == "kbpaint-strokes" and doc["strokes"]
    assert any(s["rules"] for s in doc["strokes"])  # strokes name the rules that drove them
    root = ET.fromstring(svg.read_text())
    ns = "{http://www.w3.org/2000/svg}"
    groups = [g for g in root.iter(ns + "g") if g.get("id", "").startswith("s")]
    assert root.tag.endswith("svg") and len(groups) == len(doc["strokes"])  # a group per stroke: body and streaks
    again = tmp_path / "again.png"
    assert main(["render", str(strokes), "-o", str(again)]) == 0
    assert hashlib.sha256(again.read_bytes()).hexdigest() == first  # the stroke list reproduces the painting
    assert main(["render", str(strokes), "-o", str(tmp_path / "big.png"), "--size", "600"]) == 0
    assert cv2.imread(str(tmp_path / "big.png")).shape == (600, 600, 3)
    assert main(["render", str(tmp_path / "missing.json"), "-o", str(again)]) == 2
    assert main(["paint", str(src), "-o", str(tmp_path / "p.jpg")]) == 2


def test_timelapse_and_xml(tmp_path):
    from PIL import Image

    from kbpaint.renderer.timelapse import write_timelapse
    from kbpaint.renderer.xml_export import to_xml

    s = plan(_melted(), seed=2)
    assert write_timelapse(s, tmp_path / "t.gif", long_side=120, count=6) == 6
    gif = Image.open(tmp_path / "t.gif")
    assert gif.n_frames == 6
    first = np.asarray(gif.convert("RGB")).astype(int)
    gif.seek(5)
    last = np.asarray(gif.convert("RGB")).astype(int)
    assert np.abs(last - first).mean() > 1  # the painting grows
    assert write_timelapse(s, tmp_path / "frames", long_side=120, count=4) == 4
    assert sorted(f.name for f in (tmp_path / "frames").iterdir())[-1] == "frame-003.png"
    root = ET.fromstring(to_xml(s))
    assert len(root.findall("stroke")) == len(s.strokes)
    assert len(root.find("stroke").findall("node")) == len(s.strokes[0].nodes)


def test_palette_colours_keep_the_value_and_pull_the_hue():
    from kbpaint.renderer.colours import palette_colours

    choices = np.array([[50.0, 40.0, 10.0], [52.0, -20.0, -20.0], [90.0, 0.0, 0.0]], np.float32)
    lab = np.array([[55.0, 30.0, 20.0], [50.0, 0.0, 0.0], [88.0, -20.0, -20.0]])
    out, k = palette_colours(lab, choices, 0.5, 15, 25)
    w = 0.5 * np.exp(-(np.hypot(10, 10) / 25) ** 2)
    assert k[0] == 0 and out[0, 0] == 55.0 and np.allclose(out[0, 1:], [30 + 10 * w, 20 - 10 * w])  # value first
    assert k[2] == 2  # the blue is nearer in hue, but only the light colour is near in value
    for row in range(3):  # each stroke's colour is its own: the same alone as among others
        alone, kk = palette_colours(lab[row:row + 1], choices, 0.5, 15, 25)
        assert kk[0] == k[row] and np.array_equal(alone[0], out[row])
    far, _ = palette_colours(np.array([[50.0, 0.0, 0.0]]), np.array([[50.0, 60.0, -40.0]], np.float32), 0.5, 15, 25)
    assert np.abs(far[0, 1:]).max() < 0.1  # a grey is barely pulled towards a far-off purple
    out, k = palette_colours(lab, np.zeros((0, 3), np.float32), 0.5, 15, 25)
    assert list(k) == [-1] * 3 and np.array_equal(out, lab.astype(np.float32))


def test_gamut_colours_grey_a_colour_outside_srgb_and_keep_its_value():
    from kbpaint.renderer.colours import gamut_colours, to_lab

    # a dark vivid orange, a flesh tone, a deep violet, white, black
    lab = np.array([[30.0, 45.0, 60.0], [60.0, 10.0, 20.0], [20.0, 70.0, -90.0], [100, 0, 0], [0, 0, 0]], np.float32)
    rgb = gamut_colours(lab)
    assert np.array_equal(rgb[1], cv2.cvtColor(lab[1].reshape(1, 1, 3), cv2.COLOR_Lab2RGB).ravel())  # in sRGB: as it is
    assert rgb.min() >= 0 and rgb.max() <= 1
    back = to_lab(rgb.reshape(-1, 1, 3)).reshape(-1, 3)
    assert np.abs(back[:, 0] - lab[:, 0]).max() < 0.5  # the value kept (clipping the channels moves the violet's 2.4)
    chroma = np.hypot(back[:, 1], back[:, 2])
    assert chroma[0] < np.hypot(45, 60) - 5 and chroma[2] < np.hypot(70, 90) - 5  # greyed to fit
    assert chroma[0] > 20 and chroma[2] > 20  # no more than it takes: still an orange, still a violet
    assert all(np.array_equal(gamut_colours(lab[i:i + 1])[0], rgb[i]) for i in range(len(lab)))  # one at a time, the same
    assert gamut_colours(lab[:0]).shape == (0, 3)


@pytest.mark.parametrize("fade", [False, True])
def test_a_melted_body_drawn_by_the_kernel_looks_as_skias_blur(fade):
    """renderer.melt draws a large melted body itself (Skia's blur fills its whole bounds
    through its general pipeline, slowly): the same body drawn both ways, on a ground, in a
    plain colour or fading out along it, and partly off the canvas, differs by at most a few
    levels of 255 and by a fraction of one on average (measured: 6 and 0.50); inside the
    body by the rounding of the gradient's colours (Skia's are 8-bit), far outside it not at
    all."""
    from types import SimpleNamespace

    import skia

    from kbpaint.renderer import melt
    from kbpaint.renderer.geometry import Shape
    from kbpaint.renderer.raster import _draw, _path, _surface

    strokes = StrokeList(400, 300, (0.9, 0.85, 0.8), [])
    path = _path(Shape("MLLL", np.array([(-40.0, 60.0), (300.0, 120.0), (320.0, 190.0), (-40.0, 140.0)])))
    colour, sigma = (0.2, 0.45, 0.7), 12.0

    marks = SimpleNamespace(blur=sigma, streaks=[], opacity=0.9, colour=colour,  # what _draw reads of a stroke's marks
                            fade=((-40.0, 100.0), (320.0, 150.0), 0.2, 0.4) if fade else None)
    assert melt.worth_it(path, sigma)
    images = []
    for pixels_given in (False, True):
        surface, pixels = _surface(strokes, 400)
        _draw(surface.getCanvas(), marks, (path, []), None, pixels if pixels_given else None)
        images.append(surface.makeImageSnapshot().toarray(colorType=skia.kRGBA_8888_ColorType).astype(int))
    skia_drawn, kernel_drawn = images
    d = np.abs(skia_drawn - kernel_drawn)[..., :3].max(axis=2)
    assert d.max() <= 8 and d.mean() < 0.8, (d.max(), d.mean())
    assert np.abs(kernel_drawn - skia_drawn)[120:130, 100:110].max() <= 2  # inside
    assert (kernel_drawn[250:, :, :3] == np.round(np.array(strokes.ground) * 255)).all()  # far below it: the ground
    changed = (np.abs(kernel_drawn - skia_drawn)[..., :3].max(axis=2) > 0)
    assert changed.mean() > 0  # drawn by the kernel, not by Skia


def test_marks_made_together_are_each_strokes_own_and_read_into_skia_as_drawn_verb_by_verb():
    """The marks of a batch (grouped by node count and brush) are those of each stroke alone,
    and a shape read from Skia's serial form is the path its verbs would build one by one."""
    import skia

    from kbpaint.renderer.geometry import marks, marks_all
    from kbpaint.renderer.raster import CONIC, _path

    strokes = plan_strokes(*_fields(), seed=3)
    assert len({len(s.nodes) for s in strokes.strokes}) >= 3 and len({s.brush for s in strokes.strokes}) >= 2
    together = marks_all(strokes.strokes, 700, strokes.paint)
    assert sum(bool(m.streaks) for m in together[::7]) > 20
    for s, m in zip(strokes.strokes[::7], together[::7]):
        alone = marks(s, 700, strokes.paint)
        assert alone.body.verbs == m.body.verbs and np.array_equal(alone.body.points, m.body.points)
        assert [(a.verbs, a.points.tolist(), *rest) for a, *rest in alone.streaks] == \
               [(a.verbs, a.points.tolist(), *rest) for a, *rest in m.streaks]
        for shape in [m.body, *(st[0] for st in m.streaks)]:
            built, pts = skia.Path(), iter(shape.points.tolist())
            for v in shape.verbs:
                if v == "M":
                    built.moveTo(*next(pts))
                elif v == "L":
                    built.lineTo(*next(pts))
                elif v == "Q":
                    built.quadTo(*next(pts), *next(pts))
                else:
                    built.conicTo(*next(pts), *next(pts), CONIC)
            assert _path(shape) == built, shape.verbs
