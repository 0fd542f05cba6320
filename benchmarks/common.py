"""What the benchmarks share: the photo they run on."""
from __future__ import annotations

import sys

import cv2
import numpy as np

from kbpaint.engine.perception.photo import Photo, read_photo


def photo_at(long_side: int = 2048) -> Photo:
    """The photo named on the command line (default: scikit-image's astronaut), scaled so its
    long side is ``long_side``, so that every working size below it is a real reduction."""
    if len(sys.argv) > 1:
        photo = read_photo(sys.argv[1])
    else:
        from skimage import data

        photo = Photo(data.astronaut().astype(np.float32) / 255, "astronaut", 8, False, False, False)
    h, w = photo.rgb.shape[:2]
    s = long_side / max(h, w)
    photo.rgb = cv2.resize(photo.rgb, (round(w * s), round(h * s)), interpolation=cv2.INTER_CUBIC).clip(0, 1)
    return photo
