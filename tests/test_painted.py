"""The image-wide step after the rules: one unequal dominant value, nine steps."""
from __future__ import annotations

import numpy as np
import pytest

from kbpaint.engine.painted import snap_to_steps, painted_value, shares, step_values, unequal_dominance

T = (0.35, 0.65)


def thirds(rng, n=30000):
    """Values spread evenly over dark, middle and light: no group dominates."""
    return rng.uniform(0, 1, n).astype(np.float32)


@pytest.mark.parametrize("share", [0.67, 0.7, 0.85])
def test_the_dominant_group_reaches_its_share_and_the_others_shrink(share):
    v = thirds(np.random.default_rng(0))
    out, rep = unequal_dominance(v, T, share)
    after = shares(out, T)
    top = after[rep.dominant]
    assert top >= share - 1e-4
    assert sum(after.values()) - top <= (1 - share) + 1e-4
    assert rep.after == pytest.approx(after)


def test_cheap_values_move_first_and_the_important_ones_stay():
    rng = np.random.default_rng(1)
    v = np.concatenate([rng.uniform(0.66, 1, 5000), rng.uniform(0.4, 0.6, 4000)]).astype(np.float32)
    weight = np.concatenate([np.ones(5000), np.r_[np.ones(2000), 10 * np.ones(2000)]])
    out, rep = unequal_dominance(v, T, 0.7, weight)
    assert rep.dominant == "light"
    cheap, dear = slice(5000, 7000), slice(7000, 9000)
    assert (out[cheap] >= T[1]).sum() == 6300 - 5000 and np.array_equal(out[dear], v[dear])
    moved = out[cheap][out[cheap] >= T[1]]
    assert moved.max() < T[1] + (1 - T[1]) / 3 + 1e-6  # into the band's outer third


def test_what_the_light_may_lift_is_its_own_reach_and_the_darks_is_not_touched():
    """``light_reach`` takes the place of ``reach`` where the light dominates (the hair not
    lifted into a light ground's value), and only there."""
    rng = np.random.default_rng(2)
    v = np.concatenate([rng.uniform(0.66, 1, 6000), rng.uniform(0.5, 0.6, 4000)]).astype(np.float32)
    kept = np.r_[np.zeros(8000, bool), np.ones(2000, bool)]  # the hair
    out, rep = unequal_dominance(v, T, 0.75, light_reach=np.where(kept, 0.0, 1.0))
    assert rep.dominant == "light"
    assert np.array_equal(out[kept], v[kept]) and (out[6000:8000] >= T[1]).sum() > 1000
    dark = 1 - v  # the dark dominates: light_reach does not apply
    out, rep = unequal_dominance(dark, T, 0.75, light_reach=np.where(kept, 0.0, 1.0))
    assert rep.dominant == "dark" and (out[kept] < T[0]).sum() > 0


def test_a_dominant_group_already_large_enough_is_left_alone():
    v = np.r_[np.full(80, 0.2), np.full(20, 0.9)].astype(np.float32)
    out, rep = unequal_dominance(v, T, 0.7)
    assert out is v and rep.before == rep.after and rep.dominant == "dark"


def test_moves_keep_the_order_of_the_moved_values():
    v = np.linspace(0, 1, 1000).astype(np.float32)
    v = np.r_[v, np.full(100, 0.5, np.float32)]
    out, rep = unequal_dominance(v, T, 0.7)
    assert rep.dominant == "middle"
    moved = out != v
    below = moved & (v < T[0])
    assert np.all(np.diff(out[below]) >= 0)


def test_nine_steps_three_per_band():
    v = np.linspace(0, 1, 1000, dtype=np.float32)
    s = snap_to_steps(v, T)
    assert np.unique(s).size == 9
    assert np.array_equal(np.digitize(s, T), np.digitize(v, T))  # a step never leaves its band


def test_steps_per_band():
    v = np.linspace(0, 1, 1000, dtype=np.float32)
    for n in (1, 2, 5):
        s = snap_to_steps(v, T, dark_range=0.4, per_band=n)
        assert np.unique(s).size == 3 * n
        assert np.array_equal(np.digitize(s, T), np.digitize(v, T))
    assert np.array_equal(snap_to_steps(v, T, 0.4, per_band=3), snap_to_steps(v, T, 0.4))


def test_the_dark_steps_are_drawn_together_around_the_chosen_point_of_their_band():
    t1 = T[0]
    spread = lambda st: st[2] - st[0]  # noqa: E731
    for centre in (0.0, 0.5, 0.65, 1.0):
        st = step_values(T, dark_range=0.4, dark_centre=centre)
        assert st[3:] == step_values(T)[3:]  # only the dark band's steps move
        assert spread(st) == pytest.approx(0.4 * spread(step_values(T)))
        assert st[1] == pytest.approx(centre * t1 + 0.4 * (t1 / 2 - centre * t1))  # the middle step, drawn to the centre
        assert all(0 <= v <= t1 for v in st[:3])
    assert step_values(T, 0.4) == step_values(T, 0.4, dark_centre=0.5)
    v = np.linspace(0, 1, 1000, dtype=np.float32)
    low, high = snap_to_steps(v, T, 0.4, dark_centre=0.2), snap_to_steps(v, T, 0.4, dark_centre=0.8)
    dark = v < t1
    assert np.all(high[dark] > low[dark]) and np.array_equal(high[~dark], low[~dark])
    assert np.array_equal(np.digitize(high, T), np.digitize(v, T))  # still inside the band


def test_gradation_keeps_the_values_between_the_steps_inside_their_band():
    v = np.linspace(0, 1, 1000, dtype=np.float32)
    snapped = snap_to_steps(v, T, dark_range=0.4)
    assert np.array_equal(snap_to_steps(v, T, 0.4, gradation=0.0), snapped)
    assert np.allclose(snap_to_steps(v, T, 0.4, gradation=1.0), v)
    half = snap_to_steps(v, T, 0.4, gradation=np.full_like(v, 0.5))
    assert np.allclose(half, (snapped + v) / 2)
    assert np.array_equal(np.digitize(half, T), np.digitize(v, T))
    only_some = snap_to_steps(v, T, 0.4, gradation=(v > 0.5).astype(np.float32))
    assert np.array_equal(only_some[v <= 0.5], snapped[v <= 0.5]) and np.allclose(only_some[v > 0.5], v[v > 0.5])


def test_painted_value_applies_the_scale_and_the_painted_range():
    v = np.full((4, 4), 0.5, np.float32)
    p, _ = painted_value(v, np.full((4, 4), 0.5), T, dominance=0.7, painted_range=(0.1, 0.9))
    assert p.dtype == np.float32 and p.shape == (4, 4)
    assert np.allclose(p, 0.1 + 0.8 * snap_to_steps(np.full((4, 4), 0.25, np.float32), T))


def test_share_outside_its_range_is_refused():
    with pytest.raises(ValueError, match="share"):
        unequal_dominance(np.zeros(4, np.float32), T, 0.4)


def test_the_background_is_massed_whole_not_with_its_lightest_patches_left_as_blobs():
    """A light background beside a dark figure, a lighter patch in it beyond massing's reach
    of the dark group: judged alone the patch stays light (a blob in a dark background);
    judged with the background around it (coherence), it is massed with it."""
    v = np.full((100, 100), 0.2, np.float32)  # the figure, dark: the dark group leads
    v[:, :45] = 0.62                           # the background ...
    v[40:50, 10:20] = 0.9                      # ... and a light patch in it, 0.6 from the dark group
    v[:, 95:] = 0.99                           # a white collar on the figure: the share asked is out of reach
    background = np.zeros_like(v, bool)
    background[:, :45] = True
    args = dict(thresholds=(0.3, 0.6), dominance=0.99, reach=0.45, background=background)
    alone, _ = painted_value(v, np.ones_like(v), coherence=0, **args)
    whole, _ = painted_value(v, np.ones_like(v), coherence=0.1, **args)
    assert alone[45, 15] > 0.6 and alone[10, 10] < 0.3   # the patch left light, the rest massed dark
    assert whole[45, 15] < 0.3 and whole[10, 10] < 0.3   # the background dark, patch and all
    assert alone[0, 97] > 0.6 and whole[0, 97] > 0.6     # the figure's accent judged alone either way


def test_the_clothes_keep_their_value_when_a_light_background_dominates():
    """A light background, a face and a coat 0.25 under the light band: the light group
    leads; with value_plan.clothes_reach 0.3 massing paints part of the coat light to make it
    dominate, by default (0.15) the coat keeps its value."""
    from kbpaint.engine.fuzzy.knowledge_base import shipped_parameters
    from kbpaint.engine.painted import painted_value_of
    from kbpaint.engine.perception.objects import BACKGROUND, CLOTHES, SKIN

    obj = np.full((100, 100), BACKGROUND, np.float32)
    obj[20:60, 35:65], obj[60:, 20:80] = SKIN, CLOTHES
    value = np.where(obj == BACKGROUND, 0.85, np.where(obj == SKIN, 0.7, 0.35)).astype(np.float32)
    percepts = {"value": value, "object": obj, "skin": (obj == SKIN).astype(np.float32),
                "background": (obj == BACKGROUND).astype(np.float32), "importance": np.zeros_like(value)}
    plan = {"value_plan": {"thresholds": [0.4, 0.6], "key": "middle"}}
    params = shipped_parameters()
    kept, _ = painted_value_of(percepts, np.ones_like(value), plan, params)
    moved, _ = painted_value_of(percepts, np.ones_like(value), plan, {**params, "value_plan.clothes_reach": 0.3})
    coat = obj == CLOTHES
    # the light group needs a sixth of the coat: kept dark by default, at 0.3 that much of it painted light
    assert kept[coat].max() < 0.4 and 0.1 < (moved[coat] > 0.6).mean() < 0.3


def test_the_shadow_under_the_jaw_is_not_lifted_into_a_dominant_light():
    """A light ground, a lit face and below its jaw a neck in shadow just under the light band:
    massing would lift the whole neck into the light and lose the jaw's contour; the shadow
    under the jaw (value_plan.neck_light_reach 0) keeps its value near the jaw, and the neck
    farther down than value_plan.neck_shadow_length face heights is massed as before."""
    from kbpaint.engine.fuzzy.knowledge_base import shipped_parameters
    from kbpaint.engine.painted import painted_value_of
    from kbpaint.engine.perception.objects import BACKGROUND, SKIN

    obj = np.full((100, 100), BACKGROUND, np.float32)
    obj[10:90, 35:65] = SKIN
    value = np.where(obj == BACKGROUND, 0.85, 0.7).astype(np.float32)
    value[50:90, 35:65] = 0.55  # the neck below the jaw (row 50), in shadow
    percepts = {"value": value, "object": obj, "skin": (obj == SKIN).astype(np.float32),
                "background": (obj == BACKGROUND).astype(np.float32), "importance": np.zeros_like(value)}
    face = {"jaw": 50 / 99, "height": 40 / 99}
    plan = {"value_plan": {"thresholds": [0.4, 0.6], "key": "middle"}, "face": face}
    params = {**shipped_parameters(), "value_plan.dominance": 0.95}
    kept, _ = painted_value_of(percepts, np.ones_like(value), plan, params)
    faceless, _ = painted_value_of(percepts, np.ones_like(value), {**plan, "face": {}}, params)
    assert (faceless[50:56, 35:65] > 0.6).all()                       # without a jaw: lifted right under it
    assert (kept[50:56, 35:65] < 0.6).all()                           # with it: the jaw's shadow kept
    assert (kept[64:90, 35:65] > 0.6).mean() > 0.5                    # 0.3 face heights down: massed instead
    assert np.array_equal(kept[10:50], faceless[10:50])               # and the face itself is not


def test_moved_values_join_the_outer_step_of_the_dominant_band():
    v = np.linspace(0, 1, 1000).astype(np.float32)
    v = np.r_[v, np.full(100, 0.5, np.float32)]
    for n in (1, 3, 5):
        out, rep = unequal_dominance(v, T, 0.7, per_band=n)
        moved = (out != v) & (v < T[0])
        assert rep.dominant == "middle" and moved.any()
        # each lands in the band's part nearest to where it came from: one step once snapped
        assert out[moved].min() >= T[0] and out[moved].max() < T[0] + (T[1] - T[0]) / n
        assert np.unique(snap_to_steps(out[moved], T, per_band=n)).size == 1


def test_the_hair_keeps_its_value_when_a_light_background_dominates():
    """A light background, a face and black hair: massing would paint the hair light to make
    the light group dominate (value_plan.hair_reach and value_plan.hair_light_reach 1); by
    default it stays dark and the head keeps its silhouette."""
    from kbpaint.engine.fuzzy.knowledge_base import shipped_parameters
    from kbpaint.engine.painted import painted_value_of
    from kbpaint.engine.perception.objects import BACKGROUND, HAIR, SKIN

    obj = np.full((100, 100), BACKGROUND, np.float32)
    obj[10:50, 20:80], obj[50:90, 35:65] = HAIR, SKIN
    value = np.where(obj == BACKGROUND, 0.85, np.where(obj == SKIN, 0.7, 0.3)).astype(np.float32)
    percepts = {"value": value, "object": obj, "skin": (obj == SKIN).astype(np.float32),
                "background": (obj == BACKGROUND).astype(np.float32), "importance": np.zeros_like(value)}
    plan = {"value_plan": {"thresholds": [0.4, 0.6], "key": "middle"}}
    params = shipped_parameters()
    kept, _ = painted_value_of(percepts, np.ones_like(value), plan, params)
    moved, _ = painted_value_of(percepts, np.ones_like(value), plan,
                                {**params, "value_plan.hair_reach": 1, "value_plan.hair_light_reach": 1})
    hair = obj == HAIR
    # the light group needs a sixth of the hair: by default none of it is painted light
    assert kept[hair].max() < 0.4 and 0.1 < (moved[hair] > 0.6).mean() < 0.3


def test_the_hair_is_massed_whole_its_sheen_with_it():
    """Black hair with a light sheen on a dark ground: the dark group leads, and the hair, seen
    whole (value_plan.massing_coherence), lies in it; its sheen is massed into the dark with it
    rather than kept as a pale streak, though on its own it lies farther than
    value_plan.hair_reach from the dark band."""
    from kbpaint.engine.fuzzy.knowledge_base import shipped_parameters
    from kbpaint.engine.painted import painted_value_of
    from kbpaint.engine.perception.objects import BACKGROUND, HAIR, SKIN

    obj = np.full((100, 100), BACKGROUND, np.float32)
    obj[10:50, 20:80], obj[50:90, 35:65] = HAIR, SKIN
    value = np.where(obj == BACKGROUND, 0.15, np.where(obj == SKIN, 0.7, 0.15)).astype(np.float32)
    value[20:24, 25:75] = 0.7  # the sheen
    percepts = {"value": value, "object": obj, "skin": (obj == SKIN).astype(np.float32),
                "background": (obj == BACKGROUND).astype(np.float32), "importance": np.zeros_like(value)}
    plan = {"value_plan": {"thresholds": [0.4, 0.6], "key": "middle"}}
    params = {**shipped_parameters(), "value_plan.dominance": 0.9}  # the dark needs the sheen to reach it
    whole, _ = painted_value_of(percepts, np.ones_like(value), plan, params)
    alone, _ = painted_value_of(percepts, np.ones_like(value), plan, {**params, "value_plan.massing_coherence": 0})
    sheen = np.zeros_like(obj, bool)
    sheen[20:24, 25:75] = True
    assert whole[sheen].max() < 0.4 and alone[sheen].min() > 0.6


def test_the_skin_is_not_darkened_to_make_the_dark_dominate():
    """A face whose edge (an ear, the jaw) lies just above the dark band: to make a dark
    ground dominate, massing would paint that edge in the dark's value
    (value_plan.skin_shadow_reach at value_plan.skin_reach); by default (0) the skin keeps
    its halftones. Into a dominant light band the same face's edge is still massed, as far
    as value_plan.skin_reach lets it: the parameter holds the dark alone."""
    from kbpaint.engine.fuzzy.knowledge_base import shipped_parameters
    from kbpaint.engine.painted import painted_value_of
    from kbpaint.engine.perception.objects import BACKGROUND, SKIN

    obj = np.full((100, 100), BACKGROUND, np.float32)
    obj[20:80, 30:70] = SKIN
    edge = np.zeros_like(obj, bool)
    edge[20:80, 30:36] = True
    percepts = {"object": obj, "skin": (obj == SKIN).astype(np.float32),
                "background": (obj == BACKGROUND).astype(np.float32), "importance": np.zeros_like(obj)}
    plan = {"value_plan": {"thresholds": [0.4, 0.6], "key": "middle"}}
    params = {**shipped_parameters(), "value_plan.dominance": 0.9}  # the ground alone is 76%: it needs the face
    dark = np.where(obj == BACKGROUND, 0.15, np.where(edge, 0.43, 0.5)).astype(np.float32)
    kept, report = painted_value_of({**percepts, "value": dark}, np.ones_like(dark), plan, params)
    massed, _ = painted_value_of({**percepts, "value": dark}, np.ones_like(dark), plan,
                                 {**params, "value_plan.skin_shadow_reach": params["value_plan.skin_reach"]})
    assert report.dominant == "dark"
    assert kept[edge].min() > 0.4 and (massed[edge] < 0.4).mean() > 0.9
    light = np.where(obj == BACKGROUND, 0.85, np.where(edge, 0.57, 0.5)).astype(np.float32)
    lit, report = painted_value_of({**percepts, "value": light}, np.ones_like(light), plan, params)
    assert report.dominant == "light" and (lit[edge] > 0.6).mean() > 0.9


def test_the_other_end_of_the_scale_dominates_when_the_leader_would_repaint_the_sitter():
    """A light background and face lead (41%), but a dark suit (32%) may not be painted light
    (reach 0 there): the light can cover only 68% of the picture. Below value_plan.key_fallback
    (0.7) the dark, which can cover 89% by darkening the background, dominates instead; at 0
    the light leads and falls short. The suit keeps its value either way."""
    v = np.r_[np.full(3000, 0.8), np.full(1100, 0.9), np.full(3200, 0.1), np.full(2700, 0.5)].astype(np.float32)
    reach = np.r_[np.ones(3000), np.zeros(1100), np.zeros(3200), np.full(2700, 0.2)].astype(np.float32)
    suit = slice(4100, 7300)
    low, rep = unequal_dominance(v, T, 0.8, reach=reach, fallback=0.7)
    assert rep.dominant == "dark" and rep.after["dark"] >= 0.8 and np.array_equal(low[suit], v[suit])
    light, rep = unequal_dominance(v, T, 0.8, reach=reach)
    assert rep.dominant == "light" and rep.after["light"] == pytest.approx(0.68) and np.array_equal(light[suit], v[suit])
    kept, rep = unequal_dominance(v, T, 0.8, reach=reach, fallback=0.6)  # the light covers enough
    assert rep.dominant == "light"


def test_the_skin_is_lightened_only_towards_its_photographed_value():
    """Two faces whose values (as corrected and scaled) lie 0.05 under the light band, before
    a light wall that leads: one photographed that light, one a dark-skinned sitter
    photographed at 0.35, whose value the clumping correction lifted. Judged on the photo's
    lightness, only the first is massed into the light; judged on its value, the second
    face too, as far as the light's share asks."""
    from kbpaint.engine.fuzzy.knowledge_base import shipped_parameters
    from kbpaint.engine.painted import painted_value_of
    from kbpaint.engine.perception.objects import BACKGROUND, SKIN

    obj = np.full((100, 100), BACKGROUND, np.float32)
    obj[20:80, 10:40] = obj[20:80, 60:90] = SKIN
    left, right = np.zeros_like(obj, bool), np.zeros_like(obj, bool)
    left[20:80, 10:40], right[20:80, 60:90] = True, True
    value = np.where(obj == BACKGROUND, 0.85, 0.55).astype(np.float32)
    photo = np.where(left, 0.57, np.where(right, 0.35, 0.85)).astype(np.float32)
    percepts = {"value": value, "object": obj, "skin": (obj == SKIN).astype(np.float32),
                "background": (obj == BACKGROUND).astype(np.float32), "importance": np.zeros_like(obj)}
    plan = {"value_plan": {"thresholds": [0.4, 0.6], "key": "middle"}}
    params = {**shipped_parameters(), "value_plan.dominance": 0.9}  # the wall alone is 64%: it needs both faces
    judged, report = painted_value_of(percepts, np.ones_like(value), plan, params, photo_value=photo)
    assert report.dominant == "light"
    assert (judged[left] > 0.6).all() and (judged[right] < 0.6).all()
    seen, _ = painted_value_of(percepts, np.ones_like(value), plan, params)
    assert (seen[left] > 0.6).mean() > 0.4 and (seen[right] > 0.6).mean() > 0.4


def test_a_halftone_beside_a_lifted_light_is_lifted_with_it_inside_its_band():
    """soft_turns: a halftone (0.5) beside a light lifted by the massing from 0.6 into the
    light band (0.66) is lifted with it, most at their border and less farther off, and
    stays in its band; the halftone far off, what the massing moved and what is off the
    turning mask (the skin) stay where they were."""
    from kbpaint.engine.painted import soft_turns

    before = np.full((40, 200), 0.5, np.float32)
    before[:, :100] = 0.6
    after = before.copy()
    after[:, :100] = 0.66
    turning = np.ones_like(before, bool)
    turning[:5] = False
    out = soft_turns(before, after, turning, T, 1.0, 10.0)
    row = out[20]
    assert np.array_equal(out[:, :100], after[:, :100]) and np.array_equal(out[:5], after[:5])
    assert row[100] - 0.5 > 0.02 and np.all(np.diff(row[100:140]) <= 0) and row[100:].max() < T[1]
    assert abs(row[199] - 0.5) < 1e-4
    assert np.array_equal(soft_turns(before, after, turning, T, 0.0, 10.0), after)
