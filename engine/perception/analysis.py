"""The whole perception stage: a photo in, named percepts, maps and a plan out."""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from . import coi as coi_mod
from . import drawn, features, objects, planes, tone
from ..errors import KbpaintError
from ..masses import gross_masses, squint
from .photo import MIN_SIDE, Photo, working_copy
from .plan import hex_rgb, make_plan
from .settings import Perception
from .settings import shipped as shipped_settings

#: The percepts, with their ranges (the knowledge's input variables name these).
PERCEPTS = {
    "value": ((0, 1), "lightness (CIE L*/100) after the value-clumping correction"),
    "squinted_value": ((0, 1), "value as seen squinting: smoothed within masses"),
    "gross_tone": ((0, 2), "gross mass: 0 shadow, 1 halftone, 2 light"),
    "fine_tone": ((0, 8), "fine value class, 3 x gross mass + 0..2 within it"),
    "class_value": ((0, 1), "the value of the pixel's fine class, inside its mass's band"),
    "tone_light": ((0, 1), "membership: body tone / light"),
    "tone_halftone": ((0, 1), "membership: halftone"),
    "tone_shadow": ((0, 1), "membership: body shadow"),
    "tone_cast_shadow": ((0, 1), "membership: cast shadow (shadow near a hard edge against light)"),
    "tone_reflected_light": ((0, 1), "membership: reflected light (locally lighter inside shadow)"),
    "tone_highlight": ((0, 1), "membership: highlight (small near-white low-chroma spot)"),
    "hue_offset": ((0, 1), "hue distance from the plan's dominant colour on the CIELAB wheel (1 its complement)"),
    "plane_orientation": ((-np.pi / 2, np.pi / 2), "facial plane direction (radians, like orientation): along the plane, horizontal on front planes"),
    "face_plane": ((0, 1), "1 on the face's planes (mesh or head model) .. 0 off them"),
    "n_dot_l": ((0, 1), "facial plane normal . light direction (0 turned away .. 1 facing the light; 0.5 off the face)"),
    "plane_turn": ((0, 1), "how fast the facial planes turn (0 flat .. 1 the sides of the nose)"),
    "down_facing": ((0, 1), "planes turning down (under the chin, under the nose)"),
    "tone_core": ((0, 1), "membership: the core (halftone on the turn into the shadow, on the figure's skin)"),
    "object": ((0, 5), "object class: 0 background, 1 skin, 2 hair, 3 clothes, 4 eyes, 5 lips"),
    "skin": ((0, 1), "1 on skin, eyes and lips"),
    "feature": ((0, 1), "1 on the face's features to be drawn (eyes and lids, brows, nose, mouth), fading out around them"),
    "teeth": ((0, 1), "1 on the teeth showing between parted lips"),
    "background": ((0, 1), "1 on the background"),
    "coi_distance": ((0, 1), "distance to the centre of interest, 1 = farthest point of the image"),
    "importance": ((0, 1), "importance: 1 at the centre of interest"),
    "contrast": ((0, 1), "local value contrast at the mass scale"),
    "edge_strength": ((0, 1), "value gradient at a fine scale"),
    "edge_value_difference": ((0, 1), "value difference across the local edge"),
    "orientation": ((-np.pi / 2, np.pi / 2), "direction along the image structure, radians (0 = horizontal)"),
    "coherence": ((0, 1), "how clearly the structure has one direction"),
    "chroma": ((0, 1), "CIE C*/100"),
    "chroma_to_light": ((0, 2), "chroma / the lit skin's median chroma (the skin's, else the figure's, without a lit part)"),
    "temperature": ((-1, 1), "hue temperature: -1 cool .. +1 warm, 0 for greys"),
    "form_turn": ((0, 1), "how abruptly value turns from light to shadow (0 gradual, 1 sharp)"),
    "busyness": ((0, 1), "fine detail of the background around the pixel"),
    "light_warmth": ((-1, 1), "the plan's light temperature, the same everywhere: +1 warm, -1 cool, 0 neutral"),
    "shadow_contrast": ((0, 1), "the plan's shadow contrast on the skin, the same everywhere: 1 - shadow side's mean value / lit side's"),
    "key": ((0, 1), "the plan's key, the same everywhere: 0 low, 0.5 middle, 1 high"),
}


@dataclass
class Options:
    """How to run perception (not what a painter sees: that is :class:`.settings.Perception`)."""

    long_side: int = 1024          # working resolution for analysis
    face_index: int = 0
    faces: str = "auto"            # face backend: opencv, mesh (optional extra) or auto (mesh when installed)
    seed: int = 0


BUNDLE, BUNDLE_VERSION = "kbpaint-percepts", 2  # 2: the percept chroma_to_light
PHOTO = "__photo__"  # the bundle's working-size photo; every other array is a percept, by its name


@dataclass
class Analysis:
    """Perception's output: the working-size photo, the percepts, the plan, and what was found.

    Saved and read back as a percepts bundle (:meth:`save`, :meth:`load`); ``faces`` are
    :class:`~.face.Face` objects after :func:`analyze` and their plain description
    (:meth:`~.face.Face.describe`) after :meth:`load`; ``planes`` is not saved.
    """

    rgb: np.ndarray                                  # working copy, float32 sRGB
    percepts: dict[str, np.ndarray]
    plan: dict
    faces: list = field(default_factory=list)
    notes: list[str] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)
    planes: planes.FacePlanes | None = None
    parameters: dict[str, float] = field(default_factory=dict)   # the perception.* values used
    source: str = ""

    def __repr__(self) -> str:
        h, w = self.rgb.shape[:2]
        face = self.plan.get("face", {})
        return (f"<Analysis of {self.source or 'a photo'}: {w}x{h}, {len(self.percepts)} percepts, "
                f"{face.get('found', len(self.faces))} face(s), key {self.plan['value_plan']['key']}>")

    def _repr_png_(self) -> bytes:
        from ..files import png_bytes

        return png_bytes(np.round(np.clip(self.rgb, 0, 1) * 255).astype(np.uint8))

    def map(self, name: str):
        """One percept as a :class:`~kbpaint.engine.files.Picture` (viridis over its range from
        :data:`PERCEPTS`, else its own min..max) that a notebook shows."""
        from ..files import Picture

        if name not in self.percepts:
            raise KbpaintError(f"no percept '{name}'", hint="one of: " + ", ".join(sorted(self.percepts)))
        v = self.percepts[name]
        lo, hi = PERCEPTS[name][0] if name in PERCEPTS else (float(v.min()), float(v.max()))
        return Picture.of_map(v, lo, hi, name)

    def describe(self) -> list[str]:
        """What perception found, as lines for a report: faces, planes, light, notes."""
        face = self.plan.get("face") or {}
        lines = []
        if face:
            where = "no facial planes" if face["planes"] == "none" else f"planes from the {face['planes']}"
            lines.append(f"faces ({face['backend']}): {face['found']} found; {where}; "
                         f"light direction {face['light_direction']} (fit R² {face['light_fit']})")
        return lines + [f"note: {n}" for n in self.notes]

    def bundle(self) -> bytes:
        """The percepts bundle: one ``.npz`` whose arrays are the percepts by name (so
        ``numpy.load`` reads them as before), the working-size photo as ``__photo__``, and the
        plan, faces, notes and perception parameters as JSON in ``__meta__``."""
        from ..files import bundle_bytes

        faces = [f.describe() if hasattr(f, "describe") else f for f in self.faces]
        return bundle_bytes(BUNDLE, BUNDLE_VERSION, {PHOTO: self.rgb.astype(np.float32), **self.percepts},
                            {"plan": self.plan, "faces": faces, "notes": self.notes, "parameters": self.parameters,
                             "source": self.source, "timings": {k: round(v, 3) for k, v in self.timings.items()}})

    def save(self, path) -> None:
        """Write :meth:`bundle` to ``path`` (atomically)."""
        from ..files import write_atomic

        write_atomic(path, self.bundle())

    @classmethod
    def load(cls, path) -> "Analysis":
        """Read a percepts bundle written by :meth:`save` (a clear error for any other file)."""
        from ..files import load_bundle

        arrays, meta = load_bundle(path, BUNDLE, BUNDLE_VERSION, what="a percepts bundle")
        if PHOTO not in arrays:
            raise KbpaintError(f"{path}: the percepts bundle has no photo")
        photo = arrays.pop(PHOTO)
        return cls(photo, arrays, meta["plan"], meta.get("faces", []), meta.get("notes", []),
                   meta.get("timings", {}), None, meta.get("parameters", {}), meta.get("source", ""))


def face_backend(name: str) -> str:
    """``opencv`` or ``mesh``: ``auto`` is the mesh backend when mediapipe is installed."""
    from . import face_mesh

    if name == "auto":
        return "mesh" if face_mesh.available() else "opencv"
    if name == "mesh" and not face_mesh.available():
        raise KbpaintError("the mesh face backend needs mediapipe", hint="pip install 'kbpaint[mesh]', or use --faces opencv")
    if name not in ("opencv", "mesh"):
        raise KbpaintError(f"unknown face backend {name!r}", hint="opencv, mesh or auto")
    return name


def analyze(photo: Photo, *, options: Options | None = None,
            settings: Perception | Callable[[], Perception] | None = None,
            object_map: np.ndarray | None = None, coi: coi_mod.CentreOfInterest | Callable | str | None = None,
            overrides: dict | None = None, progress: Callable[[str, float], None] | None = None) -> Analysis:
    """Run perception on a photo.

    ``settings`` are the knowledge's ``perception.*`` parameters (the shipped ones when
    None), or a function giving them, called once the object map is made (so that the
    knowledge can load meanwhile: the map is mostly OpenCV's work, outside the
    interpreter). ``object_map`` is a hand-made map at the photo's size (see
    :mod:`.objects`), else one is computed. ``coi`` is ``'auto'`` / ``'eyes'`` / ``'mouth'`` / None
    (automatic), or a callable taking the working shape and the importance fall-off and
    returning a :class:`CentreOfInterest`. ``overrides`` holds the editable parts of a
    plan file (see :func:`.plan.read_plan`).
    """
    opt = options or Options()
    h, w = photo.rgb.shape[:2]
    if min(h, w) < MIN_SIDE:
        raise KbpaintError(f"{photo.source}: {w}x{h} pixels is too small to paint",
                           hint=f"give a photo at least {MIN_SIDE} pixels on each side")
    if opt.face_index < 0:
        raise KbpaintError(f"--face {opt.face_index}: faces are numbered from 0, largest first")
    overrides = overrides or {}
    timings: dict[str, float] = {}
    clock = [time.perf_counter()]

    def step(name):
        now = time.perf_counter()
        timings[name] = now - clock[0]
        clock[0] = now
        if progress:
            progress(name, timings[name])

    rgb = working_copy(photo.rgb, opt.long_side)
    shape = rgb.shape[:2]
    notes: list[str] = list(photo.notes)
    faces: list = []
    backend = face_backend(opt.faces)
    if object_map is None:
        objs, faces = objects.automatic_object_map(rgb, greyscale=photo.greyscale, face_index=opt.face_index,
                                                   backend=backend)
        if not faces:
            notes.append("no face found: object map from the central figure, no facial planes (strokes follow "
                         "the image structure), centre of interest from saliency")
    else:
        import cv2

        objs = cv2.resize(object_map, (shape[1], shape[0]), interpolation=cv2.INTER_NEAREST)
        faces = objects.find_faces(np.round(rgb * 255).astype(np.uint8), backend)
    if len(faces) > 1:
        notes.append(f"{len(faces)} faces found: painting face {opt.face_index} (largest first; choose with --face N)")
    if faces and opt.face_index >= len(faces):
        raise KbpaintError(f"--face {opt.face_index}: only {len(faces)} face(s) found",
                           hint=f"faces are numbered from 0, largest first: give 0..{len(faces) - 1}")
    face = faces[opt.face_index] if faces else None
    step("objects")
    if callable(settings):
        settings = settings()
        step("knowledge")
    st = settings or shipped_settings()
    figure = objs != objects.BACKGROUND
    skin = np.isin(objs, (objects.SKIN, objects.EYES, objects.LIPS))

    value = tone.lightness(rgb)
    if st.clumping > 0:
        value = tone.correct_clumping(value, strength=st.clumping, detail_side=st.detail_side,
                                      detail_scale=st.detail_scale, darks_below=st.detail_darks_below,
                                      lights_above=st.detail_lights_above, mask=figure, anchor=skin,
                                      kept=st.complexion_kept, lights_kept=st.skin_lights_kept)
    squinted = squint(value, st.mass_size)
    vp = tone.value_plan(squinted, figure, key_bounds=(st.key_low, st.key_high), thresholds=overrides.get("thresholds"),
                         painted_range=overrides.get("painted_range", (0.0, 1.0)))
    gross = gross_masses(squinted, vp.thresholds, mass_size=st.mass_size)
    fine_v = squint(value, st.fine_size)
    fine_map = tone.fine_values(fine_v, gross)
    chroma, hue, temperature = features.colour(rgb, saturation=st.chroma_saturation)
    tones = tone.tone_types(value, squinted, chroma, vp, st, surface=skin.astype(np.float32) if skin.any() else None)
    step("tone")

    c = _centre(coi, rgb, shape, face, st.importance_falloff)
    if c.how == "saliency" and faces:
        notes.append("centre of interest from saliency")
    step("centre of interest")

    face_planes = planes.planes_for(shape, face)
    light, light_fit = planes.light_direction(value, face_planes, skin)
    if face is not None and light_fit < planes.LIGHT_FIT:
        notes.append(f"the face's shading fits no light direction well (R² {light_fit:.2f}): light taken as frontal")
    step("planes")

    strength, diff = features.edges(value)
    orientation, coherence = features.structure(value)
    percepts = {
        "value": value, "squinted_value": squinted, "gross_tone": gross.astype(np.float32),
        "fine_tone": fine_map.astype(np.float32), "class_value": tone.class_values(fine_v, fine_map, vp),
        **{f"tone_{k}": v for k, v in tones.items()},
        "object": objs.astype(np.float32), "skin": skin.astype(np.float32),
        "feature": drawn.feature_map(shape, face, objs, objects.LIPS),
        "teeth": objects.teeth(rgb, objs, face),
        "background": (~figure).astype(np.float32),
        "coi_distance": c.distance, "importance": c.importance,
        "contrast": features.local_contrast(value, st.mass_size),
        "edge_strength": strength, "edge_value_difference": diff,
        "orientation": orientation, "coherence": coherence,
        "chroma": chroma, "temperature": temperature,
        "chroma_to_light": features.chroma_to_light(chroma, tones["light"], skin, figure),
        "form_turn": features.form_turn(squinted, vp.thresholds, st.mass_size),
        "busyness": features.busyness(value, ~figure, st.mass_size),
        **planes.percepts(face_planes, light),
    }
    percepts = {k: np.ascontiguousarray(v, dtype=np.float32) for k, v in percepts.items()}
    step("percepts")

    face_info = {"backend": backend, "found": len(faces), "painted": opt.face_index if face else None,
                 "jaw": None if face is None else round(objects.jaw_row(face) / max(shape[0] - 1, 1), 4),
                 "height": None if face is None else round(face.box[3] / max(shape[0] - 1, 1), 4),
                 "planes": face_planes.source,
                 "light_direction": [round(float(c), 3) for c in light], "light_fit": round(light_fit, 3)}
    coi_info = {"x": round(c.point[0] / max(shape[1] - 1, 1), 4), "y": round(c.point[1] / max(shape[0] - 1, 1), 4),
                "how": c.how}
    plan = make_plan(vp, rgb, gross, figure, skin if skin.any() else figure, temperature, tones, squinted,
                     photo.greyscale, coi_info, notes, st, seed=opt.seed)
    plan["face"] = face_info
    if "light_temperature" in overrides:
        lt = overrides["light_temperature"]
        plan["colour"]["light_temperature"] = lt
        plan["colour"]["shadow_temperature"] = {"warm": "cool", "cool": "warm", "neutral": "neutral"}[lt]
    if "edge_gain" in overrides:
        plan["edge_plan"]["gain"] = overrides["edge_gain"]
    if "palette" in overrides:
        plan["palette"] = overrides["palette"]
    dominant = plan["colour"]["dominant"]
    percepts["hue_offset"] = features.hue_offset(hue, hex_rgb(dominant) if dominant else None)
    warmth = {"warm": 1.0, "cool": -1.0, "neutral": 0.0}[plan["colour"]["light_temperature"]]
    percepts["light_warmth"] = np.full(shape, warmth, np.float32)
    plan["value_plan"]["shadow_contrast"] = contrast = tone.shadow_contrast(value, tones, skin)
    percepts["shadow_contrast"] = np.full(shape, contrast, np.float32)
    percepts["key"] = np.full(shape, {"low": 0.0, "middle": 0.5, "high": 1.0}[vp.key], np.float32)
    step("plan")
    return Analysis(rgb, percepts, plan, faces, notes, timings, face_planes, st.as_parameters(), photo.source)


def _centre(spec, rgb, shape, face, falloff: float) -> coi_mod.CentreOfInterest:
    if callable(spec):
        return spec(shape, falloff)
    if isinstance(spec, coi_mod.CentreOfInterest):
        return spec
    if face is not None and spec in (None, "auto", "eyes"):
        return coi_mod.from_point(face.eye_point, shape, "eyes" if face.eyes else "face", falloff=falloff)
    if face is not None and spec == "mouth":
        return coi_mod.from_point(face.mouth_point, shape, "mouth", falloff=falloff)
    return coi_mod.from_point(coi_mod.saliency_point(rgb), shape, "saliency", falloff=falloff)
