"""Perception: reading photos, the painter's maps and percepts, on synthetic images,
scikit-image's astronaut and the shared photos (skipped when ../shared is absent)."""
from __future__ import annotations

import io

import cv2
import numpy as np
import pytest
from PIL import Image, ImageOps
from skimage import data

from kbpaint.cli.main import main
from kbpaint.engine import KbpaintError
from kbpaint.engine.perception import coi, objects, tone
from kbpaint.engine.perception.analysis import PERCEPTS, analyze
from kbpaint.engine.perception.photo import Photo, clipped_share, fuse_bracket, photo_from_array, read_photo
from kbpaint.engine.perception.plan import read_plan, write_plan

from conftest import SHARED_PHOTOS

needs_photos = pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")


@pytest.fixture(scope="module")
def astronaut():
    rgb = data.astronaut().astype(np.float32) / 255
    return analyze(Photo(rgb, "astronaut", 8, False, False, False))


@pytest.mark.parametrize("orientation", range(1, 9))
def test_exif_orientation_as_pil(orientation, tmp_path):
    a = (np.random.default_rng(0).random((20, 30, 3)) * 255).astype(np.uint8)
    im = Image.fromarray(a)
    exif = im.getexif()
    exif[0x0112] = orientation
    path = tmp_path / "o.png"
    im.save(path, exif=exif.tobytes())
    ref = np.asarray(ImageOps.exif_transpose(Image.open(path)))
    assert np.array_equal(np.round(read_photo(path).rgb * 255).astype(np.uint8), ref)


def test_sixteen_bit_grey_and_alpha(tmp_path):
    ramp = np.tile(np.linspace(0, 65535, 64).astype(np.uint16), (8, 1))
    cv2.imwrite(str(tmp_path / "g16.png"), ramp)
    p = read_photo(tmp_path / "g16.png")
    assert p.bit_depth == 16 and p.greyscale and p.rgb.shape == (8, 64, 3)
    assert np.allclose(p.rgb[0, :, 0], ramp[0] / 65535, atol=1e-7)  # all 16 bits kept
    rgba = np.zeros((4, 4, 4), np.uint8)
    rgba[..., 0] = 255
    rgba[:2, :, 3] = 255  # top half opaque red, bottom half transparent
    Image.fromarray(rgba, "RGBA").save(tmp_path / "a.png")
    q = read_photo(tmp_path / "a.png")
    assert q.had_alpha and q.rgb[0, 0].tolist() == [1, 0, 0] and q.rgb[3, 0].tolist() == [1, 1, 1]


def _swapped_profile() -> bytes:
    """LittleCMS's sRGB profile with its red and blue primaries exchanged (and named
    'BGRs'): a file's red channel is then the sRGB blue, and its blue the red."""
    import struct

    from PIL import ImageCms

    icc = bytearray(ImageCms.ImageCmsProfile(ImageCms.createProfile("sRGB")).tobytes())
    tags = {bytes(icc[132 + 12 * i:136 + 12 * i]): 132 + 12 * i
            for i in range(struct.unpack(">I", icc[128:132])[0])}
    r, b = tags[b"rXYZ"], tags[b"bXYZ"]
    icc[r + 4:r + 12], icc[b + 4:b + 12] = icc[b + 4:b + 12], icc[r + 4:r + 12]
    name = "sRGB".encode("utf-16-be")
    at = icc.index(name)
    icc[at:at + len(name)] = "BGRs".encode("utf-16-be")
    return bytes(icc)


def test_an_embedded_colour_profile_is_converted_to_srgb_and_an_srgb_one_left_alone(tmp_path):
    from PIL import ImageCms

    a = np.random.default_rng(1).integers(0, 256, (24, 32, 3), np.uint8)
    srgb = ImageCms.ImageCmsProfile(ImageCms.createProfile("sRGB")).tobytes()
    Image.fromarray(a).save(tmp_path / "srgb.png", icc_profile=srgb)
    Image.fromarray(a).save(tmp_path / "bgr.png", icc_profile=_swapped_profile())
    same = read_photo(tmp_path / "srgb.png")
    assert not same.icc_converted and np.array_equal(np.round(same.rgb * 255).astype(np.uint8), a)
    swapped = read_photo(tmp_path / "bgr.png")
    assert swapped.icc_converted
    assert np.abs(swapped.rgb * 255 - a[..., ::-1]).mean() < 2  # the channels exchanged, within the table's interpolation


@pytest.mark.parametrize("case", ["corrupt", "empty", "truncated", "huge", "missing", "gif"])
def test_bad_photos_are_refused_clearly(case, tmp_path):
    path = tmp_path / "x.png"
    if case == "corrupt":
        path.write_bytes(b"\x89PNG\r\n\x1a\nnot really")
    elif case == "empty":
        path.write_bytes(b"")
    elif case == "truncated":
        buf = io.BytesIO()
        Image.fromarray(np.zeros((64, 64, 3), np.uint8)).save(buf, "JPEG")
        path = tmp_path / "x.jpg"
        path.write_bytes(buf.getvalue()[:200])
    elif case == "huge":
        Image.new("1", (10000, 9000)).save(path)  # 90 MP, a few kB on disk
    elif case == "gif":
        path = tmp_path / "x.gif"
        Image.new("P", (8, 8)).save(path)
    with pytest.raises(KbpaintError):
        read_photo(path)


@pytest.mark.parametrize("orientation", [1, 6])
def test_a_large_jpeg_is_decoded_no_larger_than_its_working_copy_needs(orientation, tmp_path):
    """libjpeg's scaled decoding: 1/4 of a 2400 x 1600 JPEG for a 540 px working copy, 1/2 for
    1024 px, all of it without a working size; upright in each case, with the file's own
    size kept for the positions a user gives; the pixels those of the whole decode reduced."""
    from kbpaint.engine.perception.analysis import working_copy
    from kbpaint.engine.perception.photo import file_size

    yy, xx = np.mgrid[0:1600, 0:2400]
    a = np.stack([xx * 255 // 2399, yy * 255 // 1599, (xx + yy) % 256], axis=-1).astype(np.uint8)
    im = Image.fromarray(a)
    exif = im.getexif()
    exif[0x0112] = orientation
    path = tmp_path / "big.jpg"
    im.save(path, quality=95, exif=exif.tobytes())
    upright = (2400, 1600) if orientation == 6 else (1600, 2400)
    whole = read_photo(path)
    assert whole.rgb.shape[:2] == upright and file_size(whole) == upright
    for side, decoded in ((540, 600), (1024, 1200), (2400, 2400), (4000, 2400)):
        p = read_photo(path, long_side=side)
        assert max(p.rgb.shape[:2]) == decoded and file_size(p) == upright, side
        assert (p.rgb.shape[0] > p.rgb.shape[1]) == (orientation == 6)
    w_whole, w_reduced = working_copy(whole.rgb, 540), working_copy(read_photo(path, long_side=540).rgb, 540)
    assert w_whole.shape == w_reduced.shape
    assert np.abs(w_whole - w_reduced).mean() * 255 < 1.5


def test_an_object_map_and_a_point_refer_to_the_file_however_it_is_decoded(tmp_path, capsys):
    """A hand-made object map is drawn at the photo's full size, a --coi point in its pixels,
    also when the photo is decoded at a quarter of its size for the working copy."""
    big = cv2.resize(data.astronaut(), (2048, 2048), interpolation=cv2.INTER_CUBIC)
    Image.fromarray(big).save(tmp_path / "a.jpg", quality=90)
    om = np.full((2048, 2048), objects.BACKGROUND, np.uint8)
    om[400:1600, 600:1400] = objects.SKIN
    cv2.imwrite(str(tmp_path / "m.png"), objects.encode_object_map(om))
    out = tmp_path / "p"
    assert main(["analyze", str(tmp_path / "a.jpg"), "--long-side", "256", "--objects", str(tmp_path / "m.png"),
                 "--coi", "1024,700", "-o", str(out)]) == 0
    from kbpaint.engine.perception.analysis import Analysis

    a = Analysis.load(out / "percepts.npz")
    assert a.percepts["object"].shape == (256, 256)
    assert a.percepts["skin"][50:200, 75:175].mean() == 1.0 and a.percepts["skin"][:40].max() == 0.0
    assert abs(a.plan["centre_of_interest"]["x"] - 0.5) < 0.01 and abs(a.plan["centre_of_interest"]["y"] - 700 / 2047) < 0.01
    small = tmp_path / "small.png"
    cv2.imwrite(str(small), objects.encode_object_map(om[::4, ::4]))
    assert main(["analyze", str(tmp_path / "a.jpg"), "--long-side", "256", "--objects", str(small),
                 "-o", str(tmp_path / "q")]) == 2
    assert "object map is 512x512, the photo 2048x2048" in capsys.readouterr().err


def test_object_map_round_trip_and_wrong_size(tmp_path):
    om = np.zeros((30, 40), np.uint8)
    om[5:20, 10:30] = objects.SKIN
    om[:5] = objects.HAIR
    om[25:] = objects.CLOTHES
    om[10, 15] = objects.EYES
    om[17, 20] = objects.LIPS
    cv2.imwrite(str(tmp_path / "m.png"), objects.encode_object_map(om))
    assert np.array_equal(objects.read_object_map(tmp_path / "m.png", (30, 40)), om)
    with pytest.raises(KbpaintError, match="object map is 40x30, the photo 50x30"):
        objects.read_object_map(tmp_path / "m.png", (30, 50))


def test_astronaut_percepts_are_named_shaped_and_in_range(astronaut):
    assert set(astronaut.percepts) == set(PERCEPTS)
    for name, arr in astronaut.percepts.items():
        (lo, hi), _ = PERCEPTS[name]
        assert arr.shape == (512, 512) and arr.dtype == np.float32, name
        assert lo - 1e-6 <= arr.min() and arr.max() <= hi + 1e-6, name


def test_nine_values_nest_inside_the_gross_masses(astronaut):
    g = astronaut.percepts["gross_tone"].astype(int)
    f = astronaut.percepts["fine_tone"].astype(int)
    v = astronaut.percepts["class_value"]
    assert np.array_equal(f // 3, g)
    assert len(np.unique(f)) == 9
    # no borrowing: every class value of a lighter mass is at least every value of a darker one
    for m in (0, 1):
        assert v[g == m].max() <= v[g == m + 1].min()
    sq = astronaut.percepts["squinted_value"]
    assert sq[g == 0].mean() < sq[g == 1].mean() < sq[g == 2].mean()


def test_astronaut_face_and_centre_of_interest(astronaut):
    assert astronaut.faces, "the frontal face cascade finds the astronaut"
    x, y, w, h = astronaut.faces[0].box
    c = astronaut.plan["centre_of_interest"]
    cx, cy = c["x"] * 511, c["y"] * 511
    assert x <= cx <= x + w and y <= cy <= y + 0.6 * h  # at the eyes, in the face's upper part
    d = astronaut.percepts["coi_distance"]
    assert d[int(cy), int(cx)] < 0.01 and d.max() == pytest.approx(1, abs=1e-3)
    skin = astronaut.percepts["skin"][y:y + h, x:x + w]
    assert skin.mean() > 0.5


def test_value_plan_dominance_and_temperature(astronaut):
    vp = astronaut.plan["value_plan"]
    assert sum(vp["shares"].values()) == pytest.approx(1, abs=1e-3)
    assert vp["dominant"] == {"shadow": "dark", "halftone": "middle", "light": "light"}[
        max(vp["shares"], key=vp["shares"].get)]
    assert astronaut.plan["colour"]["light_temperature"] == "warm"  # warm skin under warm light
    assert astronaut.plan["colour"]["shadow_temperature"] == "cool"


def test_clumping_correction_stretches_without_detail_in_both():
    rng = np.random.default_rng(0)
    v = np.clip(np.concatenate([rng.normal(0.08, 0.03, 5000), rng.normal(0.92, 0.03, 5000)]), 0, 1)
    img = v.reshape(100, 100).astype(np.float32)
    side = dict(detail_side="darks", detail_scale=0.01, darks_below=0.3, lights_above=0.7)
    out = tone.correct_clumping(img, strength=0.5, **side)
    assert np.mean((out > 0.25) & (out < 0.75)) > np.mean((img > 0.25) & (img < 0.75))
    # the complexion kept: a skin's value among darker ones (black hair and clothing) keeps
    # its place; left free, it is lightened
    flat = np.full((100, 100), 0.1, np.float32)
    flat[:20], flat[20:25] = 0.5, 0.2
    skin = flat == 0.5
    kept = tone.correct_clumping(flat, strength=0.5, anchor=skin, kept=1, **side)
    free = tone.correct_clumping(flat, strength=0.5, anchor=skin, kept=0, **side)
    assert abs(kept[0, 50] - 0.5) < 0.01 < 0.1 < free[0, 50] - 0.5, (kept[0, 50], free[0, 50])
    with pytest.raises(ValueError):
        tone.correct_clumping(img, strength=2, **side)


def test_clumping_correction_does_not_lift_a_fair_skins_lights_above_the_photo():
    """perception.skin_lights_kept: a fair skin (a ramp 0.75-0.95) among darker hair and
    lighter whites. Stretched around its median, the correction lifts the skin's lightest values
    towards white (0.95 -> 1.0); taken back, they keep the photo's value, the median keeps
    its place, and the skin's values stay in order."""
    side = dict(detail_side="darks", detail_scale=0.01, darks_below=0.3, lights_above=0.7)
    v = np.empty((100, 100), np.float32)
    v[:30], v[70:] = 0.5, 0.97
    v[30:70] = np.linspace(0.75, 0.95, 40 * 100, dtype=np.float32).reshape(40, 100)
    skin = np.zeros(v.shape, bool)
    skin[30:70] = True

    def corrected(lights_kept):
        return tone.correct_clumping(v, strength=0.5, anchor=skin, kept=1, lights_kept=lights_kept, **side)[30:70].ravel()
    lifted, kept, photo = corrected(0), corrected(1), v[30:70].ravel()
    assert lifted[-1] - photo[-1] > 0.03 and kept[-1] - photo[-1] < 0.005, (lifted[-1], kept[-1])
    assert abs(kept[photo.size // 2] - lifted[photo.size // 2]) < 0.01
    assert np.all(np.diff(kept) >= -1e-6)


def test_plan_round_trip_moves_the_masses(tmp_path, astronaut):
    write_plan(tmp_path / "plan.yaml", astronaut.plan)
    text = (tmp_path / "plan.yaml").read_text()
    assert text.startswith("# kbpaint analysis plan")
    edited = text.replace(str(astronaut.plan["value_plan"]["thresholds"][1]), "0.8", 1)
    (tmp_path / "edited.yaml").write_text(edited)
    over = read_plan(tmp_path / "edited.yaml")
    assert over["thresholds"][1] == 0.8
    rgb = data.astronaut().astype(np.float32) / 255
    again = analyze(Photo(rgb, "astronaut", 8, False, False, False), overrides=over)
    assert again.plan["value_plan"]["shares"]["light"] < astronaut.plan["value_plan"]["shares"]["light"]
    (tmp_path / "bad.yaml").write_text("value_plan: {thresholds: [0.7, 0.2]}\n")
    with pytest.raises(KbpaintError, match="two increasing values"):
        read_plan(tmp_path / "bad.yaml")


def test_coi_points_and_mattes(tmp_path):
    assert coi.parse_point("0.5,0.25", (100, 200)) == (0.5 * 199, 0.25 * 99)
    assert coi.parse_point("150,40", (100, 200)) == (150, 40)
    with pytest.raises(KbpaintError):
        coi.parse_point("500,40", (100, 200))
    matte = np.zeros((100, 200), np.uint8)
    matte[40:60, 140:160] = 255
    cv2.imwrite(str(tmp_path / "m.png"), matte)
    c = coi.from_matte(tmp_path / "m.png", (100, 200), (50, 100), falloff=0.25)
    assert c.how == "matte" and abs(c.point[0] - 75) < 2 and abs(c.point[1] - 25) < 2
    with pytest.raises(KbpaintError, match="matte is 200x100"):
        coi.from_matte(tmp_path / "m.png", (100, 300), (50, 100), falloff=0.25)


def test_analyze_command_writes_maps_and_percepts(tmp_path, capsys):
    src = tmp_path / "astronaut.png"
    cv2.imwrite(str(src), data.astronaut()[:, :, ::-1])
    out = tmp_path / "out"
    assert main(["analyze", str(src), "-o", str(out), "--coi", "0.5,0.3"]) == 0
    names = {p.name for p in out.iterdir()}
    assert {"percepts.npz", "plan.yaml", "contact-sheet.png", "gross-tone.png", "fine-tone.png", "objects.png",
            "tone-types.png", "orientation.png", "palette.png"} <= names
    sheet = cv2.imread(str(out / "contact-sheet.png"))
    assert sheet is not None and sheet.shape[0] > 500
    with np.load(out / "percepts.npz") as p:
        assert p["coi_distance"][int(0.3 * 511), int(0.5 * 511)] < 0.01
    assert main(["analyze", str(src), "-o", str(out), "--objects", str(out / "palette.png")]) == 2  # wrong size


@needs_photos
def test_bracket_fusion_clips_less_than_each_exposure():
    shots = [read_photo(SHARED_PHOTOS / "bracket" / f"{n}.jpg") for n in ("under", "normal", "over")]
    fused = fuse_bracket(shots)
    assert all(clipped_share(fused.rgb) < clipped_share(s.rgb) for s in shots)


@needs_photos
def test_greyscale_photo_gives_a_neutral_plan():
    a = analyze(read_photo(SHARED_PHOTOS / "grayscale-black-and-white.jpg"))
    assert a.plan["colour"]["light_temperature"] == "neutral"
    assert np.abs(a.percepts["temperature"]).max() < 0.05


@needs_photos
def test_side_lit_shadow_mass_lies_on_the_image_right_of_the_head():
    a = analyze(read_photo(SHARED_PHOTOS / "side-lit-shadowed-cheek.jpg"))
    x, y, w, h = a.faces[0].box
    g = a.percepts["gross_tone"][y:y + h, x:x + w]
    shadow = g == tone.SHADOW
    right = shadow[:, w // 2:].sum()
    assert right > 0.5 * shadow.sum()  # measured 54% (hair over the shadowed cheek is shadow mass too)
    light = g == tone.LIGHT
    assert light[:, :w // 2].sum() > 1.5 * light[:, w // 2:].sum()  # the lit side is image-left (63%)


@needs_photos
@pytest.mark.parametrize("name", ["studio-official-portrait.jpg", "frontal-glasses-even-light.jpg",
                                  "smiling-outdoor-daylight.jpg", "warm-key-light-dark-background.jpg"])
def test_frontal_faces_are_found_and_the_centre_of_interest_is_on_them(name):
    a = analyze(read_photo(SHARED_PHOTOS / name))
    assert a.faces and not any("no face" in n for n in a.notes)
    h, w = a.rgb.shape[:2]
    x, y, fw, fh = a.faces[0].box
    c = a.plan["centre_of_interest"]
    assert x <= c["x"] * (w - 1) <= x + fw and y <= c["y"] * (h - 1) <= y + fh


def test_every_percept_is_documented():
    from conftest import FIXTURES

    doc = (FIXTURES.parents[1] / "docs" / "percepts.md").read_text()
    assert all(f"`{name}`" in doc for name in PERCEPTS)


def test_pre_crop_and_pre_distortion(tmp_path):
    from kbpaint.engine.perception.photo import crop, distort

    rgb = data.astronaut().astype(np.float32) / 255
    c = crop(rgb, (0.25, 0.0, 0.75, 0.5))
    assert c.shape == (256, 256, 3) and np.array_equal(c, rgb[:256, 128:384])
    assert np.allclose(distort(rgb), rgb, atol=1e-6)  # identity
    stretched = distort(rgb, scale_y=1.1)
    assert stretched.shape == rgb.shape and not np.allclose(stretched, rgb)
    with pytest.raises(KbpaintError):
        crop(rgb, (0.5, 0.5, 0.4, 0.9))
    src = tmp_path / "a.png"
    cv2.imwrite(str(src), data.astronaut()[:, :, ::-1])
    assert main(["analyze", str(src), "-o", str(tmp_path / "o"), "--crop", "0.2,0,0.8,0.6",
                 "--distort", "1,1.05,0.02"]) == 0
    with np.load(tmp_path / "o" / "percepts.npz") as p:
        assert p["value"].shape == (307, 308)  # rows 0..307, columns 102..410 of 512


def test_painted_range_rescales_the_class_values(astronaut):
    rgb = data.astronaut().astype(np.float32) / 255
    low = analyze(Photo(rgb, "astronaut", 8, False, False, False), overrides={"painted_range": (0.1, 0.6)})
    v0, v1 = astronaut.percepts["class_value"], low.percepts["class_value"]
    assert np.allclose(v1, 0.1 + 0.5 * v0, atol=1e-6)


def test_the_feature_map_marks_eyes_brows_nose_and_mouth_from_the_face():
    from kbpaint.engine.perception.drawn import feature_map
    from kbpaint.engine.perception.face import Face

    assert feature_map((200, 200), None).max() == 0
    f = feature_map((200, 200), Face((50, 40, 100, 120), eyes=[(80.0, 88.0)]))
    assert f[88, 80] == 1 and f[88, 120] == 1          # the eye found and its mirror
    assert f[int(88 - 0.09 * 120), 80] == 1           # its brow
    assert f[int(40 + 0.62 * 120), 100] == 1 and f[int(40 + 0.8 * 120), 100] == 1  # nose, mouth
    assert f[60, 60] == 0 and f[150, 60] == 0         # the forehead's corner and the jaw are planes
    side = feature_map((200, 200), Face((50, 40, 100, 120), profile=True, facing=-1))
    assert side[int(40 + 0.43 * 120), int(50 + 0.27 * 100)] == 1 and side[int(40 + 0.43 * 120), 130] == 0


def test_three_class_otsu_is_scikit_images_multi_otsu():
    from skimage.filters import threshold_multiotsu

    from kbpaint.engine.perception.tone import three_class_otsu

    rng = np.random.default_rng(0)
    tone_value = data.astronaut().astype(np.float32).mean(axis=2).ravel() / 255
    cases = [rng.random(5000), rng.normal(0.5, 0.1, 20000), rng.random(17) ** 3, tone_value,
             np.concatenate([rng.normal(m, 0.05, 3000) for m in (0.2, 0.5, 0.8)])]
    for v in cases:
        assert np.allclose(three_class_otsu(v), threshold_multiotsu(v, classes=3, nbins=128), atol=1e-7)


def test_settings_given_as_a_function_are_asked_for_once_the_objects_are_found():
    from dataclasses import replace

    from kbpaint.engine.perception.settings import shipped

    photo = photo_from_array(cv2.resize(data.astronaut(), (160, 160)), "astronaut")
    settings = replace(shipped(), mass_size=0.06)
    asked = []

    def later():
        asked.append(True)
        return settings

    lazy, given = analyze(photo, settings=later), analyze(photo, settings=settings)
    assert asked == [True] and "knowledge" in lazy.timings
    assert list(lazy.timings).index("knowledge") == list(lazy.timings).index("objects") + 1
    assert all(np.array_equal(lazy.percepts[k], given.percepts[k]) for k in given.percepts)
    assert not np.array_equal(lazy.percepts["squinted_value"], analyze(photo).percepts["squinted_value"])


def _mouth(teeth_lab=(82.0, 1.0, 12.0)):
    """A face box (50, 20, 200, 240) on a 300 px square of skin, its mouth parted: an upper and a
    lower lip (object LIPS) with ``teeth_lab`` between them, a dark gap every 12 px, and a pale
    pink highlight on the lower lip the object map took for skin. CIELAB and the object map."""
    lab = np.empty((300, 300, 3), np.float32)
    lab[:] = (70, 15, 18)
    obj = np.full((300, 300), objects.SKIN, np.int32)
    for rows in (slice(188, 200), slice(214, 228)):
        lab[rows, 110:190] = (50, 35, 20)
        obj[rows, 110:190] = objects.LIPS
    lab[200:214, 112:188] = teeth_lab
    for gap in range(118, 188, 12):  # the gaps between the teeth
        lab[200:214, gap:gap + 2] = (45, 8, 12)
    lab[219:223, 135:165] = (78, 14, 6)
    obj[219:223, 135:165] = objects.SKIN
    return np.clip(cv2.cvtColor(lab, cv2.COLOR_Lab2RGB), 0, 1), obj


def test_the_teeth_between_parted_lips_are_found_with_their_gaps():
    from kbpaint.engine.perception.face import Face

    rgb, obj = _mouth()
    face = Face((50, 20, 200, 240))
    found = objects.teeth(rgb, obj, face)
    assert found[200:214, 114:186].mean() > 0.95  # the teeth and the narrow gaps between them
    assert not found[219:223].any() and not found[:185].any() and not found[230:].any()  # not the lip's highlight nor the skin
    assert not objects.teeth(rgb, obj, None).any()
    assert not objects.teeth(rgb, np.where(obj == objects.LIPS, objects.SKIN, obj), face).any()  # no lips, no teeth
    pink, _ = _mouth(teeth_lab=(80.0, 14.0, 6.0))  # a light pink between the lips is no tooth
    assert not objects.teeth(pink, obj, face).any()
