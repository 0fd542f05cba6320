"""Colour conventions shared by perception and the renderer."""
from __future__ import annotations

import numpy as np

#: The warmest hue, the orange at CIELAB hue angle 60 degrees; the coolest lies opposite, at 240.
WARM_HUE = float(np.deg2rad(60))
#: The warm-cool axis in the CIELAB a*, b* plane: a unit vector towards the warmest hue.
WARM_AXIS = np.array([np.cos(WARM_HUE), np.sin(WARM_HUE)], np.float32)
