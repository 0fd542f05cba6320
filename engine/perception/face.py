"""A face found in the photo: its box, eyes, mouth and, from a mesh backend, its landmarks."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass
class Face:
    box: tuple[int, int, int, int]                 # x, y, w, h in working pixels
    eyes: list[tuple[float, float]] = field(default_factory=list)
    profile: bool = False
    facing: int = 0                                # a profile's nose points image-left (-1) or right (+1)
    landmarks: np.ndarray | None = None            # (N, 3) x, y, z pixels from a mesh backend (z < 0 nearer)
    mouth: tuple[float, float] | None = None
    roll: float = 0.0                              # degrees the head leans, when it was found turned upright

    @property
    def eye_point(self) -> tuple[float, float]:
        x, y, w, h = self.box
        if len(self.eyes) >= 2:
            return (float(np.mean([e[0] for e in self.eyes[:2]])), float(np.mean([e[1] for e in self.eyes[:2]])))
        return (x + w / 2, y + 0.4 * h)

    @property
    def mouth_point(self) -> tuple[float, float]:
        if self.mouth is not None:
            return self.mouth
        x, y, w, h = self.box
        return (x + w / 2, y + 0.78 * h)

    def describe(self) -> dict:
        """The face as plain data (for a percepts bundle and the reports)."""
        return {"box": [int(v) for v in self.box], "eyes": [[round(float(c), 2) for c in e] for e in self.eyes],
                "profile": self.profile, "facing": self.facing, "roll": self.roll,
                "mouth": None if self.mouth is None else [round(float(c), 2) for c in self.mouth],
                "landmarks": 0 if self.landmarks is None else int(len(self.landmarks))}
