"""The value plan measured on the paintings: the photo's key, the steps in each mass and
where the dark ones are drawn together, the hair kept out of the massing (engine/painted.py)."""
from __future__ import annotations

import cv2
import numpy as np
import pytest
from skimage import data

import kbpaint
from kbpaint.engine.critique import critique
from kbpaint.renderer.colours import to_lab as _lab

from conftest import SHARED_PHOTOS, default_painting, shared_analysis


@pytest.fixture(scope="module")
def astronaut():
    return kbpaint.analyze(data.astronaut())


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_a_high_key_photo_is_painted_in_a_light_key():
    """value_plan.key_follow on the high-key sitter, her values as the clumping correction
    leaves them when it does not keep her complexion (perception.complexion_kept 0): the
    key followed keeps her lit skin light (0.7% painted > 15 L* darker than the photo,
    against 5.1% with the key ignored)."""
    kept = {"perception.complexion_kept": 0}
    a = kbpaint.analyze(SHARED_PHOTOS / "high-key-fair-skin.jpg", set=kept)
    assert a.plan["value_plan"]["key"] == "high"

    def checks(**values):
        image = kbpaint.paint(a, set={**kept, **values}).image[..., :3].astype(np.float32) / 255
        return {c.checks: c for c in critique(a.rgb, image, a.percepts, a.plan, likeness=False)}

    alone = {"features.restore_light": 100}  # the key alone, no light restored afterwards
    followed, ignored = checks(**alone), checks(**alone, **{"value_plan.key_follow": 0})
    darker = "respect for the sitter"
    assert followed[darker].painting <= 0.02 < 0.05 <= ignored[darker].painting   # lit skin kept light
    tone = "skin tone kept"  # measured 3.2 followed, 5.0 ignored (ΔE2000 of the lit skin's median)
    assert followed[tone].ok and followed[tone].painting < ignored[tone].painting - 0.5


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_a_high_key_paintings_darks_are_light_ones_too():
    """value_plan.key_dark_shift: the high-key sitter's dark steps drawn together higher up
    their band; her skin in the dark group (squinted value below the plan's first cut) is
    painted lighter, median L* at the brush's scale 40.4 against 37.6 on seed 0 and 41.9
    against 38.8 on seed 1 (0.25 against 0), and no more of her skin is painted more than
    15 L* darker than the photo (0.0% against 0.10%, 0.0% against 0.0%; without the wet
    paint, brush.pickup 0, 0.04% against 0.13%, 0.0% against 0.07%)."""
    from kbpaint.engine.perception.objects import SKIN

    a = shared_analysis("high-key-fair-skin")
    assert a.plan["value_plan"]["key"] == "high"
    skin = (np.round(a.percepts["object"]) == SKIN) & (a.percepts["feature"] < 0.5)
    dark = skin & (a.percepts["squinted_value"] < a.plan["value_plan"]["thresholds"][0])
    sigma = 0.006 * max(a.rgb.shape[:2])
    photo = cv2.GaussianBlur(_lab(a.rgb)[..., 0], (0, 0), sigma)

    def painted(shift, seed):
        image = kbpaint.paint(a, seed=seed, set={"value_plan.key_dark_shift": shift}).image
        light = cv2.GaussianBlur(_lab(image[..., :3].astype(np.float32) / 255)[..., 0], (0, 0), sigma)
        return float(np.median(light[dark])), float(((photo - light)[skin] > 15).mean())

    for seed in (0, 1):
        (low, low_darker), (high, high_darker) = painted(0, seed), painted(0.25, seed)
        assert high > low + 2 and high_darker <= low_darker <= 0.02, (seed, low, high, low_darker, high_darker)


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_the_black_hair_is_not_massed_into_a_light_background():
    """value_plan.hair_reach and value_plan.hair_light_reach: on the busy-background sitter
    the light group dominates; massed like the rest of the figure (both 1), his black hair is
    painted a median 36 L* from the photo's, grey against the wall; by default 8.8, and the
    head keeps its silhouette."""
    from kbpaint.engine.perception.objects import HAIR

    a = shared_analysis("frontal-flat-daylight-busy-background")
    hair, photo = np.round(a.percepts["object"]) == HAIR, _lab(a.rgb)[..., 0]

    def off(**values):
        image = kbpaint.paint(a, set=values).image[..., :3].astype(np.float32) / 255
        return float(np.median(np.abs(_lab(image)[..., 0] - photo)[hair]))
    massed = off(**{"value_plan.hair_reach": 1, "value_plan.hair_light_reach": 1})
    assert hair.mean() > 0.03 and off() < 15 < 20 < massed


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_the_features_are_not_lifted_into_a_dominant_light():
    """value_plan.feature_reach: on the busy-background sitter the light dominates; massed
    like the rest of the face (1), 13.5% of his features (brows, lids, the nose's shadow
    side, the mouth; percept feature) are painted more than 10 L* lighter than the photo
    (seen at 1.5 px; 14.8% on seed 1), the brow ridge a golden patch over the brows; by
    default (0.05) 3.0% (3.1%)."""
    a = shared_analysis("frontal-flat-daylight-busy-background")
    feature = a.percepts["feature"] > 0.5
    photo = cv2.GaussianBlur(_lab(a.rgb)[..., 0], (0, 0), 1.5)

    def lifted(painting):
        image = painting.image[..., :3].astype(np.float32) / 255
        return float(((cv2.GaussianBlur(_lab(image)[..., 0], (0, 0), 1.5) - photo)[feature] > 10).mean())
    massed = kbpaint.paint(a, set={"value_plan.feature_reach": 1})
    assert massed.annotations.meta["value_plan"]["dominant"] == "light"
    assert feature.mean() > 0.01 and lifted(default_painting(a)) < 0.05 < 0.1 < lifted(massed)


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_the_white_hair_is_not_massed_into_a_dark_ground():
    """value_plan.hair_dark_reach: the studio sitter is painted in a low key (the dark
    dominates); massed like the rest of the figure (1), his white hair turned from the light
    goes into the dark ground's value, a dark brown patch at his temple: 13.8% of the hair
    painted more than 15 L* darker than the photo (at the brush's scale); by default (0.1)
    none of it."""
    from kbpaint.engine.perception.objects import HAIR

    a = shared_analysis("studio-official-portrait")
    default = default_painting(a)
    assert default.annotations.meta["value_plan"]["dominant"] == "dark"
    hair = np.round(a.percepts["object"]) == HAIR
    sigma = 0.006 * max(a.rgb.shape[:2])
    photo = cv2.GaussianBlur(_lab(a.rgb)[..., 0], (0, 0), sigma)

    def darker(painting):
        image = painting.image[..., :3].astype(np.float32) / 255
        return float(((photo - cv2.GaussianBlur(_lab(image)[..., 0], (0, 0), sigma))[hair] > 15).mean())
    massed = kbpaint.paint(a, set={"value_plan.hair_dark_reach": 1})
    assert hair.mean() > 0.02 and darker(default) < 0.02 < 0.08 < darker(massed)


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_the_skins_halftones_are_not_painted_into_a_dark_ground():
    """value_plan.skin_shadow_reach: on the warm-key sitter the dark ground dominates and her
    face fills a third of the picture; massed into the dark like any value within 0.1 (the
    skin's reach either way), 1.4% of her skin whose value lies above the dark band is
    painted more than 5 L* below that band's top (at the brush's scale; seeds 1 and 2 1.7%
    and 1.8%), her shadowed cheek and jaw lost into the ground; kept (0, the default), 0.1%."""
    from kbpaint.engine.perception.objects import SKIN

    a = shared_analysis("warm-key-light-dark-background")
    t1 = a.plan["value_plan"]["thresholds"][0]
    lo, hi = a.plan["value_plan"].get("painted_range", (0.0, 1.0))
    lit = (np.round(a.percepts["object"]) == SKIN) & (a.percepts["value"] > t1 + 0.02)
    sigma = 0.006 * max(a.rgb.shape[:2])

    def borrowed(**values):
        image = kbpaint.paint(a, set=values).image[..., :3].astype(np.float32) / 255
        painted = cv2.GaussianBlur(_lab(image)[..., 0], (0, 0), sigma)
        return float((painted[lit] < 100 * (lo + (hi - lo) * t1) - 5).mean())
    kept, massed = {"value_plan.skin_reach": 0.1}, {"value_plan.skin_reach": 0.1, "value_plan.skin_shadow_reach": 0.1}
    assert lit.mean() > 0.1 and borrowed(**kept) < 0.005 < 0.012 < borrowed(**massed)


def test_the_steps_per_band_show_as_modelling_inside_the_masses(astronaut):
    """value_plan.steps: with one value per band each mass is laid in one value; with three
    (the usual nine) the painting follows the photo's modelling inside the middle and light
    masses (the painting's L* against the photo's value there, correlation measured 0.34 ->
    0.45), off the features, whose gradations are kept either way."""
    fig = (astronaut.percepts["background"] < 0.5) & (astronaut.percepts["feature"] == 0)
    ann = kbpaint.annotate(astronaut)
    band = np.digitize(ann.values["painted_value"], ann.meta["value_plan"]["cuts"])
    value = astronaut.percepts["value"]

    def follows(steps):
        painting = kbpaint.paint(astronaut, set={"value_plan.steps": steps})
        assert len(painting.annotations.meta["value_plan"]["steps"]) == 3 * steps
        L = cv2.GaussianBlur(_lab(painting.image[..., :3].astype(np.float32) / 255)[..., 0], (0, 0), 2)
        return np.mean([np.corrcoef(L[fig & (band == k)], value[fig & (band == k)])[0, 1] for k in (1, 2)])
    assert follows(3) > follows(1) + 0.07


def test_the_dark_centre_moves_the_painted_darks_and_nothing_else(astronaut):
    """value_plan.dark_centre: the dark band's steps drawn together higher up the band paint
    the darks lighter, on the PNG (median L* 4.7 higher at 0.8 than at 0.2; 5.1 on seed 1);
    the middle and light masses keep their values."""
    cuts = kbpaint.annotate(astronaut).meta["value_plan"]["cuts"]
    L, steps = {}, {}
    for c in (0.2, 0.8):
        painting = kbpaint.paint(astronaut, set={"value_plan.dark_centre": c})
        steps[c] = painting.annotations.meta["value_plan"]["steps"]
        band = np.digitize(painting.annotations.values["painted_value"], cuts)
        L[c] = _lab(painting.image[..., :3].astype(np.float32) / 255)[..., 0]
    assert all(a < b for a, b in zip(steps[0.2][:3], steps[0.8][:3])) and steps[0.2][3:] == steps[0.8][3:]
    dark, light = band == 0, band == 2
    assert np.median(L[0.8][dark]) > np.median(L[0.2][dark]) + 4
    assert abs(np.median(L[0.8][light]) - np.median(L[0.2][light])) < 1


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_the_sitters_own_values_are_kept_before_a_light_ground():
    """The glasses sitter's black suit (photo L* 17) was painted at L* 66 to make a light
    background dominate; kept (value_plan.clothes_reach), the light cannot cover 70% of
    the picture with it. Nor is the light ground darkened to make the dark dominate
    (value_plan.ground_dark_reach 0.25): it shows the dark figure's shape. Measured: the
    light dominates (69%), the ground painted at L* 70.1 (photo 71.7; 21.3 at reach 1, the
    dark dominating), the dark clothes (photo L* 14) at 19.9, the hair (12.0) at 19.6.
    The busy-background sitter's skin, which the clumping correction and
    massing into the light wall painted 14.3 L* lighter than the photo, is lightened only
    where the photo shows it near the light (8.3 L*)."""
    from kbpaint.engine.perception.objects import CLOTHES, HAIR, SKIN

    a = shared_analysis("frontal-glasses-even-light")
    p = default_painting(a)
    painted, photo = _lab(p.image[..., :3].astype(np.float32) / 255)[..., 0], _lab(a.rgb)[..., 0]
    suit = (np.round(a.percepts["object"]) == CLOTHES) & (photo < 25)
    ground, hair = a.percepts["background"] > 0.5, np.round(a.percepts["object"]) == HAIR
    assert suit.mean() > 0.05 and p.annotations.meta["value_plan"]["dominant"] == "light"
    assert np.median(painted[suit]) < 30 and np.median(painted[hair]) < 30
    assert abs(np.median(painted[ground]) - np.median(photo[ground])) < 8
    a = shared_analysis("frontal-flat-daylight-busy-background")
    skin = np.round(a.percepts["object"]) == SKIN
    lighter = lambda image: float(np.median(_lab(image[..., :3].astype(np.float32) / 255)[..., 0][skin]  # noqa: E731
                                            - _lab(a.rgb)[..., 0][skin]))
    p = default_painting(a)
    assert p.annotations.meta["value_plan"]["dominant"] == "light" and lighter(p.image) < 10


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
@pytest.mark.parametrize("name", ["elderly-overcast-soft", "smiling-outdoor-daylight"])
def test_a_soft_turn_beside_a_lifted_light_keeps_its_steps(name):
    """value_plan.turn: where the light dominates, the massing lifts the lit skin into it and
    leaves the halftone beside it where it was, so a forehead's soft turn reads as a dark
    blotch: of the pairs of points 1.2% of the long side apart on the face's planes (skin
    off the features), seen at 0.4%, 1.08% and 1.88% are a step more than 10 L* steeper in
    the painting than in the photo (seed 1: 1.43% and 1.75%); with the halftones carried
    along (1), 0.67% and 1.45% (1.09% and 1.08%)."""
    a = shared_analysis(name)
    long = max(a.rgb.shape[:2])
    planes = cv2.erode(((a.percepts["skin"] > 0.5) & (a.percepts["feature"] < 0.5)).astype(np.uint8),
                       np.ones((9, 9), np.uint8)).astype(bool)
    d, s = int(0.012 * long), 0.004 * long
    photo = cv2.GaussianBlur(_lab(a.rgb)[..., 0], (0, 0), s)

    def steeper(painting):
        paint = cv2.GaussianBlur(_lab(painting.image[..., :3].astype(np.float32) / 255)[..., 0], (0, 0), s)
        h, w = paint.shape
        out = []
        for dy, dx in ((0, d), (d, 0)):
            pair = planes[:h - dy, :w - dx] & planes[dy:, dx:]
            step = lambda v: np.abs(v[dy:, dx:] - v[:h - dy, :w - dx])[pair]  # noqa: E731
            out.append(step(paint) - step(photo) > 10)
        return float(np.concatenate(out).mean())

    assert steeper(default_painting(a)) < 0.85 * steeper(kbpaint.paint(a, set={"value_plan.turn": 0}))
