"""Operators of the rule language: hedges, and the norms a block may choose by name.

Hedges (applied to a membership degree m before any ``not``):
``very`` m², ``somewhat`` √m, ``extremely`` m³ (Zadeh's concentration and dilation).
"""
from __future__ import annotations

import numpy as np


HEDGES = {
    "very": lambda m: m * m,
    "somewhat": np.sqrt,
    "extremely": lambda m: m * m * m,
}

AND = {"min": np.minimum, "product": np.multiply}
OR = {"max": np.maximum, "probor": lambda a, b: a + b - a * b}
