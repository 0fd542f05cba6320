"""The hair's strands (renderer/strands.py, ``strands.*``): drawn along the photo's light
strands on fair hair, inside the hair, measured on the painting; off the hair nothing
changes."""
from __future__ import annotations

import cv2
import numpy as np
import pytest
from skimage import data

import kbpaint
from kbpaint.engine.critique import detail
from kbpaint.renderer.colours import to_lab as _lab

from conftest import SHARED_PHOTOS, default_painting, shared_analysis


@pytest.fixture(scope="module")
def astronaut():
    return kbpaint.analyze(data.astronaut())


def _hair(analysis) -> np.ndarray:
    from kbpaint.engine.perception.objects import HAIR

    return np.round(analysis.percepts["object"]) == HAIR


def _hair_detail(image: np.ndarray, hair: np.ndarray) -> float:
    """The fine marks' energy (the critique's detail) on the hair, of an RGB image (uint8 or 0..1)."""
    rgb = image[..., :3].astype(np.float32) / (255 if image.dtype == np.uint8 else 1)
    return float(detail(_lab(rgb)[..., 0])[hair].mean())


def _strands(analysis, drawn, left):
    """What strands.draw changes: the painted hair's detail against the photo's (without,
    with the strands), and the largest change off the hair (9 px from it)."""
    hair = _hair(analysis)
    off = cv2.dilate(hair.astype(np.uint8), np.ones((9, 9), np.uint8)) == 0
    change = np.abs(drawn.image[..., :3].astype(np.int16) - left.image[..., :3])[off].max()
    return [_hair_detail(im, hair) for im in (analysis.rgb, left.image, drawn.image)], int(change)


def test_the_hairs_strands_are_drawn_along_the_photos_light_strands(astronaut):
    """strands.*: the photo's fine light strands on the hair are drawn with thin strokes along
    them, inside the hair; the painted hair's fine detail comes nearer the photo's (measured
    1.61 -> 1.82 against the photo's 2.04, with 254 strands); off the hair nothing changes."""
    drawn, left = default_painting(astronaut), default_painting(astronaut, **{"strands.draw": 0})
    (photo, without, with_), change = _strands(astronaut, drawn, left)
    assert change == 0
    assert abs(photo - with_) < abs(photo - without) - 0.1
    ours, theirs = drawn.strokes.strokes, left.strokes.strokes
    first = next(k for k, (a, b) in enumerate(zip(ours, theirs)) if not np.array_equal(a.nodes, b.nodes))
    strands = ours[first:first + len(ours) - len(theirs)]
    assert len(strands) > 150
    long, hair = max(astronaut.rgb.shape[:2]), _hair(astronaut)
    assert {s.brush for s in strands} == {"round"}
    assert np.median([len(s.nodes) for s in strands]) >= 4  # lines along the hair, not dabs
    for s in strands:
        x, y = (s.nodes * long).astype(int).T
        assert hair[y, x].all()
    assert max(float(s.widths.max()) for s in strands) * long < 3  # thin: a strand, not a lock


def test_strands_are_drawn_where_the_hair_looks_like_hair_not_like_the_skin():
    """strands.skin_margin: the object map's hair reaching over the forehead (dark hair above
    brown skin) is not drawn as hair where the photo there has the skin's colour."""
    from kbpaint.renderer.strands import hair_not_skin

    rgb = np.zeros((40, 40, 3), np.float32)
    rgb[:10] = 0.05                               # black hair at the top
    rgb[10:] = (0.55, 0.38, 0.28)                 # brown skin below
    hair, skin = np.zeros((40, 40), bool), np.zeros((40, 40), np.float32)
    hair[:15], skin[15:] = True, 1                # the map's hair reaches 5 px over the forehead
    beside = _lab(np.array([[[0.06, 0.06, 0.06], [0.5, 0.36, 0.27]]], np.float32))[0]  # a dark lock, the forehead
    assert hair_not_skin(rgb, hair, skin, None, beside, 0).tolist() == [True, False]
    assert hair_not_skin(rgb, hair, skin, None, beside, -100).tolist() == [True, True]  # any hair
    assert hair_not_skin(rgb, hair, None, None, beside, 0).tolist() == [True, True]     # no skin to tell it from


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_a_light_line_in_dark_hair_is_left_to_the_masses():
    """strands.fair_from: on the side-lit sitter's black hair the light lines (her parting,
    the sheen; 24 of them with strands.fair_from 0) are not drawn as strands."""
    a = shared_analysis("side-lit-shadowed-cheek")
    left = len(default_painting(a, **{"strands.draw": 0}).strokes.strokes)
    assert len(default_painting(a).strokes.strokes) == left
    assert len(default_painting(a, **{"strands.fair_from": 0}).strokes.strokes) > left + 10


@pytest.mark.skipif(not SHARED_PHOTOS.is_dir(), reason="../shared/photos is not beside the repository")
def test_white_hair_over_the_scalp_is_painted_with_its_strands():
    """The studio sitter's thin white hair over the scalp: laid in by the masses in its mean
    colour it reads as a bald, pink scalp; with its strands the painted crown's fine detail
    is near the photo's (measured 0.67 -> 1.02 against the photo's 1.06)."""
    a = shared_analysis("studio-official-portrait")
    (photo, without, with_), change = _strands(a, default_painting(a), default_painting(a, **{"strands.draw": 0}))
    assert change == 0
    assert abs(photo - with_) < abs(photo - without) - 0.2
