"""A stroke's colour obeys the knowledge, measured on the painting: each colour annotation
moves it, the chroma is bounded, shadows take the clothing's hue and the cool shift cools
them without turning the flesh grey or blue (renderer/colours.py)."""
from __future__ import annotations

from dataclasses import replace

import cv2
import numpy as np
import pytest

import kbpaint
from kbpaint.engine.critique import critique
from kbpaint.renderer.colours import to_lab as _lab

from conftest import SHARED_PHOTOS, default_painting, shared_analysis
from hand_made import paint, scene


def grey_the_shadows(analysis, image) -> float:
    """The critique's chroma in the face's shadow less its light (C*) of ``image`` (as rendered)."""
    checks = critique(analysis.rgb, image[..., :3].astype(np.float32) / 255, analysis.percepts, analysis.plan,
                      likeness=False)
    return next(c.painting for c in checks if c.checks.startswith("grey-the-shadows"))


@pytest.mark.parametrize("name, low, high, measure, least", [
    ("painted_value", 0.3, 0.6, lambda img, s: _lab(img)[..., 0].mean(), 20),
    ("temperature", -1.0, 1.0, lambda img, s: (_lab(img)[..., 1:] @ np.array([0.5, 0.866])).mean(), 10),
    ("chroma_scale", 0.3, 1.3, lambda img, s: np.hypot(*_lab(img)[..., 1:].transpose(2, 0, 1)).mean(), 10),
    ("core_emphasis", 0.0, 1.0, lambda img, s: np.hypot(*_lab(img)[..., 1:].transpose(2, 0, 1)).mean(), 2),
    ("background_treatment", 1.0, 0.0, lambda img, s: np.hypot(*_lab(img)[..., 1:].transpose(2, 0, 1)).mean(), 3),
])
def test_each_colour_annotation_moves_the_painting(name, low, high, measure, least):
    lo = measure(*paint({name: low}))
    hi = measure(*paint({name: high}))
    assert hi - lo >= least, (name, lo, hi)


def test_no_stroke_is_more_saturated_than_most_chroma_times_the_photo():
    rgb, _ = scene()
    chroma = lambda img: float(np.median(np.hypot(*_lab(img)[..., 1:].transpose(2, 0, 1))))  # noqa: E731
    vivid = {"chroma_scale": 2.0, "core_emphasis": 1.0}
    capped = chroma(paint(vivid)[0])
    free = chroma(paint(vivid, parameters={"colour.most_chroma": 4})[0])
    assert capped <= 1.3 * chroma(rgb) + 1.5 < free  # the core and a vivid push intensify, not garishly


def test_borrowed_colour_moves_shadows_towards_the_clothing():
    borrow = (40.0, -30.0)
    own = _lab(paint({"borrowed_colour": 0.0}, borrow=borrow)[0])[..., 1:].mean(axis=(0, 1))
    borrowed = _lab(paint({"borrowed_colour": 1.0}, borrow=borrow)[0])[..., 1:].mean(axis=(0, 1))
    assert np.linalg.norm(borrowed - np.array(borrow)) < np.linalg.norm(own - np.array(borrow)) - 8


def test_a_borrowed_colour_turns_a_greyed_shadow_without_saturating_it():
    """colour.pulled_chroma: the clothing's colour turns a greyed shadow's hue towards its
    own but leaves it no more chroma than it had (at 1); at 10 it saturates it."""
    borrow = (40.0, -30.0)
    greyed = {"chroma_scale": 0.3}

    def ab(shared, **parameters):
        return _lab(paint({**greyed, "borrowed_colour": shared}, borrow=borrow, parameters=parameters)[0])[..., 1:].mean(axis=(0, 1))

    own, kept, free = ab(0.0), ab(1.0), ab(1.0, **{"colour.pulled_chroma": 10})
    hue = lambda c: np.degrees(np.arctan2(c[1], c[0]))  # noqa: E731
    assert np.hypot(*kept) <= 1.05 * np.hypot(*own) + 0.5 < np.hypot(*free) - 5, (own, kept, free)
    assert abs(hue(kept) - hue(borrow)) < abs(hue(own) - hue(borrow)) - 10


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_the_high_key_sitters_shadows_stay_greyer_than_her_lights():
    """colour.pulled_chroma: the palette, sampled from the photo, and the high-key sitter's
    bare shoulders, taken for her clothing, would lend her greyed shadows their chroma
    again; bounded (1), her painting's shadows are clearly greyer than its lights on every
    seed (the critique's C* difference, measured -6.1 and -6.2 on seeds 1 and 2, -6.3 on
    seed 0), unbounded (10) barely (-1.9, -2.1 and -2.0; -1.0, -1.1 and -1.5 while her
    shadowed neck and hand were read as clothing)."""
    a = shared_analysis("high-key-fair-skin")
    for seed in (1, 2):
        grey = [grey_the_shadows(a, default_painting(a, seed, **{"colour.pulled_chroma": bound}).image) for bound in (1, 10)]
        assert grey[0] < -4.5 and -3 < grey[1] and grey[0] < grey[1] - 3.5, (seed, grey)


def test_the_cool_shift_cools_a_greyed_colour_without_greying_it_through():
    """colour.shift_reach: the shift's part against a colour's hue takes off at most that
    share of its chroma; the part across the hue, and a shift with the hue, are kept."""
    from kbpaint.engine.colour import WARM_AXIS
    from kbpaint.renderer.colours import shifted

    flesh = 6 * np.array([[np.cos(np.radians(45)), np.sin(np.radians(45))]], np.float32)  # a greyed shadow's a*, b*
    cool = -9 * WARM_AXIS[None]
    out = shifted(flesh, cool, 0.5)
    along = float((out @ flesh.T / 6).item())
    assert along == pytest.approx(0.5 * 6, abs=1e-4)                   # half of its chroma taken off
    assert abs(float(np.degrees(np.arctan2(out[0, 1], out[0, 0]))) - 45) < 45  # still a flesh hue
    assert np.allclose(shifted(flesh, cool, 10), flesh + cool)           # 10: the shift as it is
    assert np.allclose(shifted(flesh, -cool, 0.5), flesh - cool)        # warming is not bounded


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
@pytest.mark.parametrize("name", ["elderly-overcast-soft", "frontal-flat-daylight-busy-background"])
def test_the_shadowed_skin_is_painted_cooler_flesh_not_blue_grey(name):
    """On the elderly and the frontal-flat sitters' shadowed skin (percepts skin and
    tone_shadow) the painting's median colour keeps its flesh: the shadow's colour, quieter
    than the lit skin's, is left at its chroma (quiet-shadows-keep-their-colour), so it has
    more chroma and a hue nearer the photo's than with every shadow greyed
    (colour.strong_shadow_chroma 0.35 and colour.shadow_colour_kept 0); and, greyed, the cool
    shift bounded (colour.shift_reach 0.25) keeps more than the shift left free (10). The
    skin's chroma floors (colour.skin_chroma, colour.feature_chroma) are off throughout: they
    would lift them all.
    Measured: C* 9.9 and 6.4 kept, 5.0 and 4.2 greyed, 2.9 and 2.7 with the shift free too;
    hue 40.2 and 21 degrees, 38.3 and 10, 33 and 9 (the photo's 43.3 and 48). The frontal-flat
    sitter's shadowed neck, skin below his beard (docs/faces.md), holds his greyed and free
    hues within 2 degrees of each other; on his face above the chin they are 22 and 18. The
    wet paint (brush.pickup) draws the free shift's hue back a little towards the strokes
    around it."""
    a = shared_analysis(name)
    shade = (a.percepts["skin"] > 0.5) & (a.percepts["tone_shadow"] > 0.5)

    def colour(rgb):
        ab = np.median(_lab(rgb)[shade][:, 1:], axis=0)
        return float(np.hypot(*ab)), float(np.degrees(np.arctan2(ab[1], ab[0])))

    photo_hue = colour(a.rgb)[1]
    floors = {"colour.skin_chroma": 0, "colour.feature_chroma": 0}
    greyed = kbpaint.annotate(a, set={"colour.strong_shadow_chroma": 0.35, "colour.shadow_colour_kept": 0, **floors})
    (c, h), (c_grey, h_grey), (c_free, h_free) = (
        colour(p.image[..., :3].astype(np.float32) / 255)
        for p in (default_painting(a, **floors), kbpaint.render(greyed),
                  kbpaint.render(replace(greyed, parameters={**greyed.parameters, "colour.shift_reach": 10}))))
    assert c > 1.2 * c_grey and abs(h - photo_hue) < abs(h_grey - photo_hue) - 1, (c, h, c_grey, h_grey)
    assert c_grey > 1.2 * c_free and abs(h_grey - photo_hue) < abs(h_free - photo_hue) - 1, (c_grey, h_grey, c_free, h_free)


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_the_lips_keep_their_colour_in_their_darks():
    """features-keep-their-colour (colour.feature_colour_kept): the high-key sitter's lips in
    shadow (objects lips, percept tone_shadow), the line between her parted lips, keep their
    red against grey-the-shadows, at their value; measured with the drawn features' chroma
    floor off (colour.feature_chroma 0), which by default keeps more of it (C* 44): C* 25
    kept, 15 greyed (0), the photo's 51; L* 42-43 both."""
    from kbpaint.engine.perception.objects import LIPS

    a = shared_analysis("high-key-fair-skin")
    dark = (np.round(a.percepts["object"]) == LIPS) & (a.percepts["tone_shadow"] > 0.5)

    def colour(image):
        lab = np.median(_lab(image[..., :3].astype(np.float32) / 255)[dark], axis=0)
        return float(lab[0]), float(np.hypot(*lab[1:]))

    floor = {"colour.feature_chroma": 0}
    (l_kept, kept), (l_grey, greyed) = (colour(p.image) for p in (
        default_painting(a, **floor), kbpaint.paint(a, set={**floor, "colour.feature_colour_kept": 0})))
    assert dark.sum() > 500 and kept > 1.4 * greyed and abs(l_kept - l_grey) < 3, (kept, greyed, l_kept, l_grey)


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_the_features_are_drawn_in_their_own_colour():
    """colour.feature_chroma: the high-key sitter's lids and the make-up around her eyes
    (percept feature, on the skin) are cooled and greyed like shadow planes, and bounded only
    by her pale lit skin's chroma: 11.9% of them painted more than 8 C* below the photo (both
    seen at 1.5 px), the sockets a blue-grey ring; kept at 0.9 of the photo's own chroma,
    1.3%, and the face's shadows stay greyer than its light."""
    a = shared_analysis("high-key-fair-skin")
    drawn = (a.percepts["feature"] > 0.5) & (a.percepts["skin"] > 0.5)

    def greyed(image):
        lab = [cv2.GaussianBlur(_lab(x), (0, 0), 1.5) for x in (a.rgb, image[..., :3].astype(np.float32) / 255)]
        photo, paint = (np.hypot(x[..., 1], x[..., 2])[drawn] for x in lab)
        return float((paint < photo - 8).mean())
    kept, free = (default_painting(a, **values).image for values in ({}, {"colour.feature_chroma": 0}))
    assert drawn.mean() > 0.01 and greyed(kept) < 0.03 < 0.08 < greyed(free)
    assert grey_the_shadows(a, kept) < -3


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_the_skins_shadows_are_greyed_not_dirtied():
    """colour.skin_chroma: the studio sitter's skin in shadow (percepts skin and tone_shadow),
    greyed by the rules, cooled and given the ground's colour, kept 0.66 of the photo's
    chroma (C*, both seen at 0.6% of the long side) and read as grey stubble by his mouth;
    bounded (0.75) it keeps 0.77, and stays greyer than his light (the critique's C*
    difference -12.3, against the photo's -4.4). With the drawn features' own floor
    (colour.feature_chroma) the figures are 0.69 free and 0.79 bounded."""
    a = shared_analysis("studio-official-portrait")
    s = 0.006 * max(a.rgb.shape[:2])
    shade = (a.percepts["skin"] > 0.5) & (a.percepts["tone_shadow"] > 0.5)

    def chroma(rgb):
        lab = cv2.GaussianBlur(_lab(rgb), (0, 0), s)
        return float(np.hypot(lab[..., 1], lab[..., 2])[shade].mean())

    photo = chroma(a.rgb)
    kept, free = (default_painting(a, **values).image for values in ({}, {"colour.skin_chroma": 0}))
    kept_share, free_share = (chroma(i[..., :3].astype(np.float32) / 255) / photo for i in (kept, free))
    assert kept_share > 0.72 and kept_share > free_share + 0.07, (kept_share, free_share)
    assert grey_the_shadows(a, kept) < -6


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
@pytest.mark.parametrize("name", ["smiling-outdoor-daylight", "high-key-fair-skin"])
def test_the_hairs_shadows_keep_its_colour(name):
    """colour.hair_chroma: the two blonde sitters' hair in shadow (the object map's hair and
    the percept tone_shadow), greyed and cooled by the rules, kept 0.57 and 0.62 of the
    photo's chroma (C*, both seen at 0.6% of the long side) and read as a brown-black; bounded
    (0.75) it keeps 0.71 and 0.73, at the same value (L* within 1)."""
    a = shared_analysis(name)
    s = 0.006 * max(a.rgb.shape[:2])
    from kbpaint.engine.perception.objects import HAIR

    shade = (np.round(a.percepts["object"]) == HAIR) & (a.percepts["tone_shadow"] > 0.5)

    def seen(rgb):
        lab = cv2.GaussianBlur(_lab(rgb), (0, 0), s)
        return float(np.hypot(lab[..., 1], lab[..., 2])[shade].mean()), float(lab[..., 0][shade].mean())

    photo = seen(a.rgb)[0]
    (kept, l_kept), (free, l_free) = (seen(default_painting(a, **values).image[..., :3].astype(np.float32) / 255)
                                      for values in ({}, {"colour.hair_chroma": 0}))
    assert shade.mean() > 0.004 and kept / photo > 0.68 and kept > free + 0.08 * photo, (kept, free, photo)
    assert abs(l_kept - l_free) < 1.5, (l_kept, l_free)


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_the_teeth_are_painted_as_one_light_shape():
    """colour.teeth_mass: the smiling sitter's teeth (the percept teeth), painted tooth by
    tooth (0), have their gaps drawn as dark beads: 2.8% of them painted more than 12 L*
    below the photo's median there (seeds 1 and 2: 2.7%, 4.5%); seen as one shape (0.01 of the
    long side), 0.8% (1.1%, 2.1%), at the photo's value (the median within 0.3 L*)."""
    a = shared_analysis("smiling-outdoor-daylight")
    teeth = cv2.erode((a.percepts["teeth"] > 0.5).astype(np.uint8), np.ones((3, 3), np.uint8)).astype(bool)
    photo = float(np.median(_lab(a.rgb)[..., 0][teeth]))

    def painted(image):
        return _lab(image[..., :3].astype(np.float32) / 255)[..., 0][teeth]

    shape, each = (painted(default_painting(a, **v).image) for v in ({}, {"colour.teeth_mass": 0}))
    assert teeth.sum() > 1000 and abs(np.median(shape) - photo) < 2
    assert (shape < photo - 12).mean() < 0.6 * (each < photo - 12).mean(), ((shape < photo - 12).mean(), (each < photo - 12).mean())
