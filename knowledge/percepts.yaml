# What perception measures, as the rules read it (names are perception's percepts; see docs/percepts.md).
variables:
  value:
    kind: input
    range: [0, 1]
    doc: Lightness of the region after the value-clumping correction, 0 black .. 1 white.
    terms:
      dark:  {trapmf: [0, 0, 0.25, 0.45]}
      deep:  {trapmf: [0, 0, 0.25, 0.38]}
      mid:   {trimf: [0.25, 0.5, 0.75]}
      light: {trapmf: [0.55, 0.75, 1, 1]}
  tone_light:
    kind: input
    range: [0, 1]
    doc: Membership of the body tone / light mass.
    terms: {low: {zmf: [0.2, 0.6]}, high: {smf: [0.4, 0.8]}}
  tone_halftone:
    kind: input
    range: [0, 1]
    doc: Membership of the halftone, where the form turns.
    terms: {low: {zmf: [0.2, 0.6]}, high: {smf: [0.4, 0.8]}}
  tone_shadow:
    kind: input
    range: [0, 1]
    doc: Membership of the body shadow.
    terms: {low: {zmf: [0.2, 0.6]}, high: {smf: [0.4, 0.8]}}
  tone_cast_shadow:
    kind: input
    range: [0, 1]
    terms: {low: {zmf: [0.1, 0.4]}, high: {smf: [0.3, 0.7]}}
  tone_core:
    kind: input
    range: [0, 1]
    doc: Membership of the core, the halftone band where the form turns into the shadow.
    terms: {low: {zmf: [0.1, 0.4]}, high: {smf: [0.3, 0.7]}}
  tone_reflected_light:
    kind: input
    range: [0, 1]
    terms: {low: {zmf: [0.1, 0.4]}, high: {smf: [0.3, 0.7]}}
  tone_highlight:
    kind: input
    range: [0, 1]
    terms: {low: {zmf: [0.1, 0.4]}, high: {smf: [0.3, 0.7]}}
  coi_distance:
    kind: input
    range: [0, 1]
    doc: Distance to the centre of interest, 0 at it .. 1 at the farthest point.
    terms:
      near: {zmf: [0.05, "coi.reach"]}
      far:  {smf: ["coi.reach - 0.05", "min(1, coi.reach + 0.35)"]}
  edge_value_difference:
    kind: input
    range: [0, 1]
    doc: Value difference across the local edge.
    terms:
      equal:     {zmf: [0.02, "edges.equal_below"]}
      different: {smf: ["edges.equal_below - 0.02", "edges.equal_below + 0.25"]}
  contrast:
    kind: input
    range: [0, 1]
    terms: {low: {zmf: [0.1, 0.35]}, high: {smf: [0.25, 0.6]}}
  skin:
    kind: input
    range: [0, 1]
    doc: 1 on skin, eyes and lips.
    terms: {absent: {zmf: [0.3, 0.7]}, present: {smf: [0.3, 0.7]}}
  background:
    kind: input
    range: [0, 1]
    doc: 1 on the background.
    terms: {absent: {zmf: [0.3, 0.7]}, present: {smf: [0.3, 0.7]}}
  object:
    kind: input
    range: [0, 5]
    doc: The object class (0 background, 1 skin, 2 hair, 3 clothes, 4 eyes, 5 lips).
    terms:
      background: {trapmf: [0, 0, 0, 0.5]}
      skin:    {trimf: [0.5, 1, 1.5]}
      hair:    {trimf: [1.5, 2, 2.5]}
      clothes: {trimf: [2.5, 3, 3.5]}
      eyes:    {trimf: [3.5, 4, 4.5]}
      lips:    {trapmf: [4.5, 5, 5, 5]}
  chroma:
    kind: input
    range: [0, 1]
    terms: {grey: {zmf: [0.04, 0.15]}, vivid: {smf: [0.12, 0.4]}}
  chroma_to_light:
    kind: input
    range: [0, 2]
    doc: The pixel's chroma against the lit skin's median chroma (1 as strong as the flesh in the light); what a shadow's colour is judged by.
    terms:
      quieter:  {zmf: ["colour.strong_shadow_chroma - 0.35", "colour.strong_shadow_chroma + 0.35"]}
      stronger: {smf: ["colour.strong_shadow_chroma - 0.35", "colour.strong_shadow_chroma + 0.35"]}
  hue_offset:
    kind: input
    range: [0, 1]
    doc: Hue distance from the plan's dominant colour on the CIELAB wheel (Munsell-like complements), 0 same .. 1 complement.
    terms:
      analogous:     {zmf: [0.1, 0.25]}
      discordant:    {trimf: [0.45, 0.67, 0.85]}
      complementary: {smf: [0.75, 0.95]}
  form_turn:
    kind: input
    range: [0, 1]
    doc: How abruptly value turns from light to shadow (0 gradual, 1 sharp).
    terms: {gradual: {zmf: [0.1, 0.4]}, abrupt: {smf: [0.3, 0.7]}}
  busyness:
    kind: input
    range: [0, 1]
    terms: {plain: {zmf: [0.1, 0.3]}, busy: {smf: [0.2, 0.5]}}
  coherence:
    kind: input
    range: [0, 1]
    doc: How clearly the image structure has one direction.
    terms: {scattered: {zmf: [0.1, 0.4]}, aligned: {smf: [0.3, 0.7]}}
  shadow_contrast:
    kind: input
    range: [0, 1]
    doc: The plan's shadow contrast on the skin, the same everywhere, 1 - (shadow side's mean value / lit side's); 0 where the photo shows no shadow side.
    terms:
      flat:     {trapmf: [0, 0, "value_plan.shadow_darkening - 0.1", "value_plan.shadow_darkening"]}
      modelled: {trapmf: ["value_plan.shadow_darkening - 0.1", "value_plan.shadow_darkening", 1, 1]}
  light_warmth:
    kind: input
    range: [-1, 1]
    doc: The plan's light temperature (+1 warm light, -1 cool light, 0 neutral).
    terms:
      cool:    {zmf: [-0.8, -0.2]}
      neutral: {trimf: [-0.5, 0, 0.5]}
      warm:    {smf: [0.2, 0.8]}
  n_dot_l:
    kind: input
    range: [0, 1]
    doc: How squarely a facial plane faces the light estimated from the face's shading (0.5 off the face).
    terms: {turned_away: {zmf: [0.15, 0.45]}, facing: {smf: [0.55, 0.85]}}
  plane_turn:
    kind: input
    range: [0, 1]
    doc: How fast the facial planes turn (0 flat, 1 the sides of the nose).
    terms: {gentle: {zmf: [0.2, 0.5]}, sharp: {smf: [0.4, 0.8]}}
  down_facing:
    kind: input
    range: [0, 1]
    doc: Planes turning down, under the chin and the nose.
    terms: {low: {zmf: [0.1, 0.4]}, high: {smf: [0.3, 0.7]}}
