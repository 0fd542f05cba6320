"""Face semantics: facial planes, the light direction, the face backends against hand-drawn
masks, and the hard cases (no face, several faces, profile, glasses, hat, greyscale)."""
from __future__ import annotations

import numpy as np
import pytest
from skimage import data

from kbpaint.cli.main import main
from kbpaint.engine.perception import face_mesh, planes
from kbpaint.engine.perception.analysis import Options, analyze
from kbpaint.engine.perception.face import Face
from kbpaint.engine.perception.photo import Photo, read_photo
from kbpaint.renderer.tracing import along_planes

from conftest import FIXTURES, SHARED_PHOTOS, default_painting, shared_analysis
from face_masks import hand_map, measure, specs

needs_photos = pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
needs_mesh = pytest.mark.skipif(not face_mesh.available(), reason="mediapipe is not installed (pip install 'kbpaint[mesh]')")

FACE = Face((100, 80, 120, 140), [(135.0, 135.0), (185.0, 135.0)])
SHAPE = (360, 320)


def test_head_model_planes_face_where_a_head_does():
    p = planes.from_head_model(SHAPE, FACE)
    n = p.normals
    assert p.weight[150, 160] == 1 and p.weight[5, 5] == 0
    assert n[175, 112, 0] < -0.4 and n[175, 208, 0] > 0.4      # the cheeks' side planes turn away left and right
    assert n[90, 160, 1] < -0.3                                  # the top of the forehead turns up
    assert n[165, 150, 0] < -0.2 < 0.2 < n[165, 170, 0]          # the sides of the nose
    pc = planes.percepts(p, np.array([0.0, 0.0, 1.0]))
    assert pc["down_facing"][248:262, 150:170].mean() > 0.5      # under the chin
    assert pc["down_facing"][130:160, 120:200].mean() < 0.2
    assert pc["plane_turn"][150:180, 150:170].mean() > pc["plane_turn"][170:200, 110:130].mean()


def test_plane_strokes_run_down_the_side_planes_and_across_the_forehead():
    pc = planes.percepts(planes.from_head_model(SHAPE, FACE), np.array([0.0, 0.0, 1.0]))
    o = pc["plane_orientation"]
    assert abs(abs(o[175, 108]) - np.pi / 2) < 0.4               # side plane: vertical strokes
    assert abs(o[95, 160]) < 0.3                                  # forehead: horizontal strokes
    assert abs(o[140, 160]) < 0.3 or pc["face_plane"][140, 160] == 1


@pytest.mark.parametrize("light", [(-0.6, -0.3, 0.74), (0.7, 0.0, 0.71), (0.0, -0.5, 0.87)])
def test_the_light_direction_is_recovered_from_shading(light):
    p = planes.from_head_model(SHAPE, FACE)
    l_true = np.array(light) / np.linalg.norm(light)
    value = 0.2 + 0.6 * np.clip(p.normals @ l_true, 0, None)
    l, fit = planes.light_direction(value.astype(np.float32), p, np.ones(SHAPE, bool))
    assert np.degrees(np.arccos(np.clip(l @ l_true, -1, 1))) < 15 and fit > 0.8


def test_strokes_follow_the_planes_on_the_face_and_the_structure_elsewhere():
    structure = np.zeros((2, 2), np.float32)
    plane = np.full((2, 2), np.pi / 2 - 0.01, np.float32)
    w = np.array([[1, 0], [0.5, 0]], np.float32)
    got = along_planes(structure, plane, w)
    assert abs(abs(got[0, 0]) - np.pi / 2) < 0.02 and got[0, 1] == 0 and got[1, 1] == 0


def test_no_face_falls_back_and_says_so(capsys):
    rng = np.random.default_rng(0)
    noise = Photo(rng.uniform(0, 1, (200, 200, 3)).astype(np.float32), "noise", 8, False, False, False)
    a = analyze(noise, options=Options(faces="opencv"))
    assert not a.faces and a.plan["face"]["planes"] == "none" and a.percepts["face_plane"].max() == 0
    assert any("no face found" in n for n in a.notes)


def test_explain_says_when_no_face_was_found(tmp_path, capsys):
    from PIL import Image

    path = tmp_path / "noise.png"
    Image.fromarray((np.random.default_rng(0).uniform(0, 1, (160, 160, 3)) * 255).astype(np.uint8)).save(path)
    assert main(["infer", str(path), "--faces", "opencv", "--explain"]) == 0
    out = capsys.readouterr().out
    assert "faces (opencv): 0 found; no facial planes" in out and "note: no face found" in out


def _two_faces(tmp_path):
    from PIL import Image

    img = data.astronaut()[:300, 100:400]
    pair = np.concatenate([img, np.array(Image.fromarray(img).resize((200, 300)))[:, :, :]], axis=1)
    path = tmp_path / "two.png"
    Image.fromarray(pair).save(path)
    return path


def test_several_faces_largest_first_and_face_n_chooses(tmp_path, capsys):
    path = _two_faces(tmp_path)
    photo = read_photo(path)
    first = analyze(photo, options=Options(faces="opencv"))
    assert len(first.faces) == 2 and first.faces[0].box[2] > first.faces[1].box[2]
    assert any("2 faces found" in n for n in first.notes)
    second = analyze(photo, options=Options(faces="opencv", face_index=1))
    assert second.plan["centre_of_interest"]["x"] > 0.6 > first.plan["centre_of_interest"]["x"]
    assert main(["analyze", str(path), "--faces", "opencv", "--face", "5", "-o", str(tmp_path / "out")]) == 2
    assert "only 2 face(s) found" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_an_unavailable_mesh_backend_is_a_clear_error(capsys):
    if face_mesh.available():
        pytest.skip("mediapipe is installed here")
    assert main(["infer", "--demo", "--faces", "mesh", "--explain"]) == 2
    assert "pip install 'kbpaint[mesh]'" in capsys.readouterr().err


# -- the shared photos: hand-drawn masks, and the hard cases ----------------------------------

#: Least IoU (skin, hair, background) and most eye error (% of the inter-ocular distance) per
#: photo and backend; measured values in docs/faces.md, these leave a margin of about 0.05.
EXPECT = {
    ("elderly-overcast-soft.jpg", "opencv"): (0.85, 0.25, 0.7, None),
    ("high-key-fair-skin.jpg", "opencv"): (0.74, 0.42, 0.58, 11),
    ("side-lit-shadowed-cheek.jpg", "opencv"): (0.66, 0.5, 0.7, 8),
    ("warm-key-light-dark-background.jpg", "opencv"): (0.77, 0.11, None, 20),
    ("profile-hat-directional-daylight.jpg", "opencv"): (0.65, 0.52, 0.75, None),
    ("studio-official-portrait.jpg", "opencv"): (0.8, 0.4, 0.52, None),
    ("frontal-flat-daylight-busy-background.jpg", "opencv"): (0.69, 0.42, 0.77, None),
    ("elderly-overcast-soft.jpg", "mesh"): (0.81, 0.3, 0.87, 8),
    ("high-key-fair-skin.jpg", "mesh"): (0.75, 0.46, 0.79, 10),
    ("side-lit-shadowed-cheek.jpg", "mesh"): (0.65, 0.6, 0.83, 8),
    ("warm-key-light-dark-background.jpg", "mesh"): (0.76, 0.49, 0.29, 25),
    ("profile-hat-directional-daylight.jpg", "mesh"): (0.65, 0.54, 0.88, None),
    ("studio-official-portrait.jpg", "mesh"): (0.73, 0.45, 0.84, 8),
    ("frontal-flat-daylight-busy-background.jpg", "mesh"): (0.65, 0.31, 0.86, 10),
}


def _check(spec, backend):
    a = analyze(read_photo(SHARED_PHOTOS / spec["photo"]), options=Options(faces=backend))
    m = measure(spec, a.percepts["object"].round().astype(np.uint8), a.faces[0].eyes if a.faces else [])
    skin, hair, ground, eye = EXPECT[(spec["photo"], backend)]
    assert m["skin"] >= skin and m["hair"] >= hair, m
    if ground is not None:
        assert m["background"] >= ground, m
    if eye is not None:
        assert m["eye_error"] is not None and m["eye_error"] <= eye, m


@needs_photos
@pytest.mark.parametrize("spec", specs(), ids=lambda s: s["photo"])
def test_opencv_object_map_against_hand_drawn_masks(spec):
    _check(spec, "opencv")


@needs_photos
@needs_mesh
@pytest.mark.parametrize("spec", specs(), ids=lambda s: s["photo"])
def test_mesh_object_map_against_hand_drawn_masks(spec):
    _check(spec, "mesh")


def test_the_figures_holes_are_filled_with_the_class_around_them():
    """Ground that reaches neither the frame's top nor its sides is the figure's, of the class
    nearest it (skin beside an eye); ground open to a side is left the ground's."""
    from kbpaint.engine.perception.objects import BACKGROUND, CLOTHES, EYES, SKIN, _holes_filled

    om = np.full((60, 80), BACKGROUND, np.uint8)
    om[10:, 10:70] = CLOTHES
    om[20:30, 20:30] = BACKGROUND    # a hole in the shirt
    om[40:, 35:45] = BACKGROUND      # a print cut by the bottom edge
    om[15:25, 55:] = BACKGROUND      # a bay open to the right side
    om[10:20, 40:50] = SKIN
    om[12:16, 43:47] = EYES
    om[16:19, 43:47] = BACKGROUND    # ground under an eye, in the skin
    filled = _holes_filled(om)
    assert (filled[20:30, 20:30] == CLOTHES).all() and (filled[40:, 35:45] == CLOTHES).all()
    assert (filled[15:25, 72:] == BACKGROUND).all() and (filled[:10] == BACKGROUND).all()
    assert (filled[16:19, 43:47] == SKIN).all()
    assert (filled[om != BACKGROUND] == om[om != BACKGROUND]).all()


@needs_photos
def test_a_shirts_print_as_light_as_the_wall_is_the_figures():
    """The greyscale sitter's shirt print is as white as the wall behind him: GrabCut gives it
    to the ground, but it lies between the shirt and the frame's bottom edge, so it is clothes
    (and painted with the shirt, not receding with the wall)."""
    from kbpaint.engine.perception.objects import BACKGROUND, CLOTHES

    a = analyze(read_photo(SHARED_PHOTOS / "grayscale-black-and-white.jpg"), options=Options(faces="opencv"))
    h, w = a.percepts["object"].shape
    print_ = np.round(a.percepts["object"][int(0.88 * h):, int(0.5 * w):int(0.7 * w)])
    assert (print_ == BACKGROUND).mean() < 0.01 and (print_ == CLOTHES).mean() > 0.9


@needs_photos
def test_the_skin_beside_the_face_box_is_painted_in_its_own_value():
    """OpenCV's skin model takes the face's darker, redder sides beside its box for skin, not
    hair: on the studio sitter's hand-marked skin there (inside the box's ellipse grown by a
    third, outside the ellipse itself, below the box's top) the painting's L* lies a median
    0.3 from the photo's and 9.7% of it is painted more than 10 L* darker (the medians of
    seeds 0-2, measured; each seed -0.7/0.3/0.7 and 13.1/8.4/9.7%; the painted value itself
    9.4%; read as hair, -3.8 and 17.5%: painted into the dark ground)."""
    import kbpaint
    from skimage.color import rgb2lab

    from face_masks import hand_map
    from kbpaint.engine.perception.objects import _face_ellipse

    spec = next(s for s in specs() if s["photo"] == "studio-official-portrait.jpg")
    a = analyze(read_photo(SHARED_PHOTOS / spec["photo"]), options=Options(faces="opencv"))
    h, w = a.rgb.shape[:2]
    face = a.faces[0]
    ring = ((hand_map(spec, (h, w)) == 1) & _face_ellipse((h, w), face, 1.35) & ~_face_ellipse((h, w), face)
            & (np.arange(h) > face.box[1])[:, None])
    ann = kbpaint.annotate(a)
    photo = rgb2lab(a.rgb)[..., 0][ring]
    d = [rgb2lab(kbpaint.render(ann, seed=seed).image[..., :3].astype(np.float32) / 255)[..., 0][ring] - photo
         for seed in range(3)]
    median, darker = np.median([np.median(e) for e in d]), np.median([(e < -10).mean() for e in d])
    assert ring.sum() > 10000 and median > -2 and darker < 0.12, (median, darker)


@needs_photos
def test_the_shadowed_neck_and_chest_are_painted_as_skin_in_shadow():
    """Below the chin the skin in shadow is skin (objects.SHADOWED_MATCH), not the clothes it
    borders: on the side-lit sitter's hand-marked neck and chest below the chin, darker than
    L* 50, 0.5% of the default painting (both seen at a 3 px blur; under 0.1% with the mesh
    backend) is more than 10 L* darker than the photo (measured; read as her white shirt,
    4.3% and 3.5%: a dark brown stain across her chest)."""
    import cv2

    from face_masks import hand_map
    from kbpaint.engine.perception.objects import _chin

    spec = next(s for s in specs() if s["photo"] == "side-lit-shadowed-cheek.jpg")
    a = shared_analysis("side-lit-shadowed-cheek")
    h, w = a.rgb.shape[:2]
    seen = lambda rgb: cv2.cvtColor(cv2.GaussianBlur(rgb, (0, 0), 3), cv2.COLOR_RGB2Lab)[..., 0]  # noqa: E731
    photo = seen(a.rgb.astype(np.float32))
    chest = (hand_map(spec, (h, w)) == 1) & (np.arange(h) >= _chin(a.faces[0]))[:, None] & (photo < 50)
    d = (seen(default_painting(a).image[..., :3].astype(np.float32) / 255) - photo)[chest]
    assert chest.sum() > 20000 and (d < -10).mean() < 0.02, (chest.sum(), (d < -10).mean())


@needs_photos
def test_profile_with_a_hat_gets_a_face_and_planes():
    a = analyze(read_photo(SHARED_PHOTOS / "profile-hat-directional-daylight.jpg"), options=Options(faces="opencv"))
    assert a.faces and a.plan["face"]["planes"] == "head model"
    assert a.percepts["face_plane"].mean() > 0.01


@needs_photos
@pytest.mark.parametrize("name", ["grayscale-black-and-white", "profile-hat-directional-daylight"])
def test_a_profiles_head_model_lies_on_its_face(name):
    """Where the cascades find the face only in profile (the hat's true profile; the greyscale
    sitter's head leaning and looking down), the head model's face lies on the face drawn by
    hand (tests/fixtures/face_outlines.yaml), not over the hat's brim or the chest: IoU 0.69
    and 0.66, a 0.29 and 0.06 share of it off the face (0.30 and 0.49 IoU, 0.70 and 0.49 off
    it, with a frontal face's proportions)."""
    import yaml

    poly = yaml.safe_load((FIXTURES / "face_outlines.yaml").read_text())[f"{name}.jpg"]
    a = analyze(read_photo(SHARED_PHOTOS / f"{name}.jpg"), options=Options(faces="opencv"))
    assert a.faces and a.faces[0].profile and a.plan["face"]["planes"] == "head model"
    model, hand = a.percepts["face_plane"] > 0.5, hand_map({"skin": [poly]}, a.rgb.shape[:2]) == 1
    iou, off = (model & hand).sum() / (model | hand).sum(), (model & ~hand).sum() / model.sum()
    assert iou >= 0.6 and off <= 0.35, (iou, off)


@needs_photos
def test_glasses_do_not_hide_the_eyes():
    a = analyze(read_photo(SHARED_PHOTOS / "frontal-glasses-even-light.jpg"), options=Options(faces="opencv"))
    x, y, w, h = a.faces[0].box
    assert len(a.faces[0].eyes) >= 1
    assert all(x <= ex <= x + w and y <= ey <= y + h / 2 + h / 8 for ex, ey in a.faces[0].eyes)


@needs_photos
@pytest.mark.parametrize("name", ["smiling-outdoor-daylight", "side-lit-shadowed-cheek", "warm-key-light-dark-background"])
def test_each_eye_is_found_once(name):
    """The eyes: one in each half of the face box (with OpenCV, objects._eyes). The smiling
    sitter's left eye is found twice by the eyeglasses cascade; taken as her two eyes, her
    right eye went undrawn."""
    a = shared_analysis(name)
    x, y, w, h = a.faces[0].box
    (lx, ly), (rx, ry) = a.faces[0].eyes
    assert lx < x + w / 2 <= rx and rx - lx > 0.25 * w and abs(ry - ly) < 0.15 * w


@needs_photos
def test_greyscale_photo_is_painted_neutral_and_says_what_it_found():
    """The greyscale sitter looks down with his head leaning: the cascades find his face
    only on the photo turned upright (a profile, -30 degrees), and the head model takes that lean."""
    a = analyze(read_photo(SHARED_PHOTOS / "grayscale-black-and-white.jpg"), options=Options(faces="opencv"))
    assert a.plan["colour"]["light_temperature"] == "neutral"
    assert a.plan["face"]["found"] == len(a.faces) == 1 and a.faces[0].roll != 0
    assert a.plan["face"]["planes"] == "head model" and a.percepts["face_plane"].mean() > 0.01


@pytest.mark.parametrize("turn", [-25.0, 35.0])
def test_a_leaning_head_is_found_on_the_photo_turned_upright(turn):
    """The astronaut turned by 25 or 35 degrees: the cascades, trained on upright faces,
    find her only on the photo turned back (objects.ROLLS); the face is where hers went,
    its eyes in its box, its lean the other way from the turn."""
    import cv2

    from kbpaint.engine.perception.objects import find_faces

    rgb8 = data.astronaut()
    (x, y, w, h), = [f.box for f in find_faces(rgb8)]
    turned = cv2.getRotationMatrix2D((rgb8.shape[1] / 2, rgb8.shape[0] / 2), turn, 1.0)
    centre = turned @ (x + w / 2, y + h / 2, 1.0)
    faces = find_faces(cv2.warpAffine(rgb8, turned, rgb8.shape[1::-1], borderMode=cv2.BORDER_REPLICATE))
    assert len(faces) == 1 and np.sign(faces[0].roll) == -np.sign(turn)
    fx, fy, fw, fh = faces[0].box
    assert np.hypot(fx + fw / 2 - centre[0], fy + fh / 2 - centre[1]) < 0.1 * w and 0.8 < fw / w < 1.25
    assert len(faces[0].eyes) == 2 and all(fx <= ex <= fx + fw and fy <= ey <= fy + fh for ex, ey in faces[0].eyes)


@needs_mesh
@needs_photos
def test_likeness_is_measured_by_the_face_mesh_on_the_painting():
    import cv2

    from kbpaint.engine.critique import critique

    photo = read_photo(SHARED_PHOTOS / "smiling-outdoor-daylight.jpg").rgb
    s = 640 / max(photo.shape[:2])
    photo = np.clip(cv2.resize(photo, None, fx=s, fy=s, interpolation=cv2.INTER_AREA), 0, 1)
    rgb8 = np.round(photo * 255).astype(np.uint8)
    same = face_mesh.likeness(rgb8, rgb8)
    assert same["painting_face"] and same["median_error"] < 0.005
    shifted = face_mesh.likeness(rgb8, np.roll(rgb8, round(0.1 * same["inter_ocular"]), axis=1))
    assert 0.07 < shifted["median_error"] < 0.13           # a tenth of the eyes' distance to the side
    blank = face_mesh.likeness(rgb8, np.full_like(rgb8, 128))
    assert blank["photo_face"] and not blank["painting_face"] and "median_error" not in blank
    # the mesh's own spread: the photo moved by a pixel, the move taken back (measured 0.3-0.6%)
    assert same["photo_spread"] == blank["photo_spread"] < 0.01
    a = analyze(Photo(photo, "smiling", 8, False, False, False), options=Options(long_side=640, faces="mesh"))
    checks = {c.name: c for c in critique(a.rgb, a.rgb, a.percepts, a.plan)}
    found = checks["the face mesh finds the painting's face (1) as it finds the photo's"]
    near = checks["feature landmarks' median distance from the photo's / inter-ocular distance"]
    assert found.ok and near.ok and near.photo < 0.01 and near.target == "<= 0.02"


@needs_mesh
@needs_photos
def test_a_face_lost_by_a_one_pixel_move_gives_no_spread(monkeypatch):
    import cv2

    photo = read_photo(SHARED_PHOTOS / "smiling-outdoor-daylight.jpg").rgb
    s = 320 / max(photo.shape[:2])
    rgb8 = np.round(np.clip(cv2.resize(photo, None, fx=s, fy=s, interpolation=cv2.INTER_AREA), 0, 1) * 255).astype(np.uint8)
    monkeypatch.setattr(face_mesh, "moved", lambda rgb, dx, dy: np.full_like(rgb, 128))
    found = face_mesh.likeness(rgb8, rgb8)
    assert found["painting_face"] and found["photo_spread"] is None and found["median_error"] == 0


@needs_mesh
@needs_photos
def test_the_likeness_check_says_where_the_mesh_cannot_measure_two_percent():
    """On the greyscale portrait (a small face in a dark, grainy print) the mesh moves its
    landmarks by 2.5-5.8% of the inter-ocular distance when the photo is moved by one
    pixel, more than the 2% the knowledge asks of the painting: the check's photo column
    shows that spread and its target says so."""
    from kbpaint.engine.critique import critique

    a = analyze(read_photo(SHARED_PHOTOS / "grayscale-black-and-white.jpg"), options=Options(faces="mesh"))
    near = {c.name: c for c in critique(a.rgb, a.rgb, a.percepts, a.plan)}[
        "feature landmarks' median distance from the photo's / inter-ocular distance"]
    assert near.photo > 0.02 and near.painting < 0.005, near
    assert near.target == "<= 0.02 (the mesh's own spread here is larger)"


@needs_mesh
@needs_photos
def test_drawn_features_bring_the_paintings_landmarks_nearer_the_photos():
    """The face mesh run on the high-key painting finds the features nearer the photo's when
    they are drawn: the median of five seeds, each painted with and without the drawing
    (the same layers beneath; measured 3.34% -> 2.29% of the inter-ocular distance, nearer
    on every seed; on the frontal-flat sitter 2.57% -> 1.80%). On the warm-key face the
    gain is within the mesh's noise (2.76% -> 2.67%), and on the half-shadowed side-lit face
    the drawing does not bring them nearer (docs/critique.md)."""
    import kbpaint

    a = analyze(read_photo(SHARED_PHOTOS / "high-key-fair-skin.jpg"), options=Options(faces="mesh"))
    photo8 = np.round(np.clip(a.rgb, 0, 1) * 255).astype(np.uint8)
    error = {draw: float(np.median([face_mesh.likeness(photo8, np.ascontiguousarray(
        kbpaint.paint(a, set={"features.draw": draw}, seed=seed).image[..., :3]))["median_error"]
        for seed in range(5)])) for draw in (0, 1)}
    assert error[1] < 0.9 * error[0] and error[1] < 0.03, error


@needs_mesh
@needs_photos
def test_keeping_the_skin_out_of_a_dark_mass_brings_the_landmarks_nearer():
    """value_plan.skin_shadow_reach: on the half-shadowed side-lit face the dark ground
    dominates; massed into it like any value within 0.1, the shadowed cheek and jaw are
    painted in the ground's value and the mesh finds the jaw and the shadowed eye farther
    off. Kept (0, the default): the median of seeds 0-11 2.75% -> 2.58% of the inter-ocular
    distance, nearer on 7 of the 12 seeds (the dark steps laid in again, layers.step_cut_in,
    restore much of what the massing took)."""
    import kbpaint

    a = analyze(read_photo(SHARED_PHOTOS / "side-lit-shadowed-cheek.jpg"), options=Options(faces="mesh"))
    photo8 = np.round(np.clip(a.rgb, 0, 1) * 255).astype(np.uint8)
    error = {reach: float(np.median([face_mesh.likeness(photo8, np.ascontiguousarray(kbpaint.paint(
        a, set={"value_plan.skin_reach": 0.1, "value_plan.skin_shadow_reach": reach}, seed=seed).image[..., :3]))[
        "median_error"] for seed in range(12)])) for reach in (0, 0.1)}
    assert error[0] < 0.97 * error[0.1] and error[0] < 0.03, error


#: The most the mesh's feature landmarks on each shared portrait's painting (seed 0) may lie
#: from the photo's, as a share of the inter-ocular distance. The knowledge asks 2%; these are
#: the figures measured with the embedded defaults (frontal-flat 1.06%, frontal-glasses
#: 1.01%, warm-key 1.98%, high-key 2.04%, smiling 1.99%, elderly 2.46%, side-lit 2.26%,
#: studio 2.59%), each with a margin of a fifth of a point or more. One painting's figure
#: moves by a few tenths with any change to the strokes (docs/critique.md): judge a change
#: on the mean over the photos and seeds (benchmarks/likeness.py), then move these.
LIKENESS = {"frontal-flat-daylight-busy-background": 0.013, "frontal-glasses-even-light": 0.013,
            "warm-key-light-dark-background": 0.022, "high-key-fair-skin": 0.023, "smiling-outdoor-daylight": 0.022,
            "elderly-overcast-soft": 0.027, "side-lit-shadowed-cheek": 0.025, "studio-official-portrait": 0.028}


@needs_mesh
@needs_photos
@pytest.mark.parametrize("name", sorted(LIKENESS))
def test_the_mesh_finds_the_sitter_on_the_painting_near_the_photos_landmarks(name):
    """Likeness, portrait by portrait: the face mesh finds the painting's face where it finds
    the photo's, its brows, eyes, nose, lips and jaw line within :data:`LIKENESS` of the
    photo's (the median over the landmarks)."""
    import kbpaint

    a = analyze(read_photo(SHARED_PHOTOS / f"{name}.jpg"), options=Options(faces="mesh"))
    photo8 = np.round(np.clip(a.rgb, 0, 1) * 255).astype(np.uint8)
    found = face_mesh.likeness(photo8, np.ascontiguousarray(kbpaint.paint(a, seed=0).image[..., :3]))
    assert found["painting_face"] and found["median_error"] < LIKENESS[name], found
